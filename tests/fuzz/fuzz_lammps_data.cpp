// libFuzzer target: the LAMMPS data reader (sim::parse_lammps_data), and the
// writer's round trip of whatever it accepts.
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  crater::fuzz::lammps_data({reinterpret_cast<const char*>(data), size});
  return 0;
}
