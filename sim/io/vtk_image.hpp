#pragma once
// Coarse-grained fields (sim/analysis/coarse_grain.hpp) as VTK XML ImageData
// (.vti), which ParaView opens as a uniform grid: one point per cell centre
// (Origin the first centre, Spacing hx hy 1, z = 0), every field a Float64
// PointData array of its name (packing, density, momentum_x, ..., shear),
// appended raw (little-endian, a UInt64 byte count before each) as the .vtp
// files are (vtk_polydata.hpp), and written atomically (atomic_file.hpp).
#include <string>

#include "sim/analysis/coarse_grain.hpp"

namespace crater::sim {

// Throws FileWriteError (atomic_file.hpp) if the file cannot be written.
void write_fields_vti(const std::string& path, const CgFields& fields);

}  // namespace crater::sim
