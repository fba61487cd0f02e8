// The script action dump-readout: what the Run and Inspect panels show, as
// JSON, so tests assert on the readout rather than on pixels of text.
#include <fstream>
#include <stdexcept>

#include "workbench/gui/script.hpp"

namespace crater::gui {

void write_readout(Workbench& wb, const UiState& ui, const UiLayout& layout, const std::string& path) {
  std::ofstream out(path);
  out.precision(17);
  const LiveStatus st = wb.run() ? wb.run()->status() : LiveStatus{};
  out << "{\n  \"steps\": " << st.steps << ",\n  \"sim_time\": " << st.sim_time
      << ",\n  \"steps_per_second\": " << wb.steps_per_second()
      << ",\n  \"particle_steps_per_second\": " << wb.particle_steps_per_second()
      << ",\n  \"particles\": " << (wb.run() ? wb.run()->particle_count() : 0)
      << ",\n  \"released\": " << (wb.released() ? "true" : "false") << ",\n  \"edits\": [";
  for (std::size_t k = 0; k < wb.edits().size(); ++k) out << (k ? ", " : "") << '"' << wb.edits()[k] << '"';
  out << "],\n  \"recording\": " << (ui.recorder.recording() ? "true" : "false")
      << ",\n  \"recorded_frames\": " << ui.recorder.frames() << ",\n  \"impact_samples\": " << st.impact_samples.size()
      << ",\n  \"scene\": {\"x\": " << layout.scene_image.x << ", \"y\": " << layout.scene_image.y
      << ", \"w\": " << layout.scene_image.w << ", \"h\": " << layout.scene_image.h
      << ", \"origin_x\": " << layout.scene_origin_x << ", \"origin_y\": " << layout.scene_origin_y
      << ", \"scale\": " << layout.scene_scale << "},\n  \"selected_id\": " << wb.selected_id << ",\n  \"contacts\": [";
  const auto world = wb.run() ? wb.run()->world() : nullptr;
  if (world && wb.selected_id >= 0 && static_cast<std::size_t>(wb.selected_id) < world->particles().size()) {
    const std::uint32_t i = world->index_of(static_cast<std::uint32_t>(wb.selected_id));
    bool first = true;
    for (const ContactRow& r : contacts_of(*world, i)) {
      out << (first ? "" : ", ") << world->particles().id[r.other];
      first = false;
    }
  }
  out << "]\n}\n";
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace crater::gui
