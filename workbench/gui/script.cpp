#include "workbench/gui/script.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "render/png_io.hpp"
#include "sim/io/atomic_file.hpp"
#include "workbench/files/output_schema.hpp"
#include "workbench/recipe/schema.hpp"

namespace crater::gui {

namespace {
// How a sweep ended, for the script's log; a failed run or sweep stops the script.
void print_sweep_end(const LiveSweep& s) {
  const SweepView& v = s.view();
  std::printf("workbench: sweep %s, %zu of %zu points done -> %s\n", v.stage.c_str(), v.done, v.rows.size(),
              s.folder().c_str());
  if (!v.error.empty()) throw std::runtime_error("the sweep failed: " + v.error);
  for (const SweepRow& r : v.rows)
    if (r.state == PointState::Failed) throw std::runtime_error("the sweep's run " + r.label + " failed");
}

std::string last_refusal;
// A refused `set` must be answered by the next line's expect-refused, or the
// script stops there: an edit that did not take would otherwise let the rest
// of the script run on the wrong recipe and exit 0.
bool refusal_unanswered = false;

// The Parameters tab's section of a key, opened for a script's edit to show its row.
std::string section_of(const std::string& key) {
  const recipe::KeySpec* spec = recipe::find_key(key);
  return spec ? spec->section() : "";
}

// The whole-number argument of `action` (run, frames, spf), or the script stops.
template <class T>
T count_argument(std::istringstream& in, const std::string& raw) {
  std::string token;
  in >> token;
  std::size_t used = 0;
  long long v = -1;
  try {
    v = std::stoll(token, &used);
  } catch (const std::exception&) {
  }
  if (token.empty() || used != token.size() || v < 0)
    throw std::runtime_error("expected a whole number >= 0 in: " + raw);
  return static_cast<T>(v);
}
}  // namespace

void run_script_line(const std::string& raw, ScriptHost& host) {
  const std::string line = raw.substr(0, raw.find('#'));
  std::istringstream in(line);
  std::string action;
  if (!(in >> action)) return;
  if (refusal_unanswered && action != "expect-refused") {
    refusal_unanswered = false;
    throw std::runtime_error("the set before this line was refused: " + last_refusal);
  }
  Workbench& wb = host.workbench();
  UiState& ui = host.ui();
  const auto rest = [&] {
    std::string r;
    std::getline(in, r);
    const auto b = r.find_first_not_of(" \t");
    return b == std::string::npos ? std::string() : r.substr(b);
  };
  if (action == "open") {
    wb.open(rest());
    if (wb.run()) wb.run()->wait_opened();  // the cached bed is on screen, as a user sees it a moment later
    ui.edit_text.clear();
    host.frame();
  } else if (action == "set") {
    std::string key;
    in >> key;
    last_refusal = wb.set(key, rest());
    refusal_unanswered = !last_refusal.empty();
    ui.edit.reveal = section_of(key);
    if (wb.run()) wb.run()->wait_opened();  // the restarted run's bed is on screen, as after open
    ui.edit_text.clear();
    host.frame();
  } else if (action == "ask") {
    // Typed and Enter pressed, in the Parameters tab: applied at once, or
    // the confirmation drawn (two frames: a new dialog is sized on its first).
    std::string key;
    in >> key;
    const std::string value = rest();
    ui.panel = panel_title("parameters");
    ui.select_panel = true;
    last_refusal = request_edit(wb, ui.edit, key, value);
    ui.edit.reveal = section_of(key);
    refusal_unanswered = !last_refusal.empty();
    ui.edit_text.clear();
    if (ui.edit.pending) ui.edit_text[key] = value;
    host.frame();
    host.frame();
  } else if (action == "confirm" || action == "cancel") {
    if (!ui.edit.pending) throw std::runtime_error("no edit is waiting for its confirmation: " + raw);
    if (action == "cancel") {
      cancel_edit(ui.edit);
    } else {
      last_refusal = confirm_edit(wb, ui.edit);
      refusal_unanswered = !last_refusal.empty();
    }
    if (wb.run()) wb.run()->wait_opened();  // the restarted run's bed is on screen, as after open
    ui.edit_text.clear();
    host.frame();
  } else if (action == "expect-refused") {
    refusal_unanswered = false;
    const std::string text = rest();
    if (last_refusal.empty() || last_refusal.find(text) == std::string::npos)
      throw std::runtime_error("expected the last set to be refused with \"" + text + "\", got \"" +
                               last_refusal + "\"");
  } else if (action == "run") {
    wb.run_steps(count_argument<unsigned long long>(in, raw));
    host.frame();
  } else if (action == "finish") {
    wb.finish();
    host.frame();
    const LiveStatus st = wb.run() ? wb.run()->status() : LiveStatus{};
    if (!st.error.empty()) throw std::runtime_error("the run failed: " + st.error);
    if (st.impact) std::printf("workbench: finished, depth d = %.17g\n", st.impact->depth);
    if (wb.sweep()) print_sweep_end(*wb.sweep());
  } else if (action == "step") {
    wb.step_once();
    if (wb.run()) wb.run()->wait_idle();
    host.frame();
  } else if (action == "reset") {
    wb.reset();
    if (wb.run()) wb.run()->wait_opened();
    host.frame();
  } else if (action == "play") {
    wb.play();
  } else if (action == "pause") {
    wb.pause();
  } else if (action == "frames") {
    const int n = count_argument<int>(in, raw);
    for (int k = 0; k < n; ++k) {
      host.frame();
      if (wb.run() && wb.playing()) wb.run()->wait_idle();
    }
  } else if (action == "spf") {
    wb.steps_per_frame = count_argument<decltype(wb.steps_per_frame)>(in, raw);
  } else if (action == "colour" || action == "color") {
    const auto mode = render::parse_mode(rest());
    if (!mode) throw std::runtime_error("unknown colour mode in: " + raw);
    wb.colour = *mode;
    host.frame();
  } else if (action == "click") {
    float x = 0, y = 0;
    in >> x >> y;
    host.click(x, y);
  } else if (action == "scroll") {
    float x = 0, y = 0, w = 0;
    in >> x >> y >> w;
    host.scroll(x, y, w);
  } else if (action == "mouse-down" || action == "mouse-move" || action == "mouse-up") {
    float x = 0, y = 0;
    if (!(in >> x >> y)) throw std::runtime_error("expected X Y in: " + raw);
    static bool down = false;
    if (action == "mouse-down") {
      host.mouse(x, y, false);  // hover first, as a real mouse arrives
      down = true;
    }
    if (action == "mouse-up") down = false;
    host.mouse(x, y, down);
  } else if (action == "tool") {
    const std::string name = rest();
    if (name == "look") wb.tool = Workbench::Tool::Look;
    else if (name == "pull") wb.tool = Workbench::Tool::Pull;
    else if (name == "aim") wb.tool = Workbench::Tool::Aim;
    else throw std::runtime_error("unknown tool (look, pull, aim) in: " + raw);
    host.frame();
  } else if (action == "scrub") {
    std::string token;
    in >> token;
    long k = 0;
    std::size_t used = 0;
    try {
      k = std::stol(token, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (token.empty() || used != token.size()) throw std::runtime_error("expected a state index in: " + raw);
    const long n = wb.run() ? static_cast<long>(wb.run()->history().states) : 0;
    if (n == 0) throw std::runtime_error("no history to scrub yet: " + raw);
    if (k < 0) k += n;
    if (k < 0 || k >= n) throw std::runtime_error("the history holds states 0 to " + std::to_string(n - 1) + ": " + raw);
    wb.scrub(k);
    host.frame();
  } else if (action == "live") {
    wb.live();
    host.frame();
  } else if (action == "branch") {
    const std::string refused = wb.branch();
    if (!refused.empty()) throw std::runtime_error("branch refused: " + refused);
    host.frame();
  } else if (action == "dump-log") {
    std::string text;
    for (const std::string& l : wb.log().lines()) text += l + "\n";
    sim::write_file_atomic(rest(), text);
  } else if (action == "panel") {
    const std::string title = panel_title(rest());
    if (title.empty()) throw std::runtime_error("unknown panel in: " + raw);
    ui.panel = title;
    ui.select_panel = true;
    host.frame();
  } else if (action == "save") {
    wb.save_as(rest());
  } else if (action == "snapshot") {
    ui.snapshot_path = rest();
    ui.snapshot_scene = true;
    host.frame();
  } else if (action == "record-start") {
    ui.record_dir = rest();
    ui.recorder.start(ui.record_dir);
  } else if (action == "record-stop") {
    const render::MovieResult movie = ui.recorder.stop();
    std::printf("workbench: %d frames recorded; %s\n", ui.recorder.frames(), movie.message.c_str());
  } else if (action == "dump-readout") {
    write_readout(wb, ui, host.layout(), rest());
  } else if (action == "dump-world") {
    const auto world = wb.shown_world();
    if (!world) throw std::runtime_error("no state to dump yet: " + raw);
    write_world_csv(*world, rest());
  } else if (action == "sweep-wait") {
    const std::size_t n = count_argument<std::size_t>(in, raw);
    if (!wb.sweep()) throw std::runtime_error("no sweep recipe is open: " + raw);
    wb.play();
    wb.sweep()->wait_done(n);
    host.frame();
    if (wb.sweep()->view().done < n) print_sweep_end(*wb.sweep());
  } else if (action == "dump-model") {
    if (!wb.model()) throw std::runtime_error("no model recipe is open: " + raw);
    write_model_csv(wb.model()->figure(wb.recipe().model), rest());
  } else if (action == "screenshot") {
    host.screenshot(rest());
  } else {
    throw std::runtime_error("unknown script action: " + raw);
  }
}

void write_model_csv(const runs::PonceletFigure& figure, const std::string& path) {
  files::write_csv_file(path, figure.csv);
}

void run_script_file(const std::string& path, ScriptHost& host) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the script " + path);
  std::string line;
  int n = 0;
  refusal_unanswered = false;
  while (std::getline(in, line)) {
    ++n;
    try {
      run_script_line(line, host);
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ":" + std::to_string(n) + ": " + e.what());
    }
  }
  if (refusal_unanswered) {
    refusal_unanswered = false;
    throw std::runtime_error(path + ":" + std::to_string(n) + ": the last set was refused: " + last_refusal);
  }
}

}  // namespace crater::gui
