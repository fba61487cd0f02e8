// libFuzzer target: the bed-file reader (sim::parse_bed_file). Built twice:
// fuzz_bed_file sees the mutants as they come (the size and checksum gates
// refuse nearly all of them, which is what those gates are for), and
// fuzz_bed_file_checksummed (CRATER_FUZZ_FIX_CHECKSUM) mends each mutant's
// summary length and checksum in a custom mutator, so the corpus it grows is
// of files that pass both gates and reach the header and payload checks.
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_entries.hpp"

#ifdef CRATER_FUZZ_FIX_CHECKSUM
extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned int /*seed*/) {
  size = LLVMFuzzerMutate(data, size, max_size);
  crater::fuzz::fix_bed_size_and_checksum(data, size);
  return size;
}
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  crater::fuzz::bed_file({reinterpret_cast<const char*>(data), size});
  return 0;
}
