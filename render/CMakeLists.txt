# render: offscreen drawing (OSMesa, PNG, charts) arrives with issue 5.
