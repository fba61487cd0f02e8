#pragma once
// Checkpoints: an impact or a bed preparation stopped at a whole step, stored so that continuing
// it gives the uninterrupted run bit for bit (World::resume explains what
// that takes of the world). A checkpoint holds the run's resolved recipe (a
// resume checks it against the run folder's), the world as a bed file
// (particles in their current order, springs by pair ids, the neighbour
// lists' clock), the energy ledger's sums and reference, the impact's
// progress (the release, the samples so far, the rest test's history, the
// steps of the next sample done) or the preparation's (its steps and the
// measurements it decided on: bed_preparation.hpp), and what the runner
// keeps besides (frame capture, timeline). No RNG state: an impact draws no
// random numbers, and a preparation draws its own only before its first
// step, which a continued one replays from the seed.
//
// Layout: "CRATRCKP", u32 version, then length-prefixed fields in the order
// of write_checkpoint, then the u64 FNV-1a 64 checksum of every preceding
// byte (bed_file.hpp's checksum64). The reader checks the magic, the
// version and the checksum before it interprets anything, so a file
// truncated at any byte or with any byte changed is refused.
#include <stdexcept>
#include <string>
#include <string_view>

#include "sim/core/energy_ledger.hpp"
#include "sim/io/bed_file.hpp"
#include "sim/protocols/bed_preparation.hpp"
#include "sim/protocols/impact.hpp"

namespace crater::sim {

// 2: the ledger carries the work of a hand on a particle (external_work).
inline constexpr std::uint32_t kCheckpointVersion = 2;

// What was stopped: an impact, or a bed preparation.
enum class CheckpointStage : std::uint8_t { Impact = 0, Preparation = 1 };

struct Checkpoint {
  std::string recipe;         // the resolved recipe text of the run
  std::string recipe_path;    // the file the run's recipe was read from (its resolved text names it)
  CheckpointStage stage = CheckpointStage::Impact;
  BedFile world;              // the world's state and box (its texts empty)
  EnergyLedger::State ledger;
  ImpactProgress impact;            // stage Impact
  PreparationProgress preparation;  // stage Preparation
  std::string runner;         // the runner's own state (workbench/runs), opaque here
};

// Every failure to read or write a checkpoint; the message starts with the path.
struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string checkpoint_bytes(const Checkpoint& c);
Checkpoint parse_checkpoint(std::string_view bytes, const std::string& name);
// Atomically (atomic_file.hpp), so a checkpoint is whole or the previous one stays.
void write_checkpoint(const std::string& path, const Checkpoint& c);
Checkpoint read_checkpoint(const std::string& path);

}  // namespace crater::sim
