#include "workbench/runs/state_captures.hpp"

#include <fmt/core.h>

#include "sim/io/lammps_dump.hpp"
#include "sim/protocols/bed_structure.hpp"
#include "workbench/files/output_folder.hpp"
#include "workbench/files/run_folder.hpp"

namespace crater::runs {

namespace fs = std::filesystem;

namespace {
std::string numbered(std::size_t k, const char* extension) { return fmt::format("{:05d}.{}", k, extension); }
}  // namespace

bool StateCaptures::wanted(const recipe::Recipe& r) { return r.vtk_every > 0.0 || r.dump_every > 0.0; }

StateCaptures::StateCaptures(const recipe::Recipe& r, const fs::path& run_dir)
    : run_dir_(run_dir),
      particles_(files::run_folder::particles_series(run_dir).string()),
      contacts_(files::run_folder::contacts_series(run_dir).string()) {
  vtk_.every = r.vtk_every;
  dump_.every = r.dump_every;
  if (vtk_.every > 0.0) files::ensure_writable_dir(files::run_folder::vtk_dir(run_dir));
  if (dump_.every > 0.0) files::ensure_writable_dir(files::run_folder::dump_dir(run_dir));
}

void StateCaptures::Series::taken(double t) {
  times.push_back(t);
  // The schedule goes on from here.
  while (every > 0.0 && next <= t + 1e-9) next += every;
}

void StateCaptures::on_sample(const sim::World& world, double t, std::uint64_t step) {
  if (vtk_.due(t)) capture_vtk(world, t);
  if (dump_.due(t)) capture_dump(world, t, step);
}

void StateCaptures::on_end(const sim::World& world, double t, std::uint64_t step) {
  if (vtk_.every > 0.0 && !vtk_.taken_at(t)) capture_vtk(world, t);
  if (dump_.every > 0.0 && !dump_.taken_at(t)) capture_dump(world, t, step);
}

void StateCaptures::capture_vtk(const sim::World& world, double t) {
  const std::string stem = numbered(vtk_.times.size(), "vtp");
  const sim::GrainStructure s = sim::grain_structure(world.particles(), world.config().box, world.threads());
  const fs::path dir = files::run_folder::vtk_dir(run_dir_);
  sim::write_particles_vtp((dir / ("particles_" + stem)).string(), world,
                           {{"local_packing", &s.local_packing}, {"psi6", &s.psi6}});
  sim::write_contacts_vtp((dir / ("contacts_" + stem)).string(), world);
  particles_.add(t, "vtk/particles_" + stem);
  contacts_.add(t, "vtk/contacts_" + stem);
  vtk_.taken(t);
}

void StateCaptures::capture_dump(const sim::World& world, double t, std::uint64_t step) {
  const fs::path file = files::run_folder::dump_dir(run_dir_) / ("particles_" + numbered(dump_.times.size(), "lammpstrj"));
  sim::write_lammps_dump(file.string(), world, step, t);
  dump_.taken(t);
}

std::string StateCaptures::finish() const {
  std::string s;
  if (vtk_.every > 0.0)
    s += fmt::format("vtk: {} captures in vtk/, particles.pvd and contacts.pvd (ParaView)", vtk_.times.size());
  if (dump_.every > 0.0)
    s += fmt::format("{}dump: {} LAMMPS dumps dump/particles_*.lammpstrj (OVITO)", s.empty() ? "" : "\n",
                     dump_.times.size());
  return s;
}

void StateCaptures::save(sim::ByteWriter& out) const {
  for (const Series* s : {&vtk_, &dump_}) {
    out.put(s->next);
    out.put_vector(s->times);
  }
}

void StateCaptures::restore(sim::ByteReader& in) {
  for (Series* s : {&vtk_, &dump_}) {
    s->next = in.get<double>("next capture");
    s->times = in.get_vector<double>("capture times");
  }
  // The collections name every capture so far, as the stopped run's did;
  // what it captured after its checkpoint the continued run captures again,
  // bit for bit, over the same files.
  for (std::size_t k = 0; k < vtk_.times.size(); ++k) {
    const std::string stem = numbered(k, "vtp");
    particles_.add(vtk_.times[k], "vtk/particles_" + stem);
    contacts_.add(vtk_.times[k], "vtk/contacts_" + stem);
  }
}

void save_captures(sim::ByteWriter& out, const StateCaptures* captures) {
  out.put(static_cast<std::uint8_t>(captures != nullptr));
  if (captures) captures->save(out);
}

void restore_captures(sim::ByteReader& in, StateCaptures* captures) {
  const bool captured = in.get<std::uint8_t>("state captures") != 0;
  if (captured != (captures != nullptr))
    throw sim::ByteStreamError(captured ? "the run it stopped wrote VTK or dump captures, this one does not"
                                        : "this run writes VTK or dump captures, the one it stopped did not");
  if (captures) captures->restore(in);
}

}  // namespace crater::runs
