#pragma once
// Captures of a run's state for the tools physicists analyse DEM runs in,
// each on its own schedule of the run's clock (time since release for an
// impact, preparation time for a bed), at the first sample at or after every
// multiple of its interval, and once more at the end:
//  - output.vtk_every: the particles (with their local packing and |ψ6|) as
//    vtk/particles_NNNNN.vtp and the contact network as vtk/contacts_NNNNN.vtp
//    (sim/io/vtk_polydata.hpp), each series in its .pvd collection with the
//    times, so ParaView opens a run as two time series;
//  - output.dump_every: the particles as LAMMPS text dumps,
//    dump/particles_NNNNN.lammpstrj (sim/io/lammps_dump.hpp), the file
//    sequence OVITO opens as a trajectory.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/core/world.hpp"
#include "sim/io/byte_stream.hpp"
#include "sim/io/vtk_polydata.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::runs {

class StateCaptures {
 public:
  // Whether a recipe asks for any.
  static bool wanted(const recipe::Recipe& r);
  StateCaptures(const recipe::Recipe& r, const std::filesystem::path& run_dir);
  // After every sample of the run: `t` on the run's clock, `step` the time
  // step that goes with it (the dump's TIMESTEP).
  void on_sample(const sim::World& world, double t, std::uint64_t step);
  // The state the run ends with, in every series not captured at `t` already.
  void on_end(const sim::World& world, double t, std::uint64_t step);
  // A line for the log.
  std::string finish() const;
  // Where the series are, for a checkpoint (the next capture due and the times so far).
  void save(sim::ByteWriter& out) const;
  void restore(sim::ByteReader& in);

 private:
  // One series: when the next capture is due and the times of those taken.
  struct Series {
    double every = 0.0;
    double next = 0.0;
    std::vector<double> times;
    bool due(double t) const { return every > 0.0 && t + 1e-9 >= next; }
    bool taken_at(double t) const { return !times.empty() && times.back() + 1e-9 >= t; }
    void taken(double t);
  };
  void capture_vtk(const sim::World& world, double t);
  void capture_dump(const sim::World& world, double t, std::uint64_t step);
  std::filesystem::path run_dir_;
  Series vtk_, dump_;
  sim::PvdCollection particles_, contacts_;
};

// The captures' part of a runner's state in a checkpoint: whether the run
// captures (null: not), and where its series are. The restore refuses
// (sim::ByteStreamError) a stopped run that captured when this one does
// not, or the other way round.
void save_captures(sim::ByteWriter& out, const StateCaptures* captures);
void restore_captures(sim::ByteReader& in, StateCaptures* captures);

}  // namespace crater::runs
