// When frames go out: cadence in steps, in simulated time, at outputs, and
// the wall-clock rate limit.
#include <gtest/gtest.h>

#include "publish_schedule.hpp"

namespace smps::service {
namespace {

TEST(PublishSchedule, EveryNSteps) {
  PublishSettings settings;
  settings.cadence = Cadence::EverySteps;
  settings.every_steps = 3;
  PublishSchedule schedule;
  std::vector<long> due;
  for (long step = 1; step <= 10; ++step)
    if (schedule.due_after_step(settings, step, 0.0)) due.push_back(step);
  EXPECT_EQ(due, (std::vector<long>{3, 6, 9}));
}

TEST(PublishSchedule, EverySimulatedIntervalTakesTheFirstStepAtOrAfterEachMultiple) {
  PublishSettings settings;
  settings.cadence = Cadence::EverySimSeconds;
  settings.every_sim_seconds = 0.1;
  PublishSchedule schedule;
  schedule.reset(settings, 0.0);
  std::vector<long> due;
  // Steps of 0.03 s: times 0.03, 0.06, 0.09, 0.12 (first past 0.1), ...
  for (long step = 1; step <= 12; ++step)
    if (schedule.due_after_step(settings, step, 0.03 * step)) due.push_back(step);
  EXPECT_EQ(due, (std::vector<long>{4, 7, 10}));  // 0.12, 0.21, 0.30
}

TEST(PublishSchedule, AStepLandingOnTheMultipleCounts) {
  PublishSettings settings;
  settings.cadence = Cadence::EverySimSeconds;
  settings.every_sim_seconds = 0.1;
  PublishSchedule schedule;
  schedule.reset(settings, 0.0);
  EXPECT_FALSE(schedule.due_after_step(settings, 1, 0.05));
  EXPECT_TRUE(schedule.due_after_step(settings, 2, 0.1 - 1e-15));  // 0.05 + 0.05 with rounding
}

TEST(PublishSchedule, OutputsAndTheInitialFrame) {
  PublishSettings settings;  // every output by default
  PublishSchedule schedule;
  EXPECT_TRUE(schedule.due_at_output(settings, 0));
  EXPECT_TRUE(schedule.due_at_output(settings, 1));
  EXPECT_FALSE(schedule.due_after_step(settings, 1, 0.01));
  settings.cadence = Cadence::EverySteps;
  EXPECT_TRUE(schedule.due_at_output(settings, 0));  // frame 0 whatever the cadence
  EXPECT_FALSE(schedule.due_at_output(settings, 2));
  settings.frames = false;
  EXPECT_FALSE(schedule.due_at_output(settings, 0));
}

TEST(PublishSchedule, TheRateLimitSkipsFramesThatComeTooSoon) {
  PublishSettings settings;
  settings.cadence = Cadence::EverySteps;
  settings.every_steps = 1;
  settings.max_frame_rate = 1.0;  // one a second: a burst of steps gets one frame
  PublishSchedule schedule;
  int due = 0;
  for (long step = 1; step <= 1000; ++step) due += schedule.due_after_step(settings, step, 0.0);
  EXPECT_EQ(due, 1);
}

TEST(PublishSettings, OptionsAreCheckedAndMerged) {
  SceneSetup setup;
  setup.output.fields = {"x", "y", "p"};
  v1::PublishOptions options;
  options.set_every_steps(5);
  options.set_precision(v1::FLOAT64);
  auto settings = initial_publish_settings(setup, options);
  EXPECT_EQ(settings.cadence, Cadence::EverySteps);
  EXPECT_EQ(settings.every_steps, 5);
  EXPECT_TRUE(settings.selection.float64);
  EXPECT_EQ(settings.selection.fields, setup.output.fields);

  v1::PublishOptions update;
  update.add_fields("u");
  settings = updated_publish_settings(settings, update, 2);
  EXPECT_EQ(settings.selection.fields, std::vector<std::string>{"u"});
  EXPECT_EQ(settings.every_steps, 5);  // untouched

  v1::PublishOptions bad;
  bad.set_every_steps(0);
  EXPECT_THROW(updated_publish_settings(settings, bad, 2), PublishError);
  bad.Clear();
  bad.add_fields("velocity");
  try {
    updated_publish_settings(settings, bad, 2);
    FAIL();
  } catch (const PublishError& e) {
    EXPECT_EQ(e.field, "publish.fields");
  }
}

}  // namespace
}  // namespace smps::service
