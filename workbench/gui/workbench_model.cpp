#include "workbench/gui/workbench_model.hpp"

#include <stdexcept>
#include <utility>

#include "sim/io/atomic_file.hpp"
#include "workbench/gui/edit_policy.hpp"
#include "workbench/runs/kind.hpp"
#include "workbench/recipe/schema.hpp"

namespace crater::gui {

Workbench::Workbench(std::filesystem::path cache_dir) : cache_dir_(std::move(cache_dir)) {}

void Workbench::open(const std::string& path) {
  auto loaded = std::make_unique<recipe::Recipe>(recipe::load_recipe(path));
  path_ = path;
  edits_.clear();
  recipe_ = std::move(loaded);
  // A bed recipe's own colour mode is what its films show; the debugging
  // packing mode is the workbench's default for a bed, the speed map for an impact.
  colour = recipe_->kind == recipe::RecipeKind::Impact ? render::ColourMode::Speed
                                                        : render::ColourMode::LocalPacking;
  message = "opened " + path;
  reset();
}

std::string Workbench::set(const std::string& key, const std::string& value) {
  if (!recipe_) return "no recipe is open";
  // A key of the schema that may not change now is refused before its value
  // is looked at; an unknown key is left to the loader, which names it.
  bool known = false;
  for (const recipe::KeySpec& k : recipe::schema()) known = known || k.path == key;
  if (known) {
    const std::string refusal = edit_refusal(key, recipe_->kind, released());
    if (!refusal.empty()) return message = refusal;
  }
  std::vector<std::string> edits = edits_;
  edits.push_back(key + "=" + value);
  try {
    auto loaded = std::make_unique<recipe::Recipe>(recipe::load_recipe(path_, edits));
    edits_ = std::move(edits);
    recipe_ = std::move(loaded);
  } catch (const recipe::RecipeError& e) {
    message = e.what();
    return message;
  }
  message = "set " + key + " = " + value;
  // Capture keys shape films, not the physics: the run goes on.
  if (edit_rule(key, recipe_->kind).when != EditWhen::Always) reset();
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
    run_ = std::make_unique<LiveRun>(*recipe_, cache_dir_);
  playing_ = false;
  selected_id = -1;
}

bool Workbench::released() const { return run_ && run_->released(); }

void Workbench::step_once() {
  playing_ = false;
  if (run_ && run_->idle()) run_->grant(1);
}

void Workbench::tick() {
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
