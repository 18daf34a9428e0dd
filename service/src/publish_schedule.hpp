#pragma once
// Decides which steps publish a frame: the cadence (outputs, every N steps,
// every T simulated seconds), then the wall-clock rate limit, which skips a
// due frame before anything is copied.
#include <chrono>

#include "publish_settings.hpp"

namespace smps::service {

class PublishSchedule {
 public:
  using Clock = std::chrono::steady_clock;

  // Frame due after a step (for EverySteps / EverySimSeconds)?
  bool due_after_step(const PublishSettings& settings, long step, double time);
  // Frame due at an output (for EveryOutput)? Frame 0, the initial state, is
  // always due.
  bool due_at_output(const PublishSettings& settings, long output_frame);
  // Restarts the simulated-time cadence from `time` (the run's start, or a
  // cadence change): the next frame falls at the first multiple after it.
  void reset(const PublishSettings& settings, double time);

 private:
  bool rate_allows(const PublishSettings& settings);

  double next_sim_time_ = 0.0;
  bool sim_time_started_ = false;
  Clock::time_point last_sent_{};
  bool sent_any_ = false;
};

}  // namespace smps::service
