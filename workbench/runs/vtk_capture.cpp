#include "workbench/runs/vtk_capture.hpp"

#include <fmt/core.h>

#include "sim/protocols/bed_structure.hpp"
#include "workbench/files/output_folder.hpp"
#include "workbench/files/run_folder.hpp"

namespace crater::runs {

namespace fs = std::filesystem;

VtkCapture::VtkCapture(const recipe::Recipe& r, const fs::path& run_dir)
    : every_(r.vtk_every),
      run_dir_(run_dir),
      particles_(files::run_folder::particles_series(run_dir).string()),
      contacts_(files::run_folder::contacts_series(run_dir).string()) {
  files::ensure_writable_dir(files::run_folder::vtk_dir(run_dir));
}

void VtkCapture::on_sample(const sim::World& world, double t) {
  if (t + 1e-9 < next_) return;
  capture(world, t);
  while (next_ <= t + 1e-9) next_ += every_;
}

void VtkCapture::capture(const sim::World& world, double t) {
  const std::string stem = fmt::format("{:05d}.vtp", times_.size());
  const sim::GrainStructure s = sim::grain_structure(world.particles(), world.config().box);
  const fs::path dir = files::run_folder::vtk_dir(run_dir_);
  sim::write_particles_vtp((dir / ("particles_" + stem)).string(), world,
                           {{"local_packing", &s.local_packing}, {"psi6", &s.psi6}});
  sim::write_contacts_vtp((dir / ("contacts_" + stem)).string(), world);
  particles_.add(t, "vtk/particles_" + stem);
  contacts_.add(t, "vtk/contacts_" + stem);
  times_.push_back(t);
}

std::string VtkCapture::finish() const {
  return fmt::format("vtk: {} captures in vtk/, particles.pvd and contacts.pvd", times_.size());
}

void VtkCapture::save(sim::ByteWriter& out) const {
  out.put(next_);
  out.put_vector(times_);
}

void VtkCapture::restore(sim::ByteReader& in) {
  next_ = in.get<double>("next VTK capture");
  times_ = in.get_vector<double>("VTK capture times");
  // The collections name every capture so far, as the stopped run's did.
  for (std::size_t k = 0; k < times_.size(); ++k) {
    const std::string stem = fmt::format("{:05d}.vtp", k);
    particles_.add(times_[k], "vtk/particles_" + stem);
    contacts_.add(times_[k], "vtk/contacts_" + stem);
  }
}

}  // namespace crater::runs
