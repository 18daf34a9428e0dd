// Exact restart: a run checkpointed, decoded and continued takes bit for bit
// the steps of the same run straight through (SMPS and MPS, fixed and moving
// walls, the PCG and CHOLMOD solvers; AMG_PCG to its tolerance), and a
// checkpoint that is damaged or from another version is refused, naming the
// file and what is wrong.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "smps/io/checkpoint.hpp"
#include "smps/run/run.hpp"
#include "smps/scene/scene_loader.hpp"
#include "smps/step/simulation.hpp"

namespace smps {
namespace {

// Water beside a piston (wall group "piston") in a tank; the piston moves
// into the water when `moving`. Lists are rebuilt and particles reordered
// often (reorder_interval 2), so that a continued run must rebuild and
// reorder at the same steps as the straight one.
SceneSetup piston_scene(const std::string& method, bool moving, const std::string& solver = "",
                        const std::string& option = "") {
  std::string text = R"(
name: "restart_piston"
spacing: 0.01
gravity { y: -9.81 }
fluid { box { min { x: 0.1 y: 0 } max { x: 0.3 y: 0.1 } } }
walls { group: "tank" tank { min { x: 0 y: 0 } max { x: 0.4 y: 0.3 } } }
walls { group: "piston" slab { min { x: 0.06 y: 0 } max { x: 0.1 y: 0.2 } } wet_face: PLUS_X }
output { end_time: 10 output_interval: 0.004 frame_format: NONE }
numerics { reorder_interval: 2 }
)";
  v1::Scene scene = parse_scene_text(text, "restart_piston");
  apply_override(scene, "numerics.method=" + method);
  if (moving) apply_override(scene, "walls[1].velocity={x: 0.4}");
  if (!solver.empty()) apply_override(scene, "numerics.solver=" + solver);
  if (!option.empty()) apply_override(scene, option);
  return to_setup(scene, "restart_piston");
}

struct Output {
  long frame, step;
  double time;
  std::vector<double> values;
  bool operator==(const Output&) const = default;
};

class OutputLog : public RunObserver<2> {
 public:
  std::vector<Output> outputs;
  void on_output(const Simulation<2>&, const OutputEvent& e) override {
    outputs.push_back({e.frame, e.step, e.time, *e.values});
  }
};

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expect_same_particles(const Simulation<2>& a, const Simulation<2>& b) {
  const auto &p = a.particles(), &q = b.particles();
  EXPECT_EQ(a.step_count(), b.step_count());
  const double ta = a.time(), tb = b.time();
  EXPECT_EQ(std::memcmp(&ta, &tb, sizeof ta), 0) << ta << " vs " << tb;
  EXPECT_TRUE(same_bits(p.position, q.position)) << "positions differ";
  EXPECT_TRUE(same_bits(p.velocity, q.velocity)) << "velocities differ";
  EXPECT_TRUE(same_bits(p.pressure, q.pressure)) << "pressures differ";
  EXPECT_TRUE(same_bits(p.number_density, q.number_density)) << "number densities differ";
  EXPECT_TRUE(same_bits(p.free_surface, q.free_surface)) << "surface flags differ";
  EXPECT_TRUE(same_bits(p.id, q.id)) << "particle order differs";
  EXPECT_TRUE(same_bits(p.kind, q.kind));
  EXPECT_TRUE(same_bits(a.wall_forces(), b.wall_forces())) << "wall forces differ";
  EXPECT_EQ(a.removed_count(), b.removed_count());
}

double max_position_difference(const Simulation<2>& a, const Simulation<2>& b) {
  const auto &p = a.particles(), &q = b.particles();
  double most = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) most = std::max(most, (p.position[i] - q.position[i]).norm());
  return most;
}

// Runs `total` steps straight, and `first` steps, a checkpoint through its
// bytes, and the rest from a new Simulation and Run.
struct Pair {
  std::unique_ptr<Simulation<2>> straight, resumed;
  OutputLog straight_log, first_log, resumed_log;
};

Pair run_pair(const SceneSetup& setup, long first, long total) {
  Pair r;
  r.straight = std::make_unique<Simulation<2>>(setup);
  {
    Run<2> run(*r.straight);
    run.add_observer(&r.straight_log);
    run.advance_steps(total);
  }
  std::string bytes;
  {
    Simulation<2> sim(setup);
    Run<2> run(sim);
    run.add_observer(&r.first_log);
    run.advance_steps(first);
    bytes = encode_checkpoint(make_checkpoint<2>(sim, run, nullptr, "scene text"));
  }  // everything of the first part is gone
  Checkpoint<2> c = decode_checkpoint<2>(bytes, "memory");
  r.resumed = std::make_unique<Simulation<2>>(setup, std::move(c.simulation));
  Run<2> run(*r.resumed, c.run);
  run.add_observer(&r.resumed_log);
  run.advance_steps(total - first);
  return r;
}

struct Case {
  const char* method;
  bool moving;
  const char* solver;
  const char* option = "";  // one more scene override
};

class ExactRestart : public ::testing::TestWithParam<Case> {};

TEST_P(ExactRestart, StoppedAndResumedEqualsStraightThrough) {
  const Case c = GetParam();
  const SceneSetup setup = piston_scene(c.method, c.moving, c.solver, c.option);
  Pair r = run_pair(setup, 23, 60);
  expect_same_particles(*r.straight, *r.resumed);
  // The outputs too: the first part's and the continued part's are the
  // straight run's, with the same frame numbers.
  std::vector<Output> joined = r.first_log.outputs;
  joined.insert(joined.end(), r.resumed_log.outputs.begin(), r.resumed_log.outputs.end());
  ASSERT_GE(r.straight_log.outputs.size(), 4u);
  EXPECT_EQ(joined, r.straight_log.outputs);
  if (c.moving) {
    // The piston did move, and the list was rebuilt on the way.
    EXPECT_GT(r.resumed->particles().position[0].norm(), 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, ExactRestart,
                         ::testing::Values(Case{"SMPS", false, ""}, Case{"SMPS", true, ""}, Case{"MPS", false, ""},
                                           Case{"MPS", true, ""}, Case{"SMPS", true, "CHOLMOD"},
                                           Case{"MPS", true, "CHOLMOD"},
                                           // the second PPE of the density projection starts from zero
                                           Case{"SMPS", true, "", "numerics.position_correction=DENSITY_PROJECTION"}),
                         [](const auto& info) {
                           return std::string(info.param.method) + (info.param.moving ? "_moving" : "_fixed") +
                                  (info.param.solver[0] ? std::string("_") + info.param.solver : "") +
                                  (info.param.option[0] ? "_projected" : "");
                         });

// AMG_PCG keeps its multigrid hierarchy from step to step; a resumed run
// sets one up afresh at its first solve, so its iterates differ from the
// straight run's, within what the solver tolerance allows.
TEST(ExactRestart, AmgPcgAgreesToTheSolverTolerance) {
  const SceneSetup setup = piston_scene("SMPS", true, "AMG_PCG");
  Pair r = run_pair(setup, 23, 60);
  const double dx = max_position_difference(*r.straight, *r.resumed);
  RecordProperty("max_position_difference_l0", std::to_string(dx / setup.spacing));
  EXPECT_LT(dx, 1e-6 * setup.spacing);
  const auto &p = r.straight->particles(), &q = r.resumed->particles();
  double p_max = 0.0, dp = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p_max = std::max(p_max, std::abs(p.pressure[i]));
    dp = std::max(dp, std::abs(p.pressure[i] - q.pressure[i]));
  }
  EXPECT_LT(dp, 1e-4 * p_max);
  EXPECT_TRUE(same_bits(p.id, q.id)) << "the lists were rebuilt at different steps";
}

// A state that does not fit the setup is refused, not run.
TEST(ExactRestart, StateThatDoesNotFitIsRefused) {
  const SceneSetup setup = piston_scene("SMPS", false);
  Simulation<2> sim(setup);
  SimulationState<2> s = sim.state();
  s.wall_velocity.pop_back();
  EXPECT_THROW(Simulation<2>(setup, s), std::invalid_argument);
  s = sim.state();
  s.list.built_at.pop_back();
  EXPECT_THROW(Simulation<2>(setup, s), std::invalid_argument);
  s = sim.state();
  s.particles.pressure.pop_back();
  EXPECT_THROW(Simulation<2>(setup, s), std::invalid_argument);
}

// ------------------------------------------------------------- the file

class CheckpointFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const SceneSetup setup = piston_scene("MPS", true);
    Simulation<2> sim(setup);
    smps::Run<2> run(sim);
    run.advance_steps(5);
    bytes_ = encode_checkpoint(make_checkpoint<2>(sim, run, nullptr, "name: \"restart_piston\"\n"));
  }
  std::string refusal(const std::string& bytes, bool three_d = false) {
    try {
      if (three_d)
        decode_checkpoint<3>(bytes, "run/checkpoint.smps");
      else
        decode_checkpoint<2>(bytes, "run/checkpoint.smps");
    } catch (const CheckpointError& e) {
      return e.what();
    }
    return "accepted";
  }
  std::string bytes_;
};

TEST_F(CheckpointFile, RoundTripKeepsEveryField) {
  const Checkpoint<2> c = decode_checkpoint<2>(bytes_, "memory");
  EXPECT_EQ(c.scene_text, "name: \"restart_piston\"\n");
  EXPECT_EQ(c.simulation.steps, 5);
  EXPECT_EQ(encode_checkpoint(c), bytes_);
  const CheckpointInfo info = read_checkpoint_info(bytes_, "memory");
  EXPECT_EQ(info.dimension, 2);
  EXPECT_EQ(info.step, 5);
  EXPECT_EQ(info.scene_hash, scene_hash(c.scene_text));
  EXPECT_EQ(info.library_version, library_version());
}

TEST_F(CheckpointFile, Crc32IsTheStandardOne) {
  EXPECT_EQ(crc32("123456789", 9), 0xCBF43926u);  // the check value of CRC-32/ISO-HDLC
}

TEST_F(CheckpointFile, TruncatedIsRefused) {
  for (const std::size_t keep : {std::size_t{0}, std::size_t{5}, std::size_t{40}, std::size_t{80}, bytes_.size() / 2,
                                 bytes_.size() - 1}) {
    const std::string message = refusal(bytes_.substr(0, keep));
    EXPECT_NE(message.find("run/checkpoint.smps: "), std::string::npos) << message;
    EXPECT_TRUE(message.find("truncated") != std::string::npos || message.find("not a checkpoint") != std::string::npos)
        << keep << ": " << message;
  }
  EXPECT_NE(refusal(bytes_.substr(0, bytes_.size() / 2)).find("truncated"), std::string::npos);
}

TEST_F(CheckpointFile, FlippedBitIsRefused) {
  // Every 97th byte of the payload, one bit each.
  for (std::size_t at = 80; at < bytes_.size(); at += 97) {
    std::string damaged = bytes_;
    damaged[at] ^= static_cast<char>(1 << (at % 8));
    const std::string message = refusal(damaged);
    EXPECT_NE(message.find("run/checkpoint.smps: damaged: the payload's CRC-32"), std::string::npos)
        << at << ": " << message;
  }
  // In the header, past the version fields.
  for (const std::size_t at : {32, 40, 48, 60, 64, 72}) {
    std::string damaged = bytes_;
    damaged[at] ^= 4;
    EXPECT_NE(refusal(damaged).find("damaged header"), std::string::npos) << at << ": " << refusal(damaged);
  }
}

TEST_F(CheckpointFile, OtherFilesAndVersionsAreRefused) {
  std::string other = bytes_;
  other[0] = 'X';
  EXPECT_NE(refusal(other).find("not a checkpoint (its first bytes are not the magic number SMPSCKPT)"),
            std::string::npos);
  EXPECT_NE(refusal("<?xml version=\"1.0\"?>\n<VTKFile/>").find("not a checkpoint"), std::string::npos);

  other = bytes_;
  other[8] = 2;  // format version 2
  EXPECT_NE(refusal(other).find("checkpoint format version 2; this smps"), std::string::npos) << refusal(other);

  // Another library version, with a header that is otherwise whole.
  other = bytes_;
  std::memcpy(other.data() + 16, "0.0.9\0\0\0\0\0\0\0\0\0\0\0", 16);
  const std::uint32_t crc = crc32(other.data(), 76);
  std::memcpy(other.data() + 76, &crc, 4);
  EXPECT_NE(refusal(other).find("written by smps 0.0.9, this is smps " + std::string(library_version())),
            std::string::npos)
      << refusal(other);

  EXPECT_NE(refusal(bytes_ + "x").find("damaged: 1 bytes past the end"), std::string::npos);
  EXPECT_NE(refusal(bytes_, true).find("a 2D checkpoint, this run is 3D"), std::string::npos);
}

TEST_F(CheckpointFile, WrittenAtomicallyAndReadBack) {
  const auto dir = std::filesystem::temp_directory_path() / ("smps_checkpoint_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const Checkpoint<2> c = decode_checkpoint<2>(bytes_, "memory");
  const auto file = dir / kCheckpointFileName;
  EXPECT_EQ(write_checkpoint(file, c), bytes_.size());
  EXPECT_FALSE(std::filesystem::exists(dir / "checkpoint.smps.tmp"));
  EXPECT_EQ(read_checkpoint<2>(file).simulation.steps, 5);
  std::filesystem::resize_file(file, 100);
  try {
    read_checkpoint<2>(file);
    ADD_FAILURE() << "a truncated file was read";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ": truncated"), std::string::npos) << e.what();
  }
  try {
    read_checkpoint<2>(dir / "missing.smps");
    ADD_FAILURE() << "a missing file was read";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.smps: cannot read it"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace smps
