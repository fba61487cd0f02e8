#pragma once
// VTK captures of an impact (sim/io/vtk_polydata.hpp): every
// output.vtk_every of time since release, the particles (with their local
// packing and |ψ6|) as vtk/particles_NNNNN.vtp and the contact network as
// vtk/contacts_NNNNN.vtp, each series in its .pvd collection with the times,
// so ParaView opens a run as two time series.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "sim/core/world.hpp"
#include "sim/io/byte_stream.hpp"
#include "sim/io/vtk_polydata.hpp"
#include "workbench/recipe/recipe.hpp"

namespace crater::runs {

class VtkCapture {
 public:
  VtkCapture(const recipe::Recipe& r, const std::filesystem::path& run_dir);
  // Called after every sample of the run.
  void on_sample(const sim::World& world, double t);
  // A line for the log.
  std::string finish() const;
  // Where it is, for a checkpoint (the next capture due and the collections so far).
  void save(sim::ByteWriter& out) const;
  void restore(sim::ByteReader& in);

 private:
  void capture(const sim::World& world, double t);
  double every_;
  std::filesystem::path run_dir_;
  double next_ = 0.0;
  std::vector<double> times_;
  sim::PvdCollection particles_, contacts_;
};

}  // namespace crater::runs
