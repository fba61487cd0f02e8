# sim: the DEM core and its protocols. No graphics, no GUI.
add_library(crater_sim
  # core: the physics (particles, contact law, lists, ledger, world, the active region, health)
  core/particles.cpp
  core/contact_law.cpp
  core/neighbour_list.cpp
  core/energy_ledger.cpp
  core/world.cpp
  core/world_active_region.cpp
  core/health_check.cpp
  core/fixed_row.cpp
  # core/parallel: the machinery that runs a step's loops on threads and vector units
  core/parallel/contact_forces.cpp
  core/parallel/sweep_schedule.cpp
  core/parallel/wave_schedule.cpp
  core/parallel/pair_sweep.cpp
  core/parallel/particle_sums.cpp
  core/parallel/kick_drift.cpp
  core/parallel/threads.cpp
  core/parallel/thread_pool.cpp
  io/atomic_file.cpp
  io/bed_file.cpp
  io/checkpoint_file.cpp
  io/vtk_polydata.cpp
  io/vtk_image.cpp
  io/lammps_data.cpp
  io/lammps_bed.cpp
  io/lammps_deck.cpp
  io/lammps_dump.cpp
  protocols/bed_preparation.cpp
  protocols/surface.cpp
  protocols/bed_structure.cpp
  protocols/ball_placement.cpp
  protocols/impact.cpp
  protocols/bed_settling.cpp
  protocols/bed_control.cpp
  model/poncelet.cpp
  # analysis: continuum fields coarse-grained from the particles and contacts
  analysis/gauss_legendre.cpp
  analysis/kernel_stamp.cpp
  analysis/coarse_grain.cpp
)
target_include_directories(crater_sim PUBLIC ${PROJECT_SOURCE_DIR})  # every include is written from the root: "sim/core/world.hpp"
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)  # the step's loops on every core (sim/core/parallel/thread_pool.hpp)
find_package(hwy REQUIRED)      # Highway: the pair sweep on the CPU's best vector unit, chosen at run time
target_link_libraries(crater_sim PRIVATE crater_warnings Eigen3::Eigen fmt::fmt hwy::hwy)
target_link_libraries(crater_sim PUBLIC Threads::Threads)
# The vectorised loops must give the scalar loops' bits on every vector unit
# (pair_sweep.hpp, particle_sums.hpp, kick_drift.hpp): no fused multiply-add contraction, no -ffast-math.
set_source_files_properties(core/parallel/pair_sweep.cpp core/parallel/particle_sums.cpp core/parallel/kick_drift.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
add_subdirectory(crosscheck)
