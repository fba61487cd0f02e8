#include "sim/io/checkpoint_file.hpp"

#include <cstring>
#include <sstream>

#include "sim/io/atomic_file.hpp"
#include "sim/io/file_bytes.hpp"
#include "sim/io/byte_stream.hpp"

namespace crater::sim {

// Tripwires: a field added to these must be added to the layout below (and
// the version bumped), or a resumed run would silently lose it.
static_assert(sizeof(TrackSample) == 4 * sizeof(double));
static_assert(sizeof(EnergySample) == 14 * sizeof(double));
static_assert(sizeof(LedgerSums) == (3 * kNumContactClasses + 4) * sizeof(double));

namespace {

constexpr char kMagic[8] = {'C', 'R', 'A', 'T', 'R', 'C', 'K', 'P'};
constexpr std::size_t kChecksumSize = 8;

void put_progress(ByteWriter& w, const ImpactProgress& p) {
  const ImpactResult& r = p.result;
  w.put(r.surface0);
  w.put(r.release_level);
  w.put(r.ball_mass);
  w.put(r.bed_density);
  w.put(r.placement_overlap);
  w.put(r.max_overlap);
  w.put(static_cast<std::uint8_t>(r.max_overlap_class));
  w.put(r.max_overlap_time);
  w.put(static_cast<std::uint8_t>(r.energy_ledger));
  w.put_vector(r.track);
  w.put_vector(r.energy);
  w.put(p.before.column_width);
  w.put_vector(p.before.top);
  w.put(p.radius);
  w.put(p.x_ball);
  w.put(p.ball_id);
  w.put(p.elastic0);
  w.put(p.t_release);
  w.put(p.steps_release);
  w.put_vector(p.ball_y);
  w.put_vector(p.ball_speed);
  w.put(p.steps_into_sample);
}

ImpactProgress get_progress(ByteReader& in) {
  ImpactProgress p;
  ImpactResult& r = p.result;
  r.surface0 = in.get<double>("surface0");
  r.release_level = in.get<double>("release_level");
  r.ball_mass = in.get<double>("ball_mass");
  r.bed_density = in.get<double>("bed_density");
  r.placement_overlap = in.get<double>("placement_overlap");
  r.max_overlap = in.get<double>("max_overlap");
  const auto cls = in.get<std::uint8_t>("max_overlap_class");
  if (cls >= kNumContactClasses) throw ByteStreamError("max_overlap_class " + std::to_string(cls) + " is no contact class");
  r.max_overlap_class = static_cast<ContactClass>(cls);
  r.max_overlap_time = in.get<double>("max_overlap_time");
  r.energy_ledger = in.get<std::uint8_t>("energy_ledger") != 0;
  r.track = in.get_vector<TrackSample>("track");
  r.energy = in.get_vector<EnergySample>("energy");
  p.before.column_width = in.get<double>("surface column width");
  p.before.top = in.get_vector<double>("surface at release");
  p.radius = in.get<double>("ball radius");
  p.x_ball = in.get<double>("ball x");
  p.ball_id = in.get<std::uint32_t>("ball id");
  p.elastic0 = in.get<double>("elastic energy at release");
  p.t_release = in.get<double>("release time");
  p.steps_release = in.get<std::uint64_t>("release step");
  p.ball_y = in.get_vector<double>("ball heights");
  p.ball_speed = in.get_vector<double>("ball speeds");
  p.steps_into_sample = in.get<std::uint64_t>("steps into the sample");
  if (r.energy.size() != r.track.size() || p.ball_y.size() != r.track.size() || p.ball_speed.size() != r.track.size())
    throw ByteStreamError("the samples disagree in number (track " + std::to_string(r.track.size()) + ", energy " +
                          std::to_string(r.energy.size()) + ", rest test " + std::to_string(p.ball_y.size()) + ")");
  return p;
}

}  // namespace

std::string checkpoint_bytes(const Checkpoint& c) {
  ByteWriter w;
  w.bytes().append(kMagic, sizeof kMagic);
  w.put(kCheckpointVersion);
  w.put_string(c.recipe);
  w.put_string(c.recipe_path);
  w.put(static_cast<std::uint8_t>(c.stage));
  w.put_string(bed_file_bytes(c.world, "checkpoint world"));
  w.put(c.ledger.sums);
  w.put(c.ledger.reference_kinetic);
  w.put(c.ledger.reference_potential_grain);
  w.put(c.ledger.reference_potential_projectile);
  w.put(c.ledger.reference_elastic);
  w.put(static_cast<std::uint8_t>(c.ledger.started));
  if (c.stage == CheckpointStage::Impact) {
    put_progress(w, c.impact);
  } else {
    w.put(c.preparation.steps_done);
    w.put_vector(c.preparation.readings);
    w.put(c.preparation.wall_speed);
  }
  w.put_string(c.runner);
  w.put(checksum64(w.bytes()));
  return std::move(w.bytes());
}

Checkpoint parse_checkpoint(std::string_view bytes, const std::string& name) {
  const auto fail = [&](const std::string& what) -> CheckpointError { return CheckpointError(name + ": " + what); };
  if (bytes.size() < sizeof kMagic + sizeof(std::uint32_t) + kChecksumSize)
    throw fail("truncated: " + std::to_string(bytes.size()) + " bytes is shorter than any checkpoint");
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw fail("bad magic: not a crater checkpoint (expected \"CRATRCKP\" at the start)");
  std::uint32_t version;
  std::memcpy(&version, bytes.data() + sizeof kMagic, sizeof version);
  if (version != kCheckpointVersion)
    throw fail("unsupported version " + std::to_string(version) + ": this build reads checkpoints of version " +
               std::to_string(kCheckpointVersion) + " (resume with the build that wrote it)");
  const std::string_view body = bytes.substr(0, bytes.size() - kChecksumSize);
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + body.size(), sizeof stored);
  if (stored != checksum64(body))
    throw fail("checksum mismatch: the checkpoint is truncated, altered or corrupted");
  try {
    ByteReader in(body.substr(sizeof kMagic + sizeof version), "");
    Checkpoint c;
    c.recipe = in.get_string("recipe");
    c.recipe_path = in.get_string("recipe path");
    const auto stage = in.get<std::uint8_t>("stage");
    if (stage > static_cast<std::uint8_t>(CheckpointStage::Preparation))
      throw ByteStreamError("stage " + std::to_string(stage) + " is neither an impact (0) nor a preparation (1)");
    c.stage = static_cast<CheckpointStage>(stage);
    c.world = parse_bed_file(in.get_string("world"), name + " (its world)");
    c.ledger.sums = in.get<LedgerSums>("ledger sums");
    c.ledger.reference_kinetic = in.get<double>("ledger reference");
    c.ledger.reference_potential_grain = in.get<double>("ledger reference");
    c.ledger.reference_potential_projectile = in.get<double>("ledger reference");
    c.ledger.reference_elastic = in.get<double>("ledger reference");
    c.ledger.started = in.get<std::uint8_t>("ledger started") != 0;
    if (c.stage == CheckpointStage::Preparation) {
      c.preparation.steps_done = in.get<std::uint64_t>("preparation steps");
      c.preparation.readings = in.get_vector<double>("preparation readings");
      c.preparation.wall_speed = in.get<double>("wall speed");
    } else {
      c.impact = get_progress(in);
    }
    c.runner = in.get_string("runner state");
    in.expect_end("the runner state");
    if (c.stage == CheckpointStage::Impact && c.impact.ball_id >= c.world.state.particles.size())
      throw ByteStreamError("the ball's id " + std::to_string(c.impact.ball_id) + " is not among the world's " +
                            std::to_string(c.world.state.particles.size()) + " particles");
    return c;
  } catch (const ByteStreamError& e) {
    throw fail(e.what());
  } catch (const BedFileError& e) {
    throw CheckpointError(e.what());
  }
}

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  try {
    write_file_atomic(path, checkpoint_bytes(c));
  } catch (const FileWriteError& e) {
    throw CheckpointError(e.what());
  } catch (const BedFileError& e) {
    throw CheckpointError(path + ": " + e.what());
  }
}

Checkpoint read_checkpoint(const std::string& path) {
  const std::optional<std::string> bytes = file_bytes(path);
  if (!bytes) throw CheckpointError(path + ": cannot open");
  return parse_checkpoint(*bytes, path);
}

}  // namespace crater::sim
