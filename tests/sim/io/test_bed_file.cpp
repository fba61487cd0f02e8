// Bed files: a round trip is bit-exact, and anything damaged, truncated, from
// another version or otherwise invalid is refused with a message that says
// what is wrong. Writes are atomic: failures leave no partial file and keep
// the previous one.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "sim/core/world.hpp"
#include "sim/io/atomic_file.hpp"
#include "sim/io/bed_file.hpp"
#include "tests/support/scenes.hpp"
#include "tests/support/same_bits.hpp"

namespace fs = std::filesystem;
namespace sim = crater::sim;
// Not `using namespace`: the fixture is called BedFile, like the struct.
using sim::BedFileError;
using sim::Box;
using sim::content_hash;
using sim::Particles;
using sim::read_bed_file;
using sim::World;
using sim::WorldConfig;
using sim::WorldState;
using sim::write_bed_file;

namespace {

using crater::test::same_bits;


using Bytes = std::vector<char>;

WorldConfig scene_config() {
  WorldConfig cfg;
  cfg.box = Box{.periodic_x = true, .x_min = 0.0, .width = 20.0};
  cfg.sort_every_builds = 1;  // make sure the world reorders itself
  return cfg;
}

// A settling bed with springs and reordered particles, shared by the tests.
const sim::BedFile& sample_bed() {
  static const sim::BedFile bed = [] {
    World w(scene_config());
    crater::test::add_floor(w, 0.0);
    crater::test::add_lattice_grains(w, 300, 0.9, 1.1, 0.05, 0.3, 5u);
    w.run(5000);
    return sim::BedFile{w.state(), w.config().box, "[bed]\nwidth = 20\nseed = 5\n",
                        R"({"grains": 300, "packing": 0.8})"};
  }();
  return bed;
}

void expect_same_particles(const Particles& p, const Particles& q) {
  for (auto m : {&Particles::x, &Particles::y, &Particles::vx, &Particles::vy, &Particles::theta,
                 &Particles::omega, &Particles::fx, &Particles::fy, &Particles::torque,
                 &Particles::radius, &Particles::mass, &Particles::inv_mass, &Particles::inertia,
                 &Particles::inv_inertia, &Particles::x_initial})
    EXPECT_TRUE(same_bits(p.*m, q.*m));
  EXPECT_TRUE(same_bits(p.kind, q.kind));
  EXPECT_TRUE(same_bits(p.id, q.id));
}

void expect_same_state(const WorldState& a, const WorldState& b) {
  expect_same_particles(a.particles, b.particles);
  ASSERT_EQ(a.springs.size(), b.springs.size());
  for (std::size_t k = 0; k < a.springs.size(); ++k) {
    EXPECT_EQ(a.springs[k].id_a, b.springs[k].id_a);
    EXPECT_EQ(a.springs[k].id_b, b.springs[k].id_b);
    EXPECT_TRUE(same_bits(a.springs[k].xi, b.springs[k].xi));
  }
  EXPECT_TRUE(same_bits(a.time, b.time));
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_TRUE(same_bits(a.x_at_build, b.x_at_build));
  EXPECT_TRUE(same_bits(a.y_at_build, b.y_at_build));
  EXPECT_EQ(a.builds_since_sort, b.builds_since_sort);
}

// A fresh folder per test, removed afterwards.
class BedFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("crater_bed_file_") + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  // Writes the sample bed and returns its path.
  std::string written(const std::string& name = "bed.bed") const {
    const std::string p = path(name);
    write_bed_file(p, sample_bed());
    return p;
  }
  fs::path dir_;
};

Bytes read_bytes(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const std::string& p, const Bytes& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Recomputes the trailing checksum (documented as the content_hash function
// over every preceding byte), so that a deliberate patch reaches the check
// behind the checksum.
void rechecksum(Bytes& bytes) {
  const std::uint64_t h =
      std::stoull(content_hash(std::string(bytes.begin(), bytes.end() - 8)), nullptr, 16);
  std::memcpy(bytes.data() + bytes.size() - 8, &h, sizeof h);
}

// The reader's error for `p`, or "" if it loaded.
std::string read_error(const std::string& p) {
  try {
    read_bed_file(p);
  } catch (const BedFileError& e) {
    return e.what();
  }
  return "";
}

// Refused, with a message that starts with the path and contains `what`.
void expect_refused(const std::string& p, const std::string& what) {
  const std::string message = read_error(p);
  ASSERT_FALSE(message.empty()) << "file was accepted";
  EXPECT_EQ(message.rfind(p, 0), 0u) << message;
  EXPECT_NE(message.find(what), std::string::npos) << "wanted '" << what << "' in: " << message;
}

// Byte offsets of the blocks, from the layout in bed_file.hpp.
constexpr std::size_t kHeader = 96;
std::size_t n_particles() { return sample_bed().state.particles.size(); }
std::size_t n_springs() { return sample_bed().state.springs.size(); }
std::size_t clock_block() { return kHeader + 15 * 8 * n_particles(); }
std::size_t id_block() { return clock_block() + 2 * 8 * n_particles(); }
std::size_t kind_block() { return id_block() + 4 * n_particles(); }
std::size_t spring_block() { return kind_block() + n_particles(); }
std::size_t text_block() { return spring_block() + 16 * n_springs(); }

// Writes the sample bed, lets `patch` edit its bytes, re-checksums.
std::string patched(const std::string& p, void (*patch)(Bytes&)) {
  write_bed_file(p, sample_bed());
  Bytes bytes = read_bytes(p);
  patch(bytes);
  rechecksum(bytes);
  write_bytes(p, bytes);
  return p;
}

bool has_part_file(const fs::path& dir) {
  if (!fs::is_directory(dir)) return false;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".part") return true;
  return false;
}

}  // namespace

TEST_F(BedFile, RoundTripIsBitIdentical) {
  const sim::BedFile& bed = sample_bed();
  ASSERT_GT(bed.state.springs.size(), 0u) << "scene should have tangential springs";
  bool reordered = false;
  for (std::size_t i = 0; i < bed.state.particles.size(); ++i)
    reordered |= bed.state.particles.id[i] != i;
  ASSERT_TRUE(reordered) << "scene should have reordered its particles";

  const sim::BedFile back = read_bed_file(written());
  expect_same_state(bed.state, back.state);
  EXPECT_EQ(back.box.periodic_x, bed.box.periodic_x);
  EXPECT_TRUE(same_bits(back.box.x_min, bed.box.x_min));
  EXPECT_TRUE(same_bits(back.box.width, bed.box.width));
  EXPECT_EQ(back.preparation, bed.preparation);
  EXPECT_EQ(back.summary, bed.summary);
}

TEST_F(BedFile, RestoredWorldReproducesTheSavedStateBitForBit) {
  const sim::BedFile back = read_bed_file(written());
  World resumed(scene_config());
  resumed.resume(back.state);
  expect_same_state(resumed.state(), sample_bed().state);  // the lists' clock too
  // restore() keeps everything but the clock: its lists start anew, here.
  World restored(scene_config());
  restored.restore(back.state);
  WorldState s = restored.state();
  EXPECT_TRUE(same_bits(s.x_at_build, s.particles.x));
  EXPECT_TRUE(same_bits(s.y_at_build, s.particles.y));
  s.x_at_build = sample_bed().state.x_at_build;
  s.y_at_build = sample_bed().state.y_at_build;
  s.builds_since_sort = sample_bed().state.builds_since_sort;
  expect_same_state(s, sample_bed().state);
}

// A version-1 file (no neighbour-list clock: an 88-byte header without the
// sort count, no x_at_build/y_at_build blocks) still reads, as if its lists
// had just been built.
TEST_F(BedFile, VersionOneFileReadsWithoutItsClock) {
  Bytes bytes = read_bytes(written());
  bytes.erase(bytes.begin() + static_cast<long>(clock_block()), bytes.begin() + static_cast<long>(id_block()));
  bytes.erase(bytes.begin() + 88, bytes.begin() + 96);
  bytes[8] = 1;    // version
  bytes[12] = 88;  // header size
  rechecksum(bytes);
  const std::string p = path("v1.bed");
  write_bytes(p, bytes);
  const WorldState back = read_bed_file(p).state;
  WorldState expected = sample_bed().state;
  expected.x_at_build = expected.particles.x;
  expected.y_at_build = expected.particles.y;
  expected.builds_since_sort = 0;
  expect_same_state(back, expected);
}

TEST_F(BedFile, EmptyStateAndTextsRoundTrip) {
  const std::string p = path("empty.bed");
  write_bed_file(p, sim::BedFile{});
  const sim::BedFile back = read_bed_file(p);
  EXPECT_EQ(back.state.particles.size(), 0u);
  EXPECT_TRUE(back.state.springs.empty());
  EXPECT_TRUE(back.preparation.empty());
  EXPECT_TRUE(back.summary.empty());
}

TEST_F(BedFile, MissingFileCannotBeOpened) { expect_refused(path("nothing.bed"), "cannot open"); }

TEST_F(BedFile, TruncatedFileIsRefused) {
  const std::string good = written();
  const Bytes bytes = read_bytes(good);
  for (std::size_t keep : {std::size_t{0}, std::size_t{7}, std::size_t{40}, kHeader + 8,
                           spring_block() + 5, bytes.size() / 2, bytes.size() - 1}) {
    SCOPED_TRACE("kept " + std::to_string(keep) + " bytes");
    const std::string p = path("cut.bed");
    write_bytes(p, Bytes(bytes.begin(), bytes.begin() + static_cast<long>(keep)));
    expect_refused(p, "truncated");
    expect_refused(p, "file has " + std::to_string(keep));
  }
}

TEST_F(BedFile, FlippedByteIsRefused) {
  const std::string good = written();
  const Bytes bytes = read_bytes(good);
  const std::size_t end = bytes.size();
  struct Flip {
    std::size_t offset;
    const char* what;
  };
  const Flip flips[] = {
      {0, "bad magic"},
      {8, "unsupported version"},
      {12, "header size"},
      {16, "321 particles"},  // particle count: the size no longer matches
      {33, "checksum"},
      {45, "checksum"},
      {56, "checksum"},
      {64, "checksum"},
      {kHeader + 3, "checksum"},
      {kHeader + 9 * 8 * n_particles() + 17, "checksum"},
      {clock_block() + 8 * n_particles() + 3, "checksum"},
      {88, "checksum"},
      {id_block() + 2, "checksum"},
      {kind_block() + 7, "checksum"},
      {spring_block() + 12, "checksum"},
      {text_block() + 4, "checksum"},
      {end - 9, "checksum"},
      {end - 8, "checksum"},
      {end - 1, "checksum"},
  };
  ASSERT_EQ(n_particles(), 300u + 20u);  // floor of 20 plus 300 grains: offsets above assume it
  for (const Flip& f : flips) {
    SCOPED_TRACE("flipped byte " + std::to_string(f.offset));
    Bytes bad = bytes;
    bad[f.offset] = static_cast<char>(bad[f.offset] ^ 0x01);
    const std::string p = path("flipped.bed");
    write_bytes(p, bad);
    expect_refused(p, f.what);
  }
}

TEST_F(BedFile, WrongMagicIsRefused) {
  const std::string p = path("other.bed");
  write_bytes(p, Bytes(200, 'x'));
  expect_refused(p, "not a crater bed file");
}

TEST_F(BedFile, FutureVersionIsRefused) {
  const std::string p = patched(path("v3.bed"), [](Bytes& b) { b[8] = 3; });
  expect_refused(p,
                 "unsupported version: the file has format version 3, this build reads versions 1 to 2");
}

TEST_F(BedFile, KindByteOutOfRangeIsRefused) {
  const std::string p = patched(path("kind.bed"), [](Bytes& b) { b[kind_block() + 5] = 7; });
  expect_refused(p, "particle 5 ('kind') has kind byte 7");
}

TEST_F(BedFile, NonFinitePositionIsRefused) {
  const std::string p = patched(path("nan.bed"), [](Bytes& b) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::memcpy(b.data() + kHeader + 8 * n_particles() + 8 * 3, &nan, sizeof nan);  // y[3]
  });
  expect_refused(p, "particle 3 ('y') is not finite");
}

// Two grains at one place load as nothing a contact law can start from (the
// health check would later blame the time step): refused at load, both named.
TEST_F(BedFile, CoincidentGrainsAreRefusedWithTheirIds) {
  const std::string p = patched(path("coincident.bed"), [](Bytes& b) {
    const std::size_t n = n_particles();
    std::memcpy(b.data() + kHeader + 8 * 7, b.data() + kHeader + 8 * 3, 8);                  // x[7] = x[3]
    std::memcpy(b.data() + kHeader + 8 * n + 8 * 7, b.data() + kHeader + 8 * n + 8 * 3, 8);  // y[7] = y[3]
  });
  expect_refused(p, "overlap by");
  expect_refused(p, "of the smaller diameter");
  expect_refused(p, "two particles at one place are no state to start from");
}

TEST_F(BedFile, NonPositiveRadiusIsRefused) {
  const std::string p = patched(path("radius.bed"), [](Bytes& b) {
    const double zero = 0.0;
    std::memcpy(b.data() + kHeader + 9 * 8 * n_particles(), &zero, sizeof zero);  // radius[0]
  });
  expect_refused(p, "particle 0 ('radius') is not positive");
}

TEST_F(BedFile, IdsThatAreNotAPermutationAreRefused) {
  const std::string p = patched(path("ids.bed"), [](Bytes& b) {
    std::memcpy(b.data() + id_block() + 4, b.data() + id_block(), 4);  // id[1] = id[0]
  });
  expect_refused(p, "ids are not a permutation");
}

TEST_F(BedFile, SpringToMissingIdIsRefused) {
  const std::string p = patched(path("spring.bed"), [](Bytes& b) {
    const std::uint32_t beyond = 5000;
    std::memcpy(b.data() + spring_block() + 4, &beyond, sizeof beyond);  // springs[0].id_b
  });
  expect_refused(p, "refers to an id >= particle count");
}

TEST_F(BedFile, StringLengthPastTheEndIsRefused) {
  const std::string p = patched(path("text.bed"), [](Bytes& b) { b[80] = 100; });  // summary size
  expect_refused(p, "truncated: the header implies");
}

TEST_F(BedFile, WritingIntoMissingFolderFailsClearly) {
  const std::string p = path("no/such/folder/bed.bed");
  try {
    write_bed_file(p, sample_bed());
    FAIL() << "write succeeded";
  } catch (const BedFileError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(p, 0), 0u) << message;
    EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
    EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
  }
  EXPECT_FALSE(has_part_file(dir_));
}

TEST_F(BedFile, WritingUnderARegularFileFailsClearly) {
  write_bytes(path("plain"), Bytes(10, 'a'));
  const std::string p = path("plain/bed.bed");  // parent is a file: unwritable even as root
  try {
    write_bed_file(p, sample_bed());
    FAIL() << "write succeeded";
  } catch (const BedFileError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(p, 0), 0u) << message;
    EXPECT_NE(message.find("Not a directory"), std::string::npos) << message;
  }
  EXPECT_FALSE(has_part_file(dir_));
  EXPECT_EQ(read_bytes(path("plain")), Bytes(10, 'a'));
}

TEST_F(BedFile, FailedRenameLeavesNoPartFileAndTargetIntact) {
  const std::string p = path("taken");
  fs::create_directories(p);
  write_bytes(path("taken/keep"), Bytes(3, 'k'));  // the target is a non-empty folder
  EXPECT_THROW(write_bed_file(p, sample_bed()), BedFileError);
  EXPECT_FALSE(has_part_file(dir_));
  EXPECT_EQ(read_bytes(path("taken/keep")), Bytes(3, 'k'));
}

TEST_F(BedFile, FailedOverwriteKeepsTheOldFile) {
  const std::string p = written();
  const Bytes before = read_bytes(p);
  // The partial file (named with the writer's process id) cannot be created.
  fs::create_directories(p + "." + std::to_string(::getpid()) + ".part/blocker");
  sim::BedFile other = sample_bed();
  other.summary = "{}";
  EXPECT_THROW(write_bed_file(p, other), BedFileError);
  EXPECT_EQ(read_bytes(p), before);
  expect_same_state(read_bed_file(p).state, sample_bed().state);
}

TEST_F(BedFile, OverwriteReplacesTheOldFile) {
  const std::string p = written();
  sim::BedFile other = sample_bed();
  other.summary = "{}";
  write_bed_file(p, other);
  EXPECT_EQ(read_bed_file(p).summary, "{}");
  EXPECT_FALSE(has_part_file(dir_));
}

// What a writer killed mid-write leaves, and only that, is found and removed
// below a folder (a run folder copied to be continued): the temporaries of
// any process, with or without an extension kept for ffmpeg, at any depth.
TEST_F(BedFile, AKilledWritersTemporariesAreFoundAndRemoved) {
  fs::create_directories(path("run/dump"));
  for (const char* f : {"run/final.bed.4242.part", "run/dump/particles_00006.lammpstrj.19469.part",
                        "run/movie.77.part.mp4", "run/keep.part", "run/part.csv", "run/dump/particles_00006.lammpstrj",
                        "run/x.12a.part"})
    write_bytes(path(f), Bytes(2, 'x'));
  EXPECT_TRUE(sim::is_temporary(sim::temporary_for(path("run/final.bed"))));
  EXPECT_TRUE(sim::is_temporary(sim::temporary_for(path("run/movie.mp4"), true)));
  EXPECT_EQ(sim::remove_temporaries(path("run")), 3u);
  std::vector<std::string> left;
  for (const auto& e : fs::recursive_directory_iterator(path("run")))
    if (e.is_regular_file()) left.push_back(fs::relative(e.path(), path("run")).string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"dump/particles_00006.lammpstrj", "keep.part", "part.csv", "x.12a.part"}));
}

TEST_F(BedFile, InvalidStateIsNotWritten) {
  sim::BedFile bad = sample_bed();
  bad.state.particles.x[2] = std::numeric_limits<double>::infinity();
  const std::string p = path("bad.bed");
  EXPECT_THROW(write_bed_file(p, bad), BedFileError);
  EXPECT_FALSE(fs::exists(p));
  EXPECT_FALSE(has_part_file(dir_));
}

TEST_F(BedFile, ContentHashIsStableSensitiveAndSixteenLowercaseHexDigits) {
  const std::string recipe = "[bed]\nwidth = 100\nseed = 1\n";
  EXPECT_EQ(content_hash(recipe), content_hash(std::string(recipe)));
  EXPECT_NE(content_hash(recipe), content_hash("[bed]\nwidth = 100\nseed = 2\n"));
  EXPECT_NE(content_hash(""), content_hash(" "));
  for (const std::string& text : {recipe, std::string()}) {
    const std::string h = content_hash(text);
    ASSERT_EQ(h.size(), 16u);
    for (char c : h) EXPECT_TRUE((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f')) << h;
  }
  EXPECT_EQ(content_hash(""), "cbf29ce484222325");   // FNV-1a 64 offset basis
  EXPECT_EQ(content_hash("a"), "af63dc4c8601ec8c");  // published FNV-1a 64 test vector
}
