#pragma once
// The workbench's state, apart from any drawing: the loaded recipe and the
// edits made to it, the live run, the pacing (play, pause, single step,
// steps per frame), the throughput readout, the scene view's camera and
// colour mode, and the selected grain. The window and the headless mode
// drive the same model; the panels (panels.hpp) only read and poke it.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "render/colouring.hpp"
#include "workbench/gui/edit_policy.hpp"
#include "workbench/gui/live_run.hpp"
#include "workbench/gui/live_sweep.hpp"
#include "workbench/gui/message_log.hpp"
#include "workbench/gui/model_panel.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::gui {

class Workbench {
 public:
  // `history_bytes`: each impact's history budget (run_history.hpp).
  explicit Workbench(std::filesystem::path cache_dir, std::size_t history_bytes = RunHistory::kDefaultBudget);

  // Loads a recipe (throws recipe::RecipeError with `crater check`'s text)
  // and starts its live run, paused.
  void open(const std::string& path);
  bool has_recipe() const { return recipe_ != nullptr; }
  const recipe::Recipe& recipe() const { return *recipe_; }
  const std::string& recipe_path() const { return path_; }
  const std::vector<std::string>& edits() const { return edits_; }

  // Sets a key as `crater run --set key=value` would, validated by the same
  // loader: on success the run restarts from the stage the edit shapes
  // (edit_policy.hpp; a live key leaves it running, and a run that was
  // playing plays on) and "" is returned; otherwise nothing changes and the
  // message is exactly what `crater check RECIPE --set key=value` prints.
  std::string set(const std::string& key, const std::string& value);
  // What set(key, value) would do, without doing it: "" and `effect`, or the refusal set would return.
  std::string preview(const std::string& key, const std::string& value, EditEffect& effect) const;
  const std::filesystem::path& cache_dir() const { return cache_dir_; }
  // Writes the resolved recipe (every default filled in, the edits applied):
  // `crater run FILE` reproduces this run.
  void save_as(const std::string& path) const;

  void reset();  // restart the run of the current recipe, its edits applied
  bool released() const;  // the impact has started: a ball key restarts it from its release
  void play() {
    playing_ = true;
    scrub_ = -1;
  }
  void pause() { playing_ = false; }
  bool playing() const { return playing_; }
  void step_once();  // one grant of one step (a bed: one step; an impact: one sample)
  int steps_per_frame = 50;

  // Once per UI frame: hands the next grant to the worker when playing and
  // updates the throughput readout.
  void tick();
  // Headless frames: wait until the worker has used the grant tick() gave, so
  // every played frame shows a new state whatever the machine's load.
  void wait_for_grant();
  // Scripts: advance n steps and wait for them; or run to the end.
  void run_steps(std::uint64_t n);
  void finish();

  // Scrubbing: the history state on screen (-1: the live run's latest).
  // Scrubbing pauses the run; branch() starts a new run from the state on
  // screen (the old run and its states after it are dropped); live()
  // returns to the latest state.
  void scrub(long state);
  long scrubbed() const { return scrub_; }
  void live() { scrub_ = -1; }
  std::string branch();  // "" or why not
  // The world on screen: the scrubbed state, or the live run's latest.
  std::shared_ptr<const sim::World> shown_world() const;

  // What a drag in the scene does: look (pan, click to select), hold a
  // grain by a spring (impacts), or aim the ball's launch (before release).
  enum class Tool { Look, Pull, Aim };
  Tool tool = Tool::Look;

  // Every message of the session: the runs' lines and the status line's.
  const MessageLog& log() const { return log_; }
  void note(const std::string& line);  // sets the status line and logs it

  LiveRun* run() { return run_.get(); }
  const LiveRun* run() const { return run_.get(); }
  // Instead of a live run: a sweep recipe's sweep (Play starts it), or a
  // model recipe's curves (drawn from the recipe as it is edited).
  LiveSweep* sweep() { return sweep_.get(); }
  const LiveSweep* sweep() const { return sweep_.get(); }
  ModelCurves* model() { return model_.get(); }
  double steps_per_second() const { return steps_per_second_; }
  double particle_steps_per_second() const { return particle_steps_per_second_; }

  // The scene view.
  render::ColourMode colour = render::ColourMode::LocalPacking;
  double zoom = 1.0;              // 1: the whole bed
  double pan_x = 0.0, pan_y = 0.0;  // offset of the view's centre [d_g]
  long selected_id = -1;          // particle id (World::index_of), -1: none

  // Messages for the status line (the last refusal, save, error).
  std::string message;

 private:
  std::filesystem::path cache_dir_;
  std::size_t history_bytes_;
  std::string path_;
  std::vector<std::string> edits_;  // "key=value", in the order made
  std::unique_ptr<recipe::Recipe> recipe_;
  std::unique_ptr<LiveRun> run_;
  std::unique_ptr<LiveSweep> sweep_;
  std::unique_ptr<ModelCurves> model_;
  bool playing_ = false;
  long scrub_ = -1;
  MessageLog log_;
  std::string logged_message_;  // the status line as last logged (tick() logs a new one)
  // The edits with key=value appended, the recipe file loaded with them, and
  // what that edit does to the run; throws recipe::RecipeError as the loader does.
  EditEffect load_edit(const std::string& key, const std::string& value, std::vector<std::string>& edits,
                       std::unique_ptr<recipe::Recipe>& loaded) const;
  // The live run's throughput (its last second of stepping), read each tick.
  double steps_per_second_ = 0.0, particle_steps_per_second_ = 0.0;
};

}  // namespace crater::gui
