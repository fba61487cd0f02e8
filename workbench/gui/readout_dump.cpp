// The script's dumps, for tests to assert on what the UI shows rather than on
// pixels of text: dump-readout (what the Run and Inspect panels show), the
// layout of the windows beside a screenshot, and dump-world (the particles).
// Written whole or not at all (sim::write_file_atomic), like every file crater writes.
#include <fmt/format.h>

#include <string>
#include <vector>

#include "sim/io/atomic_file.hpp"
#include "workbench/files/json_writer.hpp"
#include "workbench/gui/energy_chart.hpp"
#include "workbench/gui/run_clock.hpp"
#include "workbench/gui/script.hpp"

namespace crater::gui {

namespace {

files::JsonObject rect_json(const Rect& r) {
  files::JsonObject o;
  o.add("x", double{r.x}).add("y", double{r.y}).add("w", double{r.w}).add("h", double{r.h});
  return o;
}

}  // namespace

void write_layout(const UiLayout& layout, const std::string& path) {
  files::JsonObject windows;
  for (const auto& [name, r] : layout.windows) windows.add(name, rect_json(r));
  files::JsonObject j;
  j.add("scene_image", rect_json(layout.scene_image)).add("windows", windows);
  sim::write_file_atomic(path, j.str() + "\n");
}

void write_readout(Workbench& wb, const UiState& ui, const UiLayout& layout, const std::string& path) {
  const LiveStatus st = wb.run() ? wb.run()->status() : LiveStatus{};
  files::JsonObject scene = rect_json(layout.scene_image);
  scene.add("origin_x", layout.scene_origin_x).add("origin_y", layout.scene_origin_y).add("scale", layout.scene_scale);
  std::vector<long long> contacts;
  const auto world = wb.run() ? wb.run()->world() : nullptr;
  if (world && wb.selected_id >= 0 && static_cast<std::size_t>(wb.selected_id) < world->particles().size()) {
    const std::uint32_t i = world->index_of(static_cast<std::uint32_t>(wb.selected_id));
    for (const ContactRow& r : contacts_of(*world, i)) contacts.push_back(world->particles().id[r.other]);
  }
  // The one clock as the Run panel prints it, and where the Energy tab's
  // plots end on that clock (release + the last sample's time since release).
  const RunClock clock = run_clock(st);
  files::JsonObject run_panel;
  run_panel.add("t", clock.t).add("stage", clock.stage).add("released", clock.released)
      .add("since_release", clock.since_release).add("text", clock_text(clock));
  files::JsonObject energy_tab;
  const LiveLedger ledger = live_ledger(st);
  if (!st.impact_samples.empty()) {
    const double last_t = st.impact_samples.back().energy.t;
    energy_tab.add("last_sample_since_release", last_t).add("last_sample_t", st.release_time + last_t);
  }
  energy_tab.add("text", clock_text(clock)).add("E0", ledger.run.E0).add("E0_final", ledger.final);
  files::JsonObject shares;
  for (const auto& [name, v] : last_shares(ledger)) shares.add(name, v);
  energy_tab.add("shares", shares);
  files::JsonObject history;
  if (wb.run()) {
    const HistorySummary h = wb.run()->history();
    history.add("states", static_cast<unsigned long long>(h.states))
        .add("bytes", static_cast<unsigned long long>(h.bytes))
        .add("budget", static_cast<unsigned long long>(h.budget))
        .add("stride", static_cast<unsigned long long>(h.stride))
        .add("t_first", h.t_first)
        .add("t_last", h.t_last);
  }
  history.add("scrubbed", static_cast<long long>(wb.scrubbed()));
  // The ledger of the state on screen: a held grain's work is its own channel.
  files::JsonObject ledger_json;
  if (const auto shown = wb.shown_world()) {
    const sim::EnergyReport e = shown->energy();
    ledger_json.add("external_work", e.external_work).add("residual", e.residual);
    ledger_json.add("held", static_cast<long long>(shown->pull() ? static_cast<long long>(shown->pull()->id) : -1));
  }
  files::JsonObject j;
  j.add("stage", st.stage)
      .add("progress", st.progress)
      .add("history", history)
      .add("ledger", ledger_json)
      .add("depth", st.impact ? st.impact->depth : -1.0)
      .add("bed_note", st.bed_note)
      .add("run_panel", run_panel)
      .add("energy_tab", energy_tab)
      .add("steps", static_cast<unsigned long long>(st.steps))
      .add("sim_time", st.sim_time)
      .add("steps_per_second", wb.steps_per_second())
      .add("particle_steps_per_second", wb.particle_steps_per_second())
      .add("particles", static_cast<unsigned long long>(wb.run() ? wb.run()->particle_count() : 0))
      .add("released", wb.released())
      .add("edits", wb.edits())
      .add("pending_edit", ui.edit.pending ? ui.edit.pending->question : std::string())
      .add("recording", ui.recorder.recording())
      .add("recorded_frames", ui.recorder.frames())
      .add("impact_samples", static_cast<unsigned long long>(st.impact_samples.size()))
      .add("scene", scene)
      .add("selected_id", static_cast<long long>(wb.selected_id))
      .add("contacts", contacts);
  sim::write_file_atomic(path, j.str() + "\n");
}

void write_world_csv(const sim::World& world, const std::string& path) {
  std::string csv = "id,x,y,radius,vx,vy,omega\n";
  const sim::Particles& p = world.particles();
  for (std::size_t i = 0; i < p.size(); ++i)  // shortest round-trip digits
    csv += fmt::format("{},{},{},{},{},{},{}\n", p.id[i], p.x[i], p.y[i], p.radius[i], p.vx[i], p.vy[i], p.omega[i]);
  sim::write_file_atomic(path, csv);
}

}  // namespace crater::gui
