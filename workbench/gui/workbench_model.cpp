#include "workbench/gui/workbench_model.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "sim/io/atomic_file.hpp"
#include "workbench/gui/edit_policy.hpp"
#include "workbench/runs/kind.hpp"
#include "workbench/recipe/schema.hpp"

namespace crater::gui {

Workbench::Workbench(std::filesystem::path cache_dir, std::size_t history_bytes)
    : cache_dir_(std::move(cache_dir)), history_bytes_(history_bytes) {}

void Workbench::open(const std::string& path) {
  auto loaded = std::make_unique<recipe::Recipe>(recipe::load_recipe(path));
  path_ = path;
  edits_.clear();
  recipe_ = std::move(loaded);
  // A bed recipe's own colour mode is what its films show; the debugging
  // packing mode is the workbench's default for a bed, the speed map for an impact.
  colour = recipe_->kind == recipe::RecipeKind::Impact ? render::ColourMode::Speed
                                                        : render::ColourMode::LocalPacking;
  note("opened " + path);  // logged before the run's own lines
  reset();
}

EditEffect Workbench::load_edit(const std::string& key, const std::string& value, std::vector<std::string>& edits,
                               std::unique_ptr<recipe::Recipe>& loaded) const {
  edits = edits_;
  edits.push_back(key + "=" + value);
  loaded = std::make_unique<recipe::Recipe>(recipe::load_recipe(path_, edits));
  return edit_effect(*recipe_, *loaded, key, released(), cache_dir_);
}

std::string Workbench::preview(const std::string& key, const std::string& value, EditEffect& effect) const {
  if (!recipe_) return "no recipe is open";
  std::vector<std::string> edits;
  std::unique_ptr<recipe::Recipe> loaded;
  try {
    effect = load_edit(key, value, edits, loaded);
  } catch (const recipe::RecipeError& e) {
    return e.what();
  }
  return "";
}

std::string Workbench::set(const std::string& key, const std::string& value) {
  if (!recipe_) return "no recipe is open";
  std::vector<std::string> edits;
  std::unique_ptr<recipe::Recipe> loaded;
  EditEffect effect;
  try {
    effect = load_edit(key, value, edits, loaded);
  } catch (const recipe::RecipeError& e) {
    message = e.what();
    return message;
  }
  edits_ = std::move(edits);
  recipe_ = std::move(loaded);
  message = "set " + key + " = " + value + "; the edit " + effect.what_happens;
  // A sweep passes every edit to its runs as --set: any edit makes a new sweep.
  if (sweep_) message = "set " + key + " = " + value + "; Play runs the sweep with it (finished runs it leaves as they were are reused)";
  if (effect.restart_from != Stage::Live || sweep_) {
    // The new run takes from the cache all that the edit left as it was.
    const bool was_playing = playing_;
    reset();
    playing_ = was_playing;
  }
  return "";
}

void Workbench::save_as(const std::string& path) const {
  if (!recipe_) throw std::runtime_error("no recipe is open");
  sim::write_file_atomic(path, recipe::resolved_toml(*recipe_));
}

void Workbench::reset() {
  run_.reset();  // joins the old worker first
  sweep_.reset();  // stops its runs, as Ctrl-C does, before a new sweep may start
  model_.reset();
  if (!recipe_) return;
  if (!recipe_->sweep.points.empty())
    sweep_ = std::make_unique<LiveSweep>(*recipe_, edits_, cache_dir_);
  else if (runs::kind_of(recipe_->kind).live == runs::LivePlay::ModelCurves)
    model_ = std::make_unique<ModelCurves>();
  else
    run_ = std::make_unique<LiveRun>(*recipe_, cache_dir_, &log_, nullptr, history_bytes_);
  playing_ = false;
  selected_id = -1;
  scrub_ = -1;
}

bool Workbench::released() const { return run_ && run_->released(); }

void Workbench::step_once() {
  playing_ = false;
  if (run_ && run_->idle()) run_->grant(1);
}

void Workbench::note(const std::string& line) {
  message = line;
  logged_message_ = line;
  log_.add(line);
}

void Workbench::scrub(long state) {
  if (!run_) return;
  const long n = static_cast<long>(run_->history().states);
  scrub_ = n == 0 ? -1 : std::clamp(state, 0L, n - 1);
  if (scrub_ >= 0) playing_ = false;
}

std::shared_ptr<const sim::World> Workbench::shown_world() const {
  if (!run_) return nullptr;
  if (scrub_ >= 0)
    if (const std::optional<HistoryState> s = run_->history_state(static_cast<std::size_t>(scrub_))) return s->world;
  return run_->world();
}

std::string Workbench::branch() {
  if (!run_ || scrub_ < 0) return "scrub back to a state first";
  std::unique_ptr<Branch> from = run_->branch_from(static_cast<std::size_t>(scrub_));
  if (!from) return "that state is no longer in the history";
  const double t = from->progress.result.track.back().t;
  run_.reset();  // joins the old worker first
  run_ = std::make_unique<LiveRun>(*recipe_, cache_dir_, &log_, std::move(from));
  run_->wait_opened();
  playing_ = false;
  scrub_ = -1;
  note(fmt::format("branched a new run at t = {:.4f} after release; the states after it are gone", t));
  return "";
}

void Workbench::tick() {
  // The status line's messages, wherever they were set, go to the log too.
  if (message != logged_message_) {
    logged_message_ = message;
    if (!message.empty()) log_.add(message);
  }
  if (sweep_) {
    if (playing_) sweep_->start();
    sweep_->poll();
  }
  if (!run_) return;
  if (playing_ && run_->idle()) run_->grant(static_cast<std::uint64_t>(std::max(1, steps_per_frame)));
  steps_per_second_ = run_->steps_per_second();
  particle_steps_per_second_ = steps_per_second_ * static_cast<double>(run_->particle_count());
}

void Workbench::wait_for_grant() {
  if (run_ && playing_) run_->wait_idle();
}

void Workbench::run_steps(std::uint64_t n) {
  if (!run_) return;
  run_->grant(n);
  run_->wait_idle();
}

void Workbench::finish() {
  if (sweep_) sweep_->run_to_end();
  if (run_) run_->run_to_end();
}

}  // namespace crater::gui
