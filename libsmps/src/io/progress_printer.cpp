#include "smps/io/progress_printer.hpp"

#include <cmath>

namespace smps {

namespace {

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const long s = std::lround(seconds);
  char text[32];
  if (s >= 3600) std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

}  // namespace

template <int Dim>
ProgressPrinter<Dim>::ProgressPrinter(ProgressOptions options) : options_(options) {}

template <int Dim>
std::string ProgressPrinter<Dim>::format_line(const StepReport& r, double end_time, double steps_per_second,
                                              double eta_seconds) {
  const double percent = end_time > 0 ? 100.0 * r.time / end_time : 0.0;
  char text[256];
  std::snprintf(text, sizeof text, "step %ld  t %.4g/%.4g s (%.0f%%)  dt %.3g s  PPE %d it  %.0f steps/s  ETA %s",
                r.step, r.time, end_time, percent, r.dt, r.ppe_iterations, steps_per_second,
                duration_text(eta_seconds).c_str());
  return text;
}

template <int Dim>
void ProgressPrinter<Dim>::on_start(const Simulation<Dim>& sim) {
  end_time_ = sim.setup().output.end_time;
  start_ = last_print_ = Clock::now();
  start_sim_time_ = sim.time();
  last_print_step_ = sim.step_count();
  printed_ = false;
}

template <int Dim>
void ProgressPrinter<Dim>::on_step(const Simulation<Dim>&, const StepReport& report) {
  last_ = report;
  const Clock::time_point now = Clock::now();
  if (std::chrono::duration<double>(now - last_print_).count() >= options_.min_interval_seconds) print(report, now);
}

template <int Dim>
void ProgressPrinter<Dim>::print(const StepReport& report, Clock::time_point now) {
  const double window = std::chrono::duration<double>(now - last_print_).count();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double steps_per_second = window > 0 ? double(report.step - last_print_step_) / window : 0.0;
  // The ETA from the average simulated-time rate, steadier than the last window's.
  const double advanced = report.time - start_sim_time_;
  const double eta = advanced > 0 ? (end_time_ - report.time) * elapsed / advanced : NAN;
  const std::string line = format_line(report, end_time_, steps_per_second, eta);
  if (options_.rewrite_line) {
    // Pad over the tail of a longer previous line.
    const std::size_t pad = last_width_ > line.size() ? last_width_ - line.size() : 0;
    std::fprintf(options_.stream, "\r%s%*s", line.c_str(), static_cast<int>(pad), "");
  } else {
    std::fprintf(options_.stream, "%s\n", line.c_str());
  }
  std::fflush(options_.stream);
  last_width_ = line.size();
  last_print_ = now;
  last_print_step_ = report.step;
  printed_ = true;
}

template <int Dim>
void ProgressPrinter<Dim>::on_finish(const Simulation<Dim>&, const RunSummary&) {
  if (last_.step > 0) print(last_, Clock::now());
  if (printed_ && options_.rewrite_line) {
    std::fputc('\n', options_.stream);
    std::fflush(options_.stream);
  }
}

template class ProgressPrinter<2>;
template class ProgressPrinter<3>;

}  // namespace smps
