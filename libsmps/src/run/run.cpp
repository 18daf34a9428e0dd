#include "smps/run/run.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace smps {

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::Running: return "running";
    case RunStatus::Completed: return "completed";
    case RunStatus::Failed: return "failed";
    case RunStatus::Stopped: return "stopped";
  }
  return "unknown";
}

double RunSummary::seconds_per_particle_step() const {
  const double particles = static_cast<double>(fluid + wall);
  return steps > 0 && particles > 0 ? wall_seconds / (particles * static_cast<double>(steps)) : 0.0;
}

namespace {
double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

template <int Dim>
Run<Dim>::Run(Simulation<Dim>& sim) : sim_(sim) {
  diagnostics_ = std::make_unique<Diagnostics<Dim>>(sim.setup().output.diagnostics);
  const auto& ps = sim.particles();
  summary_.fluid = ps.count(ParticleKind::Fluid);
  summary_.wall = ps.count(ParticleKind::Wall);
  summary_.dummy = ps.count(ParticleKind::Dummy);
  // Frames continue from the simulation's time (a restart need not be at 0).
  const double interval = sim.setup().output.output_interval;
  next_frame_ = static_cast<long>(std::floor(sim.time() / interval + 1e-9));
}

template <int Dim>
Run<Dim>::Run(Simulation<Dim>& sim, const RunState& state) : Run(sim) {
  summary_ = state.summary;
  summary_.status = RunStatus::Running;
  summary_.reason.clear();
  next_frame_ = state.next_frame;
  resumed_ = true;
}

template <int Dim>
RunState Run<Dim>::state() const {
  RunState s;
  s.next_frame = next_frame_;
  s.summary = summary_;
  s.summary.steps = sim_.step_count();
  s.summary.sim_time = sim_.time();
  if (started_ && !finished_) s.summary.wall_seconds = now_seconds() - start_wall_;
  return s;
}

template <int Dim>
void Run<Dim>::add_observer(RunObserver<Dim>* observer) {
  observers_.push_back(observer);
}

template <int Dim>
double Run<Dim>::next_output_time() const {
  const auto& out = sim_.setup().output;
  return std::min(static_cast<double>(next_frame_) * out.output_interval, out.end_time);
}

template <int Dim>
void Run<Dim>::emit_output() {
  row_ = diagnostics_->evaluate(sim_, last_);
  OutputEvent ev;
  ev.frame = summary_.frames;
  ev.step = sim_.step_count();
  ev.time = sim_.time();
  ev.names = &diagnostics_->names();
  ev.values = &row_;
  for (auto* o : observers_) o->on_output(sim_, ev);
  ++summary_.frames;
  ++next_frame_;
}

template <int Dim>
void Run<Dim>::fail(const std::string& reason) {
  summary_.status = RunStatus::Failed;
  summary_.reason = reason;
  finish();
}

template <int Dim>
void Run<Dim>::stop(const std::string& reason) {
  if (finished_) return;
  summary_.status = RunStatus::Stopped;
  summary_.reason = reason;
  finish();
}

template <int Dim>
void Run<Dim>::finish() {
  if (finished_) return;
  finished_ = true;
  if (summary_.status == RunStatus::Running) summary_.status = RunStatus::Completed;
  summary_.steps = sim_.step_count();
  summary_.sim_time = sim_.time();
  if (started_) summary_.wall_seconds = now_seconds() - start_wall_;
  for (auto* o : observers_) o->on_finish(sim_, summary_);
}

template <int Dim>
bool Run<Dim>::advance(double stop_at) {
  if (finished_) return false;
  const auto& out = sim_.setup().output;
  if (!started_) {
    started_ = true;
    start_wall_ = now_seconds() - summary_.wall_seconds;  // a resumed run's wall time goes on
    for (auto* o : observers_) o->on_start(sim_);
    if (!resumed_) emit_output();  // frame 0: the initial state
  }
  const double end = out.end_time;
  const double tol = 1e-9 * out.output_interval;
  if (sim_.time() >= end - tol) {
    finish();
    return false;
  }
  // Land exactly on the next output by splitting what remains of the
  // interval into equal steps no longer than the stable one. Equal steps
  // matter: the number-density PPE source scales with 1/dt^2, so one short
  // step would kick the pressure field.
  const double target = next_output_time();
  const double remaining = target - sim_.time();
  const double stable = sim_.time_step_limits().chosen();
  const double pieces = std::max(1.0, std::ceil(remaining / stable - 1e-6));
  double cap = remaining / pieces;
  if (stop_at - sim_.time() < cap) cap = stop_at - sim_.time();
  if (!(cap > 0.0)) return true;  // already at stop_at
  try {
    last_ = sim_.step(cap);
  } catch (const std::exception& e) {
    fail(e.what());
    return false;
  }
  summary_.ppe_seconds += last_.seconds_ppe;
  summary_.removed = sim_.removed_count();
  for (auto* o : observers_) o->on_step(sim_, last_);
  if (finished_) return false;  // an observer stopped the run
  const HealthCheck health = sim_.check_health();
  if (!health.ok) {
    fail(health.reason);
    return false;
  }
  if (sim_.time() >= target - tol) emit_output();
  if (sim_.time() >= end - tol) {
    finish();
    return false;
  }
  return true;
}

template <int Dim>
bool Run<Dim>::advance_to(double t, const Cancel& cancel) {
  const double tol = 1e-9 * sim_.setup().output.output_interval;
  while (!finished_ && sim_.time() < t - tol && !(cancel && cancel())) advance(t);
  return !finished_;
}

template <int Dim>
bool Run<Dim>::advance_steps(long steps, const Cancel& cancel) {
  for (long i = 0; i < steps && !finished_ && !(cancel && cancel()); ++i) advance();
  return !finished_;
}

template <int Dim>
RunSummary Run<Dim>::run_to_end() {
  while (advance()) {
  }
  return summary_;
}

template class Run<2>;
template class Run<3>;

}  // namespace smps
