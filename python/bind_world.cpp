// crater.World: a world stepped by hand from Python (stepped_world.hpp), its
// state read as numpy copies ordered by particle id (id_order.hpp).
#include <algorithm>
#include <string>
#include <tuple>
#include <vector>

#include "python/bindings.hpp"
#include "python/id_order.hpp"
#include "python/stepped_world.hpp"
#include "python/stop_on_sigint.hpp"
#include "sim/core/contact_walk.hpp"
#include "workbench/runs/run_recipe.hpp"

namespace crater::python {

namespace py = pybind11;
namespace fs = std::filesystem;

namespace {

constexpr const char* kOrderNote =
    "A copy ordered by particle id (row k is the particle of id k): the world reorders its particles "
    "along the neighbour grid as it steps, so an index means nothing from one step to the next.";

struct Contact {
  std::uint32_t a, b;  // particle ids, a < b
  double normal, tangential, overlap;
  std::uint8_t cls;
};

py::dict contacts(sim::World& w) {
  w.evaluate_forces();  // the lists as the next step starts from them (nothing if they are current)
  const sim::Particles& p = w.particles();
  std::vector<Contact> list;
  sim::for_each_contact(w, [&](const sim::ListedPair& c) {
    const auto [a, b] = std::minmax(p.id[c.i], p.id[c.j]);
    list.push_back({a, b, c.elastic_normal_force(), c.capped_tangential_force(), c.overlap,
                    static_cast<std::uint8_t>(c.cls)});
  });
  std::sort(list.begin(), list.end(), [](const Contact& x, const Contact& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
  const auto m = static_cast<py::ssize_t>(list.size());
  py::array_t<std::uint32_t> ids({m, py::ssize_t{2}});
  py::array_t<double> normal(m), tangential(m), overlap(m);
  py::array_t<std::uint8_t> cls(m);
  for (std::size_t k = 0; k < list.size(); ++k) {
    ids.mutable_data()[2 * k] = list[k].a;
    ids.mutable_data()[2 * k + 1] = list[k].b;
    normal.mutable_data()[k] = list[k].normal;
    tangential.mutable_data()[k] = list[k].tangential;
    overlap.mutable_data()[k] = list[k].overlap;
    cls.mutable_data()[k] = list[k].cls;
  }
  py::dict d;
  d["ids"] = ids;
  d["normal_force"] = normal;
  d["tangential_force"] = tangential;
  d["overlap"] = overlap;
  d["class"] = cls;
  return d;
}

py::dict per_class(const sim::PerClass& values) {
  py::dict d;
  for (int c = 0; c < sim::kNumContactClasses; ++c)
    d[sim::to_string(static_cast<sim::ContactClass>(c))] = values[static_cast<std::size_t>(c)];
  return d;
}

py::dict energy(const sim::World& w) {
  const sim::EnergyReport r = w.energy();
  py::dict d;
  d["ledger"] = w.config().effects.energy_ledger;
  d["kinetic_grain_translational"] = r.kinetic_grain_translational;
  d["kinetic_grain_rotational"] = r.kinetic_grain_rotational;
  d["kinetic_projectile_translational"] = r.kinetic_projectile_translational;
  d["kinetic_projectile_rotational"] = r.kinetic_projectile_rotational;
  d["delta_potential_grain"] = r.delta_potential_grain;
  d["delta_potential_projectile"] = r.delta_potential_projectile;
  d["elastic"] = per_class(r.elastic);
  d["normal_dissipation"] = per_class(r.normal_dissipation);
  d["tangential_dissipation"] = per_class(r.tangential_dissipation);
  d["boundary_work"] = r.boundary_work;
  d["external_work"] = r.external_work;
  d["drag_dissipation"] = r.drag_dissipation;
  d["frozen_kinetic"] = r.frozen_kinetic;
  d["residual"] = r.residual;
  d["kinetic"] = r.kinetic();
  d["elastic_total"] = r.elastic_total();
  d["dissipated"] = r.dissipated();
  return d;
}

// One particle array by name, for the properties.
py::object particle_array(const SteppedWorld& w, const char* name) { return particle_arrays(w.world().particles())[name]; }

}  // namespace

void bind_world(py::module_& m) {
  py::dict kinds;
  kinds[py::int_(static_cast<int>(sim::Kind::Grain))] = "grain";
  kinds[py::int_(static_cast<int>(sim::Kind::Fixed))] = "fixed";
  kinds[py::int_(static_cast<int>(sim::Kind::Projectile))] = "projectile";
  kinds[py::int_(static_cast<int>(sim::Kind::Wall))] = "wall";
  m.attr("KINDS") = kinds;
  py::dict classes;
  for (int c = 0; c < sim::kNumContactClasses; ++c) classes[py::int_(c)] = sim::to_string(static_cast<sim::ContactClass>(c));
  m.attr("CONTACT_CLASSES") = classes;

  static const std::string world_doc =
      "A DEM world stepped by hand. Make it with World.from_recipe or World.from_bed.\n\n" + std::string(kOrderNote);
  static const std::string arrays_doc =
      "Every per-particle array in a dict (positions, velocities, radii, angles, spins, forces, torques,\n"
      "masses, x_initial, kinds, ids). " + std::string(kOrderNote);
  py::class_<SteppedWorld> world(m, "World", world_doc.c_str());
  world
      .def_static(
          "from_recipe",
          [](const py::object& recipe, const py::object& set, const py::object& cache) {
            const LoadedRecipe loaded = recipe_from(recipe, set);
            const fs::path cache_dir = cache.is_none() ? runs::default_cache_dir() : cache.cast<fs::path>();
            py::gil_scoped_release unlocked;
            const StopOnSigint ctrl_c;
            return SteppedWorld::from_recipe(*loaded.recipe, cache_dir);
          },
          py::arg("recipe"), py::arg("set") = py::none(), py::arg("cache") = py::none(),
          "The world of a recipe (a Recipe, or a path loaded with `set`), as `crater run` makes it:\n"
          "an impact recipe's bed (from the bed cache `cache`, default $CRATER_CACHE or out/cache, or\n"
          "prepared and settled as `crater run` would) with the ball released as the impact releases it;\n"
          "a bed recipe's prepared bed under the bed recipe's law. Ctrl-C while a bed is made raises\n"
          "KeyboardInterrupt.")
      .def_static(
          "from_bed",
          [](const fs::path& path, const py::object& recipe) {
            const sim::BedFile bed = sim::read_bed_file(path.string());
            if (recipe.is_none()) return SteppedWorld::from_bed(bed, nullptr);
            const LoadedRecipe law = recipe_from(recipe, py::none());
            return SteppedWorld::from_bed(bed, law.recipe.get());
          },
          py::arg("path"), py::arg("recipe") = py::none(),
          "The state of a .bed file (no ball added) under the law of `recipe` (an impact recipe: its\n"
          "material, effects and run step; a bed recipe: its preparation step), or with recipe=None the\n"
          "schema's defaults with run.dt \"auto\". A corrupt file raises crater.BedFileError.")
      .def(
          "step",
          [](SteppedWorld& w, std::uint64_t n) {
            const std::uint64_t before = w.world().steps();
            bool stopped = false;
            {
              py::gil_scoped_release unlocked;
              const StopOnSigint ctrl_c;
              w.step(n);
              stopped = ctrl_c.stopped();
            }
            if (stopped)
              throw StopRequested("World.step: stopped by Ctrl-C after " + std::to_string(w.world().steps() - before) +
                                  " of " + std::to_string(n) + " steps (at a whole step)");
          },
          py::arg("n") = 1,
          "Advances n steps (World::run: the same bits as n single steps). Ctrl-C stops at a whole step\n"
          "and raises KeyboardInterrupt; `steps` says how far it got. A failed health check raises\n"
          "crater.HealthError.")
      .def_property_readonly("time", [](const SteppedWorld& w) { return w.world().time(); },
                             "the world's clock [sqrt(d_g/g)] (a bed's runs on from its preparation)")
      .def_property_readonly("steps", [](const SteppedWorld& w) { return w.world().steps(); })
      .def_property_readonly("dt", [](const SteppedWorld& w) { return w.world().dt(); })
      .def_property_readonly("threads", [](const SteppedWorld& w) { return w.world().threads(); })
      .def_property_readonly("kernel", [](const SteppedWorld& w) { return w.world().kernel_name(); })
      .def_property_readonly("ball_id", &SteppedWorld::ball_id, "the ball's id (an impact recipe's world), else None")
      .def_property_readonly("release_time", &SteppedWorld::release_time,
                             "`time` when the ball was released (an impact recipe's world), else None")
      .def_property_readonly("box", [](const SteppedWorld& w) {
        const sim::Box& b = w.world().config().box;
        py::dict d;
        d["periodic_x"] = b.periodic_x;
        d["x_min"] = b.x_min;
        d["width"] = b.width;
        return d;
      })
      .def("__len__", [](const SteppedWorld& w) { return w.world().particles().size(); })
      .def(
          "arrays", [](const SteppedWorld& w) { return particle_arrays(w.world().particles()); }, arrays_doc.c_str())
      .def("contacts", [](SteppedWorld& w) { return contacts(w.world()); },
           "The touching pairs, sorted by their ids: ids (m, 2) with ids[:, 0] < ids[:, 1], normal_force\n"
           "(k_n delta, the elastic part), tangential_force (|k_t xi| capped at mu k_n delta, as the VTK\n"
           "contacts show it), overlap [d_g] and class (crater.CONTACT_CLASSES). The forces are evaluated\n"
           "first if they are not current (as the next step would).")
      .def("energy", [](const SteppedWorld& w) { return energy(w.world()); },
           "The energy ledger's channels [m_g g d_g], per contact class where it keeps them, since its last\n"
           "reset (an impact world's: the release). Without the ledger (ledger False) only the kinetic\n"
           "and potential energies mean anything.")
      .def(
          "pull",
          [](SteppedWorld& w, std::uint32_t id, double x, double y, double stiffness, double damping) {
            if (id >= w.world().particles().size())
              throw py::value_error("World.pull: no particle of id " + std::to_string(id));
            sim::World::Pull hand;
            hand.id = id;
            hand.x = x;
            hand.y = y;
            hand.stiffness = stiffness;
            hand.damping = damping;
            w.world().set_pull(hand);
          },
          py::arg("id"), py::arg("x"), py::arg("y"), py::arg("stiffness") = sim::World::Pull{}.stiffness,
          py::arg("damping") = sim::World::Pull{}.damping,
          "Holds particle `id` by hand (World::set_pull): a damped spring per unit mass to the anchor (x, y),\n"
          "F = m [stiffness (anchor - x) - damping v], until release(); call again to move the anchor. Its\n"
          "work is the ledger's external_work (energy()), so the ledger still closes.")
      .def("release", [](SteppedWorld& w) { w.world().set_pull(std::nullopt); }, "Lets go of the particle held by pull().")
      .def(
          "save_bed",
          [](const SteppedWorld& w, const fs::path& path) {
            sim::write_bed_file(path.string(), sim::BedFile{w.world().state(), w.world().config().box, "", ""});
          },
          py::arg("path"), "Writes the current state as a .bed file (atomically), as a run's final.bed.");
  for (const char* name : {"positions", "velocities", "radii", "angles", "spins", "forces", "torques", "masses",
                           "x_initial", "kinds", "ids"})
    world.def_property_readonly(
        name, [name](const SteppedWorld& w) { return particle_array(w, name); }, kOrderNote);
}

}  // namespace crater::python
