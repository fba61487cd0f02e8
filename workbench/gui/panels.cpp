#include "workbench/gui/panels.hpp"
#include "sim/core/contact_walk.hpp"
#include "workbench/runs/kind.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "imgui.h"
#include "render/png_io.hpp"
#include "sim/protocols/bed_structure.hpp"
#include "workbench/gui/edit_policy.hpp"
#include "workbench/gui/scene_legend.hpp"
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

std::vector<float> to_floats(const std::vector<double>& v) { return {v.begin(), v.end()}; }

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
  const LiveStatus st = wb.run()->status();
  ImGui::Separator();
  ImGui::Text("stage: %s", st.stage.c_str());
  if (!st.phase.empty()) ImGui::Text("phase: %s", st.phase.c_str());
  ImGui::ProgressBar(static_cast<float>(st.progress), ImVec2(-1, 0));
  ImGui::Text("t = %.4f  steps = %llu", st.sim_time, static_cast<unsigned long long>(st.steps));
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
                                             render::ColourMode::Force};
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
  if (!wb.message.empty()) ImGui::TextWrapped("%s", wb.message.c_str());
}

// ---------------------------------------------------------------- scene
render::Camera scene_camera(const Workbench& wb, const sim::World& world, int w, int h) {
  const render::Camera whole = render::frame_world(world, w, h, 2.0);
  const double cx = 0.5 * (whole.x0 + whole.x1) + wb.pan_x, cy = 0.5 * (whole.y0 + whole.y1) + wb.pan_y;
  return render::frame_region(cx, cy, (whole.x1 - whole.x0) / wb.zoom, w, h);
}

// The particle under world point (x, y), or -1.
long pick(const sim::World& world, double x, double y) {
  const sim::Particles& p = world.particles();
  const sim::Box& box = world.config().box;
  long best = -1;
  double best_d = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double dx = box.periodic_x ? box.wrap_dx(p.x[i] - x) : p.x[i] - x, dy = p.y[i] - y;
    const double d2 = dx * dx + dy * dy;
    if (d2 <= p.radius[i] * p.radius[i] && d2 < best_d) {
      best_d = d2;
      best = static_cast<long>(p.id[i]);
    }
  }
  return best;
}

void draw_scene(Workbench& wb, UiState& ui, SceneCanvas& canvas, UiLayout& layout) {
  const std::shared_ptr<const sim::World> world = wb.run() ? wb.run()->world() : nullptr;
  if (!world) {
    ImGui::TextWrapped(wb.has_recipe() ? "Waiting for the first state (press Play or Step; an impact's bed "
                                         "may be being prepared)."
                                       : "No recipe open.");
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
  const auto to_world = [&](ImVec2 s) {
    return std::pair<double, double>{vp.origin_x + (s.x - origin.x) / vp.scale,
                                     vp.origin_y + (static_cast<double>(h) - (s.y - origin.y)) / vp.scale};
  };
  if (ImGui::IsItemHovered() && io.MouseWheel != 0.0f) {
    // Zoom about the cursor: the world point under it stays put.
    const auto [mx, my] = to_world(io.MousePos);
    const double cx = 0.5 * (camera.x0 + camera.x1), cy = 0.5 * (camera.y0 + camera.y1);
    const double factor = std::pow(1.25, static_cast<double>(io.MouseWheel));
    wb.zoom = std::clamp(wb.zoom * factor, 0.2, 200.0);
    wb.pan_x += (mx - cx) * (1.0 - 1.0 / factor);
    wb.pan_y += (my - cy) * (1.0 - 1.0 / factor);
  }
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    wb.pan_x -= static_cast<double>(io.MouseDelta.x) / vp.scale;
    wb.pan_y += static_cast<double>(io.MouseDelta.y) / vp.scale;
  }
  if (ImGui::IsItemDeactivated() && io.MouseDragMaxDistanceSqr[0] < io.MouseDragThreshold * io.MouseDragThreshold) {
    const auto [x, y] = to_world(io.MousePos);
    wb.selected_id = pick(*world, x, y);
    if (wb.selected_id >= 0) {
      ui.panel = "Inspect";
      ui.select_panel = true;
    }
  }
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
  ImGui::TextWrapped("Type a value and press Enter: it is checked as `crater check --set` checks it, "
                     "and the run restarts.");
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
      shown = ImGui::CollapsingHeader(
          section.c_str(), section == runs::kind_of(r.kind).own_section ? ImGuiTreeNodeFlags_DefaultOpen : 0);
    }
    if (!shown) continue;
    ImGui::PushID(key.path.c_str());
    const EditRule rule = edit_rule(key.path, r.kind);
    if (!edit_refusal(key.path, r.kind, wb.released()).empty()) {
      // Locked: the value, unit and range, and why it cannot change here.
      ImGui::TextDisabled("%-12s", recipe::format_value(key.get(r)).c_str());
      ImGui::SameLine();
      ImGui::TextDisabled("%s %s  [%s]", key.name().c_str(), recipe::unit_suffix(key).c_str(),
                          recipe::valid_text(key).c_str());
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s\nlocked: %s", key.description.c_str(), rule.why_locked.c_str());
      ImGui::PopID();
      continue;
    }
    auto it = ui.edit_text.find(key.path);
    if (it == ui.edit_text.end())
      it = ui.edit_text.emplace(key.path, recipe::format_value(key.get(r))).first;
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, "%s", it->second.c_str());
    ImGui::SetNextItemWidth(120);
    if (ImGui::InputText("##v", buffer, sizeof buffer, ImGuiInputTextFlags_EnterReturnsTrue)) {
      const std::string refused = wb.set(key.path, buffer);
      ui.edit_text.clear();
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
    const std::vector<float> profile = to_floats(d.packing_profile);
    ImGui::PlotLines("##profile", profile.data(), static_cast<int>(profile.size()), 0,
                     "packing fraction vs height (floor left, surface right)", 0.6f, 0.95f, ImVec2(ImGui::GetContentRegionAvail().x, 90));
  }
  const auto series = [&](const char* label, auto get, bool log, float lo, float hi) {
    std::vector<float> v;
    for (const BedSample& s : st.bed_samples) {
      const double x = get(s);
      v.push_back(static_cast<float>(log ? std::log10(std::max(x, 1e-12)) : x));
    }
    char overlay[128];
    std::snprintf(overlay, sizeof overlay, "%s: %.4g", label, v.empty() ? 0.0 : (log ? std::pow(10.0, v.back()) : v.back()));
    ImGui::PlotLines(label, v.data(), static_cast<int>(v.size()), 0, overlay, lo, hi, ImVec2(ImGui::GetContentRegionAvail().x - 110.0f, 56));
  };
  series("packing", [](const BedSample& s) { return s.packing_bulk; }, false, FLT_MAX, FLT_MAX);
  series("coordination", [](const BedSample& s) { return s.coordination; }, false, FLT_MAX, FLT_MAX);
  series("log10 KE/grain", [](const BedSample& s) { return s.kinetic_per_grain; }, true, FLT_MAX, FLT_MAX);
  series("wall height", [](const BedSample& s) { return std::isnan(s.wall_height) ? 0.0 : s.wall_height; }, false,
         FLT_MAX, FLT_MAX);
  series("wall force", [](const BedSample& s) { return s.wall_force; }, false, FLT_MAX, FLT_MAX);
  const std::vector<float> hist = to_floats(st.overlap_histogram);
  char overlay[96];
  std::snprintf(overlay, sizeof overlay, "overlap histogram, bins of %.4f d_g", st.overlap_bin);
  ImGui::PlotHistogram("##overlap", hist.data(), static_cast<int>(hist.size()), 0, overlay, 0.0f, FLT_MAX,
                       ImVec2(ImGui::GetContentRegionAvail().x, 70));
}

// ---------------------------------------------------------------- impact energy
void draw_energy(Workbench& wb) {
  if (!wb.run()) return;
  const LiveStatus st = wb.run()->status();
  if (st.impact_samples.empty()) {
    ImGui::TextWrapped("No impact running (open an impact recipe and press Play).");
    return;
  }
  const ImpactSample& last = st.impact_samples.back();
  ImGui::Text("t = %.3f  depth s = %.3f  speed = %.3f", last.energy.t, last.depth, last.speed);
  const auto series = [&](const char* label, auto get) {
    std::vector<float> v;
    for (const ImpactSample& s : st.impact_samples) v.push_back(static_cast<float>(get(s)));
    char overlay[96];
    std::snprintf(overlay, sizeof overlay, "%s: %.4g", label, v.back());
    ImGui::PlotLines(label, v.data(), static_cast<int>(v.size()), 0, overlay, FLT_MAX, FLT_MAX, ImVec2(ImGui::GetContentRegionAvail().x - 110.0f, 44));
  };
  // The paper's Fig. 2 channels [m_g g d_g].
  series("ball depth s", [](const ImpactSample& s) { return s.depth; });
  series("ball speed", [](const ImpactSample& s) { return s.speed; });
  series("K_b", [](const ImpactSample& s) { return s.energy.ball_kinetic; });
  series("K_g", [](const ImpactSample& s) { return s.energy.grain_kinetic_trans + s.energy.grain_kinetic_rot; });
  series("dU_g", [](const ImpactSample& s) { return s.energy.grain_potential; });
  series("D_gg^n", [](const ImpactSample& s) { return s.energy.gg_normal; });
  series("D_gg^t", [](const ImpactSample& s) { return s.energy.gg_tangential; });
  series("D_bg", [](const ImpactSample& s) { return s.energy.bg_normal + s.energy.bg_tangential; });
  series("dE_elastic", [](const ImpactSample& s) { return s.energy.elastic_change; });
  series("log10 K_g", [](const ImpactSample& s) {
    return std::log10(std::max(s.energy.grain_kinetic_trans + s.energy.grain_kinetic_rot, 1e-12));
  });
  if (st.impact) ImGui::Text("final depth d = %.4f, H = %.3f", st.impact->depth, st.impact->H);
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
    for (const char* title : {"Parameters", "Bed", "Energy", "Inspect"}) {
      const ImGuiTabItemFlags flags = ui.select_panel && ui.panel == title ? ImGuiTabItemFlags_SetSelected : 0;
      if (ImGui::BeginTabItem(title, nullptr, flags)) {
        if (!ui.select_panel) ui.panel = title;
        const std::string t = title;
        if (t == "Parameters") draw_parameters(wb, ui);
        if (t == "Bed") draw_bed(wb);
        if (t == "Energy") draw_energy(wb);
        if (t == "Inspect") draw_inspect(wb);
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
