#include "publish_schedule.hpp"

#include <cmath>

namespace smps::service {

bool PublishSchedule::rate_allows(const PublishSettings& settings) {
  const auto now = Clock::now();
  if (settings.max_frame_rate > 0.0 && sent_any_) {
    const std::chrono::duration<double> since = now - last_sent_;
    if (since.count() < 1.0 / settings.max_frame_rate) return false;
  }
  last_sent_ = now;
  sent_any_ = true;
  return true;
}

bool PublishSchedule::due_after_step(const PublishSettings& settings, long step, double time) {
  if (!settings.frames) return false;
  switch (settings.cadence) {
    case Cadence::EveryOutput:
      return false;
    case Cadence::EverySteps:
      return step % settings.every_steps == 0 && rate_allows(settings);
    case Cadence::EverySimSeconds: {
      if (!sim_time_started_) reset(settings, 0.0);
      // A relative tolerance keeps a step that lands on the multiple (up to
      // rounding) from slipping to the next one.
      if (time + 1e-12 * std::max(1.0, std::abs(time)) < next_sim_time_) return false;
      next_sim_time_ = (std::floor(time / settings.every_sim_seconds + 1e-9) + 1.0) * settings.every_sim_seconds;
      return rate_allows(settings);
    }
  }
  return false;
}

bool PublishSchedule::due_at_output(const PublishSettings& settings, long output_frame) {
  if (!settings.frames) return false;
  if (output_frame == 0) {
    rate_allows(settings);  // starts the rate limit's clock
    return true;
  }
  return settings.cadence == Cadence::EveryOutput && rate_allows(settings);
}

void PublishSchedule::reset(const PublishSettings& settings, double time) {
  sim_time_started_ = true;
  if (settings.cadence == Cadence::EverySimSeconds)
    next_sim_time_ = (std::floor(time / settings.every_sim_seconds + 1e-9) + 1.0) * settings.every_sim_seconds;
}

}  // namespace smps::service
