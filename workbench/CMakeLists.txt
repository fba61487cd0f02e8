# workbench: the `crater` executable (CLI, recipe runner, interactive UI) arrives with issue 3.
