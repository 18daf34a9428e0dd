// The command handling on its own: every command and every bad input, on
// the processor that the run thread drives, with a bus that records.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "command_processor.hpp"
#include "service_test_support.hpp"

namespace smps::service {
namespace {

using testing::command;
using testing::falling_block;
using testing::ping_bytes;
using testing::RecordingBus;
using testing::start_bytes;

class CommandProcessorTest : public ::testing::Test {
 protected:
  CommandProcessorTest() : publisher(bus, Channels::for_prefix("TEST")) {
    options.service_id = "test-service";
    options.max_particles = 5000;
  }

  v1::Reply send(const v1::Command& c) { return processor().handle(c.SerializeAsString()); }
  v1::Reply send_bytes(const std::string& bytes) { return processor().handle(bytes); }

  CommandProcessor& processor() {
    if (!processor_) processor_ = std::make_unique<CommandProcessor>(options, publisher);
    return *processor_;
  }

  v1::Reply start(const v1::Scene& scene, bool lockstep = false, bool replace = false) {
    return send_bytes(start_bytes(++next_id, scene, lockstep, replace));
  }

  v1::Reply step(int steps) {
    v1::Command c = command(++next_id);
    c.mutable_step()->set_steps(steps);
    return send(c);
  }

  // Steps a free run until it ends, as the run thread does.
  void run_to_end() {
    for (int i = 0; i < 100000 && processor().session()->free_running(); ++i) processor().session()->advance();
  }

  std::uint64_t next_id = 0;
  RecordingBus bus;
  Publisher publisher;
  ServiceOptions options;
  std::unique_ptr<CommandProcessor> processor_;
};

TEST_F(CommandProcessorTest, PingAnswersWithTheServiceAndIdleState) {
  const auto reply = send_bytes(ping_bytes(7));
  EXPECT_EQ(reply.code(), v1::OK);
  EXPECT_EQ(reply.request_id(), 7u);
  EXPECT_EQ(reply.client_id(), "test");
  EXPECT_EQ(reply.service_id(), "test-service");
  EXPECT_EQ(reply.state(), v1::IDLE);
}

TEST_F(CommandProcessorTest, UndecodableBytesAreMalformedAndTheNextCommandIsAnswered) {
  // 0xFF starts a field with wire type 7, which does not exist.
  const auto reply = send_bytes(std::string("\xff\xff\xff\xff", 4));
  EXPECT_EQ(reply.code(), v1::MALFORMED);
  EXPECT_NE(reply.message().find("not an smps.v1.Command"), std::string::npos);
  EXPECT_EQ(send_bytes(ping_bytes(1)).code(), v1::OK);
}

TEST_F(CommandProcessorTest, ACommandWithoutAKnownActionIsUnknownAction) {
  EXPECT_EQ(send(command(1)).code(), v1::UNKNOWN_ACTION);
  // Field 99 is an action a newer client might send: parsed as unknown.
  std::string bytes = command(2).SerializeAsString();
  bytes += std::string("\x9a\x06\x00", 3);  // tag (99 << 3 | 2), empty message
  const auto reply = send_bytes(bytes);
  EXPECT_EQ(reply.code(), v1::UNKNOWN_ACTION);
  EXPECT_EQ(reply.request_id(), 2u);
}

TEST_F(CommandProcessorTest, AnInvalidSceneNamesTheFieldAndTheReason) {
  v1::Scene scene = falling_block();
  scene.set_spacing(-0.01);
  const auto reply = start(scene);
  EXPECT_EQ(reply.code(), v1::INVALID_SCENE);
  EXPECT_EQ(reply.field(), "spacing");
  EXPECT_FALSE(reply.message().empty());
  EXPECT_EQ(reply.state(), v1::IDLE);
}

TEST_F(CommandProcessorTest, AnUnknownOverrideIsAnInvalidSceneNamingThePath) {
  v1::Command c = command(1);
  *c.mutable_start()->mutable_scene() = falling_block();
  c.mutable_start()->add_overrides("numerics.no_such_field=1");
  const auto reply = send(c);
  EXPECT_EQ(reply.code(), v1::INVALID_SCENE);
  EXPECT_NE((reply.field() + reply.message()).find("no_such_field"), std::string::npos) << reply.message();
}

TEST_F(CommandProcessorTest, SceneTextErrorsCarryTheSourceNameAndLine) {
  v1::Command c = command(1);
  c.mutable_start()->set_scene_text("spacing: 0.01\nbogus_field: 3\n");
  c.mutable_start()->set_scene_name("my_scene.pbtxt");
  const auto reply = send(c);
  EXPECT_EQ(reply.code(), v1::INVALID_SCENE);
  EXPECT_NE(reply.message().find("my_scene.pbtxt:2"), std::string::npos) << reply.message();
}

TEST_F(CommandProcessorTest, AMissingSceneFileIsAnInvalidScene) {
  v1::Command c = command(1);
  c.mutable_start()->set_scene_path("/nonexistent/scene.pbtxt");
  const auto reply = send(c);
  EXPECT_EQ(reply.code(), v1::INVALID_SCENE);
  EXPECT_NE(reply.message().find("/nonexistent/scene.pbtxt"), std::string::npos) << reply.message();
}

TEST_F(CommandProcessorTest, StartWhileRunningIsBusyUnlessReplaceIsAsked) {
  const auto first = start(falling_block(), /*lockstep=*/true);
  ASSERT_EQ(first.code(), v1::OK) << first.message();
  const auto busy = start(falling_block());
  EXPECT_EQ(busy.code(), v1::BUSY);
  EXPECT_NE(busy.message().find(first.run_id()), std::string::npos);
  EXPECT_EQ(busy.run_id(), first.run_id());  // the run in progress is untouched

  const auto replaced = start(falling_block(), false, /*replace=*/true);
  ASSERT_EQ(replaced.code(), v1::OK) << replaced.message();
  EXPECT_NE(replaced.run_id(), first.run_id());
  EXPECT_EQ(replaced.state(), v1::RUNNING);
}

TEST_F(CommandProcessorTest, ABadReplacementLeavesTheRunInProgress) {
  const auto first = start(falling_block(), true);
  v1::Scene bad = falling_block();
  bad.set_spacing(0.0);
  const auto refused = start(bad, false, /*replace=*/true);
  EXPECT_EQ(refused.code(), v1::INVALID_SCENE);
  EXPECT_EQ(refused.run_id(), first.run_id());
  EXPECT_EQ(refused.state(), v1::WAITING_FOR_STEP);
  EXPECT_EQ(step(1).code(), v1::OK);
}

TEST_F(CommandProcessorTest, ScenesOverMaxParticlesAreRefused) {
  // 6 x 6 = 36 particles against a limit of 30: within the estimate's
  // margin, so built, counted exactly and refused.
  options.max_particles = 30;
  auto exact = start(falling_block(6));
  EXPECT_EQ(exact.code(), v1::TOO_MANY_PARTICLES);
  EXPECT_NE(exact.message().find("36 particles"), std::string::npos) << exact.message();
  // A spacing 1e4 times finer would make ~3.6e9 particles: refused from the
  // estimate, before anything is allocated.
  v1::Scene huge = falling_block(6);
  huge.set_spacing(1e-6);
  auto estimated = start(huge);
  EXPECT_EQ(estimated.code(), v1::TOO_MANY_PARTICLES);
  EXPECT_EQ(estimated.field(), "spacing");
  EXPECT_EQ(send_bytes(ping_bytes(++next_id)).state(), v1::IDLE);
}

TEST_F(CommandProcessorTest, ARepeatedRequestIdGetsTheSameReplyAndStepsOnce) {
  ASSERT_EQ(start(falling_block(), true).code(), v1::OK);
  v1::Command c = command(500);
  c.mutable_step()->set_steps(3);
  const auto first = send(c);
  const auto again = send(c);
  ASSERT_EQ(first.code(), v1::OK);
  EXPECT_EQ(first.SerializeAsString(), again.SerializeAsString());
  EXPECT_EQ(processor().session()->simulation().step_count(), 3);
  // The same id from another client is another request.
  c.set_client_id("other");
  EXPECT_EQ(send(c).result().step(), 6);
}

TEST_F(CommandProcessorTest, LockstepAdvancesOnlyOnStepsAndReportsTimeAndForces) {
  const auto started = start(testing::tank_with_piston(), true);
  ASSERT_EQ(started.code(), v1::OK) << started.message();
  EXPECT_EQ(started.state(), v1::WAITING_FOR_STEP);
  EXPECT_EQ(processor().session()->simulation().step_count(), 0);

  const auto stepped = step(4);
  ASSERT_EQ(stepped.code(), v1::OK) << stepped.message();
  EXPECT_EQ(stepped.result().step(), 4);
  EXPECT_DOUBLE_EQ(stepped.result().time(), processor().session()->simulation().time());
  ASSERT_EQ(stepped.result().wall_forces_size(), 2);
  const auto& groups = processor().session()->simulation().particles().group_names;
  for (int g = 0; g < 2; ++g) EXPECT_EQ(stepped.result().wall_forces(g).group(), groups[g]);

  v1::Command until = command(++next_id);
  until.mutable_step()->set_until_time(0.02);
  const auto reached = send(until);
  ASSERT_EQ(reached.code(), v1::OK) << reached.message();
  // Run::advance shortens the last step to land on the time asked for.
  EXPECT_NEAR(reached.result().time(), 0.02, 1e-12);
}

TEST_F(CommandProcessorTest, WallMotionMovesTheGroupFromTheNextStepOn) {
  ASSERT_EQ(start(testing::tank_with_piston(), true).code(), v1::OK);
  ASSERT_EQ(step(2).code(), v1::OK);
  const auto& particles = processor().session()->simulation().particles();
  const int piston = particles.group_index("piston");
  ASSERT_GE(piston, 0);
  auto piston_x = [&] {
    std::vector<std::pair<std::uint32_t, double>> x;
    for (std::size_t i = 0; i < particles.size(); ++i)
      if (particles.wall_group[i] == piston) x.emplace_back(particles.id[i], particles.position[i][0]);
    std::sort(x.begin(), x.end());
    return x;
  };
  const auto before = piston_x();
  const double t0 = processor().session()->simulation().time();

  v1::Command move = command(++next_id);
  move.mutable_set_wall_motion()->set_group("piston");
  move.mutable_set_wall_motion()->mutable_velocity()->set_x(0.05);
  ASSERT_EQ(send(move).code(), v1::OK);
  const auto stepped = step(5);
  ASSERT_EQ(stepped.code(), v1::OK);
  const double elapsed = stepped.result().time() - t0;
  const auto after = piston_x();
  ASSERT_EQ(before.size(), after.size());
  // A prescribed wall moves rigidly by v * (elapsed time); the tolerance is
  // rounding over a handful of additions of O(0.1) m.
  for (std::size_t k = 0; k < before.size(); ++k)
    EXPECT_NEAR(after[k].second - before[k].second, 0.05 * elapsed, 1e-12);

  v1::Command unknown = command(++next_id);
  unknown.mutable_set_wall_motion()->set_group("paddle");
  const auto refused = send(unknown);
  EXPECT_EQ(refused.code(), v1::INVALID_ARGUMENT);
  EXPECT_EQ(refused.field(), "set_wall_motion.group");
  EXPECT_NE(refused.message().find("piston"), std::string::npos);  // lists the groups there are
}

TEST_F(CommandProcessorTest, PauseResumeAndStepWhilePaused) {
  ASSERT_EQ(start(falling_block()).code(), v1::OK);
  v1::Command pause = command(++next_id);
  pause.mutable_pause();
  EXPECT_EQ(send(pause).state(), v1::PAUSED);
  EXPECT_FALSE(processor().session()->free_running());
  EXPECT_EQ(step(2).result().step(), 2);  // single-stepping a paused run
  v1::Command resume = command(++next_id);
  resume.mutable_resume();
  EXPECT_EQ(send(resume).state(), v1::RUNNING);
  EXPECT_EQ(step(1).code(), v1::WRONG_STATE);  // a free run is not stepped by hand
}

TEST_F(CommandProcessorTest, CommandsThatNeedARunSayThereIsNone) {
  v1::Command c = command(1);
  c.mutable_pause();
  EXPECT_EQ(send(c).code(), v1::NO_RUN);
  EXPECT_EQ(step(1).code(), v1::NO_RUN);
}

TEST_F(CommandProcessorTest, SetParametersTakeEffectAtTheNextStep) {
  ASSERT_EQ(start(falling_block(), true).code(), v1::OK);
  v1::Command set = command(++next_id);
  set.mutable_set()->set_max_dt(2e-4);
  set.mutable_set()->mutable_gravity()->set_y(0.0);
  ASSERT_EQ(send(set).code(), v1::OK);
  const auto& sim = processor().session()->simulation();
  const double v_before = sim.particles().velocity[0][1];
  const auto stepped = step(3);
  ASSERT_EQ(stepped.code(), v1::OK);
  EXPECT_LE(stepped.result().dt(), 2e-4 * (1 + 1e-12));
  // No gravity, no pressure in free fall: the velocity no longer changes.
  EXPECT_NEAR(sim.particles().velocity[0][1], v_before, 1e-12);
}

TEST_F(CommandProcessorTest, SetParametersIsAllOrNothing) {
  ASSERT_EQ(start(falling_block(), true).code(), v1::OK);
  const double max_dt = processor().session()->simulation().time_step_limits().max_dt;
  v1::Command set = command(++next_id);
  set.mutable_set()->set_max_dt(max_dt / 4);
  set.mutable_set()->add_overrides("numerics.courant=5");  // outside (0, 1]
  const auto refused = send(set);
  EXPECT_EQ(refused.code(), v1::INVALID_ARGUMENT);
  EXPECT_EQ(refused.field(), "numerics.courant") << refused.message();
  EXPECT_EQ(processor().session()->simulation().time_step_limits().max_dt, max_dt);

  v1::Command fixed = command(++next_id);
  fixed.mutable_set()->add_overrides("spacing=0.02");
  const auto not_changeable = send(fixed);
  EXPECT_EQ(not_changeable.code(), v1::INVALID_ARGUMENT);
  EXPECT_EQ(not_changeable.field(), "spacing");
}

TEST_F(CommandProcessorTest, AnUnstableRunEndsAsFailedWithTheReason) {
  ASSERT_EQ(start(testing::escaping_block()).code(), v1::OK);
  run_to_end();
  const auto* session = processor().session();
  EXPECT_EQ(session->state(), v1::FAILED);
  EXPECT_NE(session->reason().find("domain"), std::string::npos) << session->reason();
  // It left 0.1 m away at 50 m/s: after about 2 ms, long before the end time.
  EXPECT_LT(session->simulation().time(), 0.1);
  EXPECT_EQ(send_bytes(ping_bytes(++next_id)).state(), v1::FAILED);
  EXPECT_EQ(start(falling_block()).code(), v1::OK);  // and the next run starts
}

TEST_F(CommandProcessorTest, ALockstepStepIntoAFailureRepliesRunFailed) {
  ASSERT_EQ(start(testing::escaping_block(), true).code(), v1::OK);
  const auto reply = step(100000);
  EXPECT_EQ(reply.code(), v1::RUN_FAILED);
  EXPECT_EQ(reply.state(), v1::FAILED);
  EXPECT_NE(reply.message().find("domain"), std::string::npos);
}

TEST_F(CommandProcessorTest, ARecordedRunWritesTheFilesOfSmpsRun) {
  const auto dir = std::filesystem::temp_directory_path() / ("smps-service-record-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  v1::Command c = command(1);
  *c.mutable_start()->mutable_scene() = falling_block();
  c.mutable_start()->set_record_dir(dir.string());
  ASSERT_EQ(send(c).code(), v1::OK);
  run_to_end();
  EXPECT_EQ(processor().session()->state(), v1::FINISHED);
  std::ifstream json(dir / "run.json");
  const std::string text((std::istreambuf_iterator<char>(json)), {});
  EXPECT_NE(text.find("\"completed\""), std::string::npos) << text;
  // end_time / output_interval = 5 outputs after frame 0, plus the header.
  std::ifstream csv(dir / "diagnostics.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 1 + 6);
  EXPECT_TRUE(std::filesystem::exists(dir / "scene.pbtxt"));
  std::filesystem::remove_all(dir);
}

TEST_F(CommandProcessorTest, AStoppedRunIsStoppedAndARecordFolderThatCannotBeMadeIsRefused) {
  v1::Command c = command(++next_id);
  *c.mutable_start()->mutable_scene() = falling_block();
  c.mutable_start()->set_record_dir("/proc/no-such-place/run");
  const auto refused = send(c);
  EXPECT_EQ(refused.code(), v1::INVALID_ARGUMENT);
  EXPECT_EQ(refused.field(), "record_dir");

  ASSERT_EQ(start(falling_block()).code(), v1::OK);
  v1::Command stop = command(++next_id);
  stop.mutable_stop()->set_reason("enough");
  const auto stopped = send(stop);
  EXPECT_EQ(stopped.state(), v1::STOPPED);
  EXPECT_EQ(processor().session()->reason(), "enough");
  EXPECT_EQ(send(stop).code(), v1::OK);  // the same id: the same answer
  stop.set_request_id(++next_id);
  EXPECT_EQ(send(stop).code(), v1::NO_RUN);
}

TEST_F(CommandProcessorTest, CorruptedCommandsNeverBreakTheProcessor) {
  // Truncations and random byte flips of valid commands; a small particle
  // limit keeps a flipped spacing from making a slow scene.
  options.max_particles = 400;
  // Each gets a fresh request id first: a repeated one would be answered
  // from the cache without being executed.
  std::vector<v1::Command> valid(3);
  valid[0].mutable_ping();
  *valid[1].mutable_start()->mutable_scene() = falling_block();
  valid[1].mutable_start()->set_lockstep(true);
  valid[2].mutable_step()->set_steps(2);
  std::mt19937 random(12345);
  int answered = 0;
  for (int i = 0; i < 3000; ++i) {
    v1::Command c = valid[i % valid.size()];
    c.set_request_id(1000 + i);
    c.set_client_id("fuzz");
    std::string bytes = c.SerializeAsString();
    if (i % 2 == 0) {
      bytes.resize(random() % (bytes.size() + 1));
    } else {
      for (int flips = 1 + random() % 4; flips > 0; --flips) bytes[random() % bytes.size()] ^= 1 << (random() % 8);
    }
    const auto reply = send_bytes(bytes);
    answered += reply.service_id() == "test-service";
    if (processor().session() && processor().session()->free_running()) processor().session()->advance();
  }
  EXPECT_EQ(answered, 3000);
  EXPECT_EQ(send_bytes(ping_bytes(99999)).code(), v1::OK);
}

}  // namespace
}  // namespace smps::service
