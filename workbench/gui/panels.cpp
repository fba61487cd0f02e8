#include "workbench/gui/panels.hpp"
#include "sim/core/contact_walk.hpp"
#include "workbench/runs/kind.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "imgui.h"
#include "render/png_io.hpp"
#include "sim/protocols/bed_structure.hpp"
#include "workbench/gui/axis_plot.hpp"
#include "workbench/gui/chart_view.hpp"
#include "workbench/gui/energy_chart.hpp"
#include "workbench/gui/history_panel.hpp"
#include "workbench/gui/log_panel.hpp"
#include "workbench/gui/run_clock.hpp"
#include "workbench/gui/scene_hands.hpp"
#include "workbench/gui/scene_legend.hpp"
#include "workbench/gui/sweep_panel.hpp"
#include "workbench/recipe/schema.hpp"

namespace crater::gui {

namespace {

constexpr float kLeftWidth = 300.0f;
constexpr float kRightWidth = 430.0f;
constexpr ImGuiWindowFlags kFixed =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse;

void place(float x, float y, float w, float h) {
  ImGui::SetNextWindowPos(ImVec2(x, y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(w, h), ImGuiCond_Always);
}

void record(UiLayout& layout, const char* title) {
  const ImVec2 p = ImGui::GetWindowPos(), s = ImGui::GetWindowSize();
  layout.windows[title] = {p.x, p.y, s.x, s.y};
}

// ---------------------------------------------------------------- browser
void draw_browser(Workbench& wb, UiState& ui) {
  for (const std::string& group : runs::browser_groups()) {
    bool any = false;
    for (const auto& e : ui.catalogue) any = any || e.group == group;
    if (!any) continue;
    if (!ImGui::CollapsingHeader(group.c_str(), group == "beds" || group == "impacts"
                                                    ? ImGuiTreeNodeFlags_DefaultOpen
                                                    : 0))
      continue;
    for (const auto& e : ui.catalogue) {
      if (e.group != group) continue;
      const bool current = wb.has_recipe() && wb.recipe_path() == e.path;
      if (ImGui::Selectable(e.file.c_str(), current)) {
        try {
          wb.open(e.path);
          ui.edit_text.clear();
          ui.scene_dirty = true;
          if (wb.sweep()) ui.panel = "Sweep", ui.select_panel = true;  // its points, not one impact's plots
        } catch (const recipe::RecipeError& err) {
          wb.message = err.what();
        }
      }
      // The tooltip says what the file makes ("impact sweep of 14 x 3") before what it is for.
      if (ImGui::IsItemHovered()) {
        const std::string& what = e.problem.empty() ? e.description : e.problem;
        ImGui::SetTooltip("%s%s%s", e.kind_label.c_str(), e.kind_label.empty() || what.empty() ? "" : ": ",
                          what.c_str());
      }
    }
  }
}

// ---------------------------------------------------------------- run controls
void draw_controls(Workbench& wb, UiState& ui) {
  if (!wb.has_recipe()) {
    ImGui::TextWrapped("Open a recipe in the list above.");
    return;
  }
  ImGui::Text("%s (%s)", wb.recipe().name.c_str(), to_string(wb.recipe().kind).c_str());
  if (ImGui::Button(wb.playing() ? "Pause" : "Play")) wb.playing() ? wb.pause() : wb.play();
  ImGui::SameLine();
  if (ImGui::Button("Step")) wb.step_once();
  ImGui::SameLine();
  if (ImGui::Button("Reset")) {
    wb.reset();
    ui.scene_dirty = true;
  }
  ImGui::SetNextItemWidth(140);
  ImGui::InputInt("steps/frame", &wb.steps_per_frame, 10, 100);
  wb.steps_per_frame = std::clamp(wb.steps_per_frame, 1, 100000);
  if (!wb.run()) {  // a sweep (Play starts its runs) or a model's curves (nothing to play)
    if (wb.sweep()) draw_sweep_status(*wb.sweep());
    if (!wb.message.empty()) ImGui::TextWrapped("%s", wb.message.c_str());
    return;
  }
  const LiveStatus st = wb.run()->status();
  ImGui::Separator();
  ImGui::TextWrapped("%s", clock_text(run_clock(st)).c_str());
  if (!st.phase.empty()) ImGui::Text("phase: %s", st.phase.c_str());
  if (!st.bed_note.empty()) ImGui::TextWrapped("%s", st.bed_note.c_str());
  ImGui::ProgressBar(static_cast<float>(st.progress), ImVec2(-1, 0));
  ImGui::Text("steps = %llu", static_cast<unsigned long long>(st.steps));
  ImGui::Text("%.0f steps/s", wb.steps_per_second());
  ImGui::Text("%.3g particle-steps/s", wb.particle_steps_per_second());
  ImGui::Text("%zu particles", wb.run()->particle_count());
  if (st.impact) ImGui::Text("depth d = %.3f (%s)", st.impact->depth, st.impact->at_rest ? "at rest" : "max_time");
  if (!st.error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", st.error.c_str());
  ImGui::Separator();
  // Colour modes of the scene.
  static const render::ColourMode modes[] = {render::ColourMode::LocalPacking, render::ColourMode::Coordination,
                                             render::ColourMode::Speed,        render::ColourMode::Psi6,
                                             render::ColourMode::Overlap,      render::ColourMode::InitialX,
                                             render::ColourMode::Force,        render::ColourMode::Photoelastic,
                                             render::ColourMode::Pressure,     render::ColourMode::Shear};
  if (ImGui::BeginCombo("colour", render::mode_name(wb.colour))) {
    for (render::ColourMode m : modes)
      if (ImGui::Selectable(render::mode_name(m), m == wb.colour)) {
        wb.colour = m;
        ui.scene_dirty = true;
      }
    ImGui::EndCombo();
  }
  if (ImGui::Button("Snapshot scene")) ui.snapshot_scene = true;
  ImGui::SameLine();
  if (ImGui::Button(ui.recorder.recording() ? "Stop" : "Record")) {
    if (ui.recorder.recording())
      wb.message = ui.recorder.stop().message;
    else
      ui.recorder.start(ui.record_dir);
  }
  if (ui.recorder.recording()) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "REC %d", ui.recorder.frames());
  }
  ImGui::SameLine();
  if (ImGui::Button("Fit view")) {
    wb.zoom = 1.0;
    wb.pan_x = wb.pan_y = 0.0;
    ui.scene_dirty = true;
  }
  ImGui::Separator();
  draw_tools(wb);
  draw_history(wb);
  if (!wb.message.empty()) ImGui::TextWrapped("%s", wb.message.c_str());
}

// ---------------------------------------------------------------- scene
// The bed framed whole (render::frame_world leaves the ball out, so a ball
// far above would not shrink the bed), grown upward to take in a ball that
// rests on the surface or sits just above it, as it does at its release.
render::Camera whole_view(const sim::World& world, int w, int h) {
  render::Camera whole = render::frame_world(world, w, h, 2.0);
  const sim::Particles& p = world.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != sim::Kind::Projectile) continue;
    const double top = p.y[i] + p.radius[i] + 2.0;
    if (top <= whole.y1 || top > whole.y1 + 3.0 * p.radius[i]) break;
    const double height = top - whole.y0;
    const double width = std::max(whole.x1 - whole.x0, height * static_cast<double>(w) / static_cast<double>(h));
    return render::frame_region(0.5 * (whole.x0 + whole.x1), 0.5 * (whole.y0 + top), width, w, h);
  }
  return whole;
}

render::Camera scene_camera(const Workbench& wb, const sim::World& world, int w, int h) {
  const render::Camera whole = whole_view(world, w, h);
  const double cx = 0.5 * (whole.x0 + whole.x1) + wb.pan_x, cy = 0.5 * (whole.y0 + whole.y1) + wb.pan_y;
  return render::frame_region(cx, cy, (whole.x1 - whole.x0) / wb.zoom, w, h);
}

void draw_scene(Workbench& wb, UiState& ui, SceneCanvas& canvas, UiLayout& layout) {
  if (wb.sweep()) return draw_sweep_scene(*wb.sweep());
  if (wb.model()) return draw_model_scene(*wb.model(), wb.recipe());
  const std::shared_ptr<const sim::World> world = wb.shown_world();
  if (!world) {
    const std::string note = wb.run() ? wb.run()->status().bed_note : "";
    ImGui::TextWrapped("%s", !wb.has_recipe() ? "No recipe open."
                             : !note.empty()  ? note.c_str()
                                              : "Reading the bed from the cache...");
    return;
  }
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const int w = std::max(16, static_cast<int>(avail.x)), h = std::max(16, static_cast<int>(avail.y));
  render::RenderOptions opt;
  opt.width = w;
  opt.height = h;
  opt.mode = wb.colour;
  opt.background = {250, 250, 250, 255};
  const render::Camera camera = scene_camera(wb, *world, w, h);
  const ImTextureID texture = canvas.paint(*world, camera, opt);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::Image(texture, ImVec2(static_cast<float>(w), static_cast<float>(h)));
  // An Image is no interactive item (it never becomes active), so clicks and
  // drags are taken by an invisible button over it.
  ImGui::SetCursorScreenPos(origin);
  ImGui::InvisibleButton("scene", ImVec2(static_cast<float>(w), static_cast<float>(h)));
  layout.scene_image = {origin.x, origin.y, static_cast<float>(w), static_cast<float>(h)};
  const render::Viewport& vp = canvas.frame().viewport;
  layout.scene_origin_x = vp.origin_x;
  layout.scene_origin_y = vp.origin_y;
  layout.scene_scale = vp.scale;
  try {
    ui.recorder.add(canvas.image(), world->steps());
  } catch (const std::exception& e) {
    wb.message = std::string("recording stopped: ") + e.what();
    ui.recorder.stop();
  }
  const ImGuiIO& io = ImGui::GetIO();
  const SceneView view{origin, static_cast<float>(h), vp};
  if (ImGui::IsItemHovered() && io.MouseWheel != 0.0f) {
    // Zoom about the cursor: the world point under it stays put.
    const auto [mx, my] = scene_to_world(view, io.MousePos);
    const double cx = 0.5 * (camera.x0 + camera.x1), cy = 0.5 * (camera.y0 + camera.y1);
    const double factor = std::pow(1.25, static_cast<double>(io.MouseWheel));
    wb.zoom = std::clamp(wb.zoom * factor, 0.2, 200.0);
    wb.pan_x += (mx - cx) * (1.0 - 1.0 / factor);
    wb.pan_y += (my - cy) * (1.0 - 1.0 / factor);
  }
  scene_hands(wb, ui, *world, view);
  // The selection and its contacts, drawn over the picture.
  if (wb.selected_id >= 0 && static_cast<std::size_t>(wb.selected_id) < world->particles().size()) {
    const sim::Particles& p = world->particles();
    const std::uint32_t i = world->index_of(static_cast<std::uint32_t>(wb.selected_id));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const auto screen = [&](double x, double y) {
      return ImVec2(origin.x + static_cast<float>(vp.column(x)), origin.y + static_cast<float>(vp.row(y)));
    };
    const ImVec2 c = screen(p.x[i], p.y[i]);
    dl->AddCircle(c, static_cast<float>(p.radius[i] * vp.scale) + 2.0f, IM_COL32(255, 0, 200, 255), 0, 2.5f);
    const sim::Box& box = world->config().box;
    for (const ContactRow& r : contacts_of(*world, i)) {
      const double dx = box.wrap_dx(p.x[r.other] - p.x[i]), dy = p.y[r.other] - p.y[i];
      dl->AddLine(c, screen(p.x[i] + dx, p.y[i] + dy), IM_COL32(255, 0, 200, 255), 2.0f);
      dl->AddCircle(screen(p.x[i] + dx, p.y[i] + dy), static_cast<float>(p.radius[r.other] * vp.scale),
                    IM_COL32(255, 140, 0, 255), 0, 1.5f);
    }
  }
  draw_scene_legend(ImGui::GetWindowDrawList(), {origin, static_cast<float>(w)}, wb.colour, canvas.frame(),
                    world->config().box, opt.band_width);
  // Before Play: what the picture is (the cached bed, the ball at its release).
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const LiveStatus st = wb.run()->status();
  if (wb.scrubbed() >= 0) {
    const std::string note = scrub_note(wb);
    const ImVec2 at(origin.x + 8, origin.y + static_cast<float>(h) - 24);
    const float tw = ImGui::CalcTextSize(note.c_str()).x;
    dl->AddRectFilled(ImVec2(at.x - 4, at.y - 2), ImVec2(at.x + tw + 4, at.y + 18), IM_COL32(120, 0, 90, 200));
    dl->AddText(at, IM_COL32(255, 255, 255, 255), note.c_str());
  } else if (!wb.released() && !st.bed_note.empty()) {
    const ImVec2 at(origin.x + 8, origin.y + static_cast<float>(h) - 24);
    const float tw = ImGui::CalcTextSize(st.bed_note.c_str()).x;
    dl->AddRectFilled(ImVec2(at.x - 4, at.y - 2), ImVec2(at.x + tw + 4, at.y + 18), IM_COL32(0, 0, 0, 160));
    dl->AddText(at, IM_COL32(255, 255, 255, 255), st.bed_note.c_str());
  }
  if (ui.snapshot_scene) {
    ui.snapshot_scene = false;
    try {
      render::write_png(ui.snapshot_path, canvas.image());
      wb.message = "scene written to " + ui.snapshot_path;
    } catch (const std::exception& e) {
      wb.message = e.what();
    }
  }
}

// ---------------------------------------------------------------- parameters
void draw_parameters(Workbench& wb, UiState& ui) {
  if (!wb.has_recipe()) return;
  const recipe::Recipe& r = wb.recipe();
  ImGui::TextWrapped("Type a value and press Enter: it is checked as `crater check --set` checks it. "
                     "Each key's tag says what an edit restarts (hover it); a restart is asked first.");
  if (draw_edit_confirm(wb, ui.edit)) {
    ui.edit_text.clear();
    ui.scene_dirty = true;
  }
  ImGui::SetNextItemWidth(250);
  char save[256];
  std::snprintf(save, sizeof save, "%s", ui.save_path.c_str());
  if (ImGui::InputText("##save", save, sizeof save)) ui.save_path = save;
  ImGui::SameLine();
  if (ImGui::Button("Save as recipe")) {
    try {
      wb.save_as(ui.save_path);
      wb.message = "saved " + ui.save_path;
    } catch (const std::exception& e) {
      wb.message = e.what();
    }
  }
  if (!wb.edits().empty()) {
    std::string edits;
    for (const auto& e : wb.edits()) edits += (edits.empty() ? "" : ", ") + e;
    ImGui::TextWrapped("edits: %s", edits.c_str());
  }
  std::string open_section = "#";
  bool shown = false;
  for (const recipe::KeySpec& key : recipe::schema()) {
    if (!key.used_by(r.kind) || !key.get) continue;
    const std::string section = key.section().empty() ? "(top level)" : key.section();
    if (section != open_section) {
      open_section = section;
      if (section == ui.edit.reveal) ImGui::SetNextItemOpen(true);
      shown = ImGui::CollapsingHeader(
          section.c_str(), section == runs::kind_of(r.kind).own_section ? ImGuiTreeNodeFlags_DefaultOpen : 0);
    }
    if (!shown) continue;
    ImGui::PushID(key.path.c_str());
    draw_rule_tag(row_effect(wb, ui.edit, key));
    ImGui::SameLine();
    auto it = ui.edit_text.find(key.path);
    if (it == ui.edit_text.end())
      it = ui.edit_text.emplace(key.path, recipe::format_value(key.get(r))).first;
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, "%s", it->second.c_str());
    ImGui::SetNextItemWidth(120);
    if (ImGui::InputText("##v", buffer, sizeof buffer, ImGuiInputTextFlags_EnterReturnsTrue)) {
      const std::string refused = request_edit(wb, ui.edit, key.path, buffer);
      if (ui.edit.pending) it->second = buffer;  // the field being asked about keeps its text
      else ui.edit_text.clear();
      if (refused.empty()) ui.scene_dirty = true;
    } else {
      it->second = buffer;
    }
    ImGui::SameLine();
    ImGui::Text("%s %s", key.name().c_str(), recipe::unit_suffix(key).c_str());
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s\nvalid: %s", key.description.c_str(), recipe::valid_text(key).c_str());
    ImGui::PopID();
  }
}

PlotSeries line_of(std::vector<double> x, std::vector<double> y) {
  PlotSeries s;
  s.x = std::move(x);
  s.y = std::move(y);
  return s;
}

PlotAxes time_axes(const char* x_label, const char* y_label, float height) {
  PlotAxes a;
  a.x_label = x_label;
  a.y_label = y_label;
  a.height = height;
  return a;
}

// One quantity of a run's samples against their time, in the panels' plot.
template <class Sample, class Time, class Get>
void history_plot(const char* id, const std::vector<Sample>& samples, Time time, Get get, const PlotAxes& axes) {
  PlotSeries line;
  for (const Sample& s : samples) {
    line.x.push_back(time(s));
    line.y.push_back(get(s));
  }
  axis_plot(id, {line}, axes);
}

// ---------------------------------------------------------------- bed preparation
void draw_bed(Workbench& wb) {
  if (!wb.run()) return;
  const LiveStatus st = wb.run()->status();
  ImGui::Text("phase: %s  (%.0f%% of the planned time)", st.phase.empty() ? "-" : st.phase.c_str(),
              100.0 * st.progress);
  if (st.bed) {
    const sim::BedDiagnostics& d = *st.bed;
    ImGui::Text("bulk packing %.4f  coordination %.2f (non-rattlers %.2f)", d.packing_bulk, d.coordination,
                d.coordination_nonrattlers);
    ImGui::Text("surface %.2f +- %.2f  largest overlap %.4f", d.surface_height, d.surface_roughness, d.max_overlap);
    PlotAxes profile_axes;
    profile_axes.x_label = "height above the floor [d_g]";
    profile_axes.y_label = "packing fraction";
    profile_axes.y_min = 0.6;
    profile_axes.y_max = 0.95;
    axis_plot("profile", {line_of(d.packing_height, d.packing_profile)}, profile_axes);
  }
  // Histories on the run's clock.
  const auto history = [&](const char* id, const char* y_label, auto get) {
    history_plot(id, st.bed_samples, [](const BedSample& s) { return s.t; }, get,
                 time_axes("t [(d_g/g)^1/2]", y_label, 84.0f));
  };
  history("packing", "bulk packing fraction", [](const BedSample& s) { return s.packing_bulk; });
  history("coordination", "coordination (contacts/grain)", [](const BedSample& s) { return s.coordination; });
  history("ke", "log10 KE/grain [m_g g d_g]",
          [](const BedSample& s) { return std::log10(std::max(s.kinetic_per_grain, 1e-12)); });
  history("wall_h", "wall height [d_g]", [](const BedSample& s) { return s.wall_height; });  // NaN: no wall, no line
  history("wall_f", "wall force [m_g g]", [](const BedSample& s) { return s.wall_force; });
  std::vector<double> centres, counts(st.overlap_histogram.begin(), st.overlap_histogram.end());
  for (std::size_t i = 0; i < counts.size(); ++i) centres.push_back((static_cast<double>(i) + 0.5) * st.overlap_bin);
  PlotAxes hist_axes;
  hist_axes.x_label = "overlap [d_g] (last bin: all deeper)";
  hist_axes.y_label = "contacts";
  hist_axes.bars = true;
  axis_plot("overlap", {line_of(centres, counts)}, hist_axes);
}

// ---------------------------------------------------------------- impact energy
void draw_energy(Workbench& wb) {
  if (!wb.run()) return;
  const LiveStatus st = wb.run()->status();
  ImGui::TextWrapped("%s", clock_text(run_clock(st)).c_str());
  if (st.impact_samples.empty()) {
    ImGui::TextWrapped("No impact running yet (open an impact recipe and press Play).");
    return;
  }
  const ImpactSample& last = st.impact_samples.back();
  ImGui::Text("depth s = %.3f d_g  speed = %.3f (g d_g)^1/2", last.depth, last.speed);
  // The paper's Fig. 2, live.
  const LiveLedger ledger = live_ledger(st);
  const render::LineChart fig2 = live_fig2(ledger);
  ImGui::TextWrapped("Fig. 2: energy / E0, E0 = %.4g m_g g d_g (%s)", ledger.run.E0,
              ledger.final ? "the run's m_b g H" : "so far: 1/2 m_b v0^2 + m_b g s(t)");
  std::vector<PlotSeries> series;
  for (std::size_t i = 0; i < fig2.series.size(); ++i) {
    const render::Series& f = fig2.series[i];
    PlotSeries line = line_of(f.x, f.y);
    line.label = plain_label(f.label);
    line.colour = colour_from_hex(f.colour.empty() ? render::palette_colour(i) : f.colour);
    series.push_back(std::move(line));
  }
  PlotAxes fig2_axes;
  fig2_axes.x_label = "t since release [(d_g/g)^1/2]";
  fig2_axes.y_label = "energy / E0";
  fig2_axes.y_min = fig2.ymin;
  fig2_axes.y_max = fig2.ymax;
  fig2_axes.height = 210.0f;
  fig2_axes.legend = true;
  fig2_axes.paper = true;
  axis_plot("fig2", series, fig2_axes);
  const auto plot = [&](const char* id, const char* y_label, auto get) {
    history_plot(id, st.impact_samples, [](const ImpactSample& s) { return s.energy.t; }, get,
                 time_axes("t since release [(d_g/g)^1/2]", y_label, 88.0f));
  };
  plot("depth", "ball depth s [d_g]", [](const ImpactSample& s) { return s.depth; });
  plot("speed", "ball speed -v_y [(g d_g)^1/2]", [](const ImpactSample& s) { return s.speed; });
  const double E0 = ledger.run.E0;
  plot("log_kg", "log10 K_g / E0", [E0](const ImpactSample& s) {
    const double k = (s.energy.grain_kinetic_trans + s.energy.grain_kinetic_rot) / E0;
    return k > 0.0 ? std::log10(k) : std::nan("");  // the bed at rest at release has none: no point
  });
  if (st.impact) ImGui::Text("final depth d = %.4f d_g, H = %.3f d_g", st.impact->depth, st.impact->H);
}

// ---------------------------------------------------------------- inspection
void draw_inspect(Workbench& wb) {
  const std::shared_ptr<const sim::World> world = wb.run() ? wb.run()->world() : nullptr;
  if (!world || wb.selected_id < 0 || static_cast<std::size_t>(wb.selected_id) >= world->particles().size()) {
    ImGui::TextWrapped("Click a grain or the ball in the scene.");
    return;
  }
  const sim::Particles& p = world->particles();
  const std::uint32_t i = world->index_of(static_cast<std::uint32_t>(wb.selected_id));
  static const char* kinds[] = {"grain", "fixed (floor)", "projectile", "wall"};
  ImGui::Text("id %ld  kind %s", wb.selected_id, kinds[static_cast<int>(p.kind[i])]);
  ImGui::Text("position (%.4f, %.4f)  radius %.4f", p.x[i], p.y[i], p.radius[i]);
  ImGui::Text("velocity (%.4g, %.4g)  omega %.4g", p.vx[i], p.vy[i], p.omega[i]);
  const std::vector<ContactRow> rows = contacts_of(*world, i);
  ImGui::Text("%zu contacts (spring forces k_n delta, k_t |xi|)", rows.size());
  if (ImGui::BeginTable("contacts", 4, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg)) {
    ImGui::TableSetupColumn("with id");
    ImGui::TableSetupColumn("overlap");
    ImGui::TableSetupColumn("F_n");
    ImGui::TableSetupColumn("F_t");
    ImGui::TableHeadersRow();
    for (const ContactRow& r : rows) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%u", p.id[r.other]);
      ImGui::TableNextColumn();
      ImGui::Text("%.5f", r.overlap);
      ImGui::TableNextColumn();
      ImGui::Text("%.4g", r.fn);
      ImGui::TableNextColumn();
      ImGui::Text("%.4g", r.ft);
    }
    ImGui::EndTable();
  }
}

}  // namespace

std::vector<ContactRow> contacts_of(const sim::World& world, std::uint32_t index) {
  std::vector<ContactRow> rows;
  sim::for_each_contact(world, [&](const sim::ListedPair& c) {
    if (c.i != index && c.j != index) return;
    rows.push_back({c.i == index ? c.j : c.i, c.overlap, c.elastic_normal_force(), c.spring_force()});
  });
  return rows;
}

std::string panel_title(const std::string& name) {
  std::string t = name;
  for (auto& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (t == "parameters" || t == "params") return "Parameters";
  if (t == "bed") return "Bed";
  if (t == "energy" || t == "impact") return "Energy";
  if (t == "inspect") return "Inspect";
  if (t == "log") return "Log";
  if (t == "sweep") return "Sweep";
  return "";
}

UiLayout draw_workbench(Workbench& wb, UiState& ui, SceneCanvas& canvas, int width, int height) {
  UiLayout layout;
  const float W = static_cast<float>(width), H = static_cast<float>(height);
  const float browser_h = std::floor(H * 0.42f);

  place(0, 0, kLeftWidth, browser_h);
  ImGui::Begin("Experiments", nullptr, kFixed);
  record(layout, "Experiments");
  draw_browser(wb, ui);
  ImGui::End();

  place(0, browser_h, kLeftWidth, H - browser_h);
  ImGui::Begin("Run", nullptr, kFixed);
  record(layout, "Run");
  draw_controls(wb, ui);
  ImGui::End();

  place(kLeftWidth, 0, W - kLeftWidth - kRightWidth, H);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(2, 2));
  ImGui::Begin("Scene", nullptr, kFixed | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  ImGui::PopStyleVar();
  record(layout, "Scene");
  draw_scene(wb, ui, canvas, layout);
  ImGui::End();

  place(W - kRightWidth, 0, kRightWidth, H);
  ImGui::Begin("Panels", nullptr, kFixed);
  record(layout, "Panels");
  if (ImGui::BeginTabBar("tabs")) {
    for (const char* title : {"Parameters", "Bed", "Energy", "Inspect", "Log", "Sweep"}) {
      const ImGuiTabItemFlags flags = ui.select_panel && ui.panel == title ? ImGuiTabItemFlags_SetSelected : 0;
      if (ImGui::BeginTabItem(title, nullptr, flags)) {
        if (!ui.select_panel) ui.panel = title;
        const std::string t = title;
        if (t == "Parameters") draw_parameters(wb, ui);
        if (t == "Bed") draw_bed(wb);
        if (t == "Energy") draw_energy(wb);
        if (t == "Inspect") draw_inspect(wb);
        if (t == "Log") draw_log(wb);
        if (t == "Sweep" && wb.sweep()) draw_sweep_table(*wb.sweep());
        if (t == "Sweep" && !wb.sweep()) ImGui::TextWrapped("Open a sweep recipe: its points are listed here.");
        ImGui::EndTabItem();
      }
    }
    ImGui::EndTabBar();
  }
  ui.select_panel = false;
  ImGui::End();
  return layout;
}

}  // namespace crater::gui
