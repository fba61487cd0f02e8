// libFuzzer target: the LAMMPS text dump reader (sim::parse_lammps_dump), and
// what every frame it accepts must hold.
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  crater::fuzz::lammps_dump({reinterpret_cast<const char*>(data), size});
  return 0;
}
