#pragma once
// Run<Dim>: drives a Simulation to the scene's end time, landing exactly on
// every multiple of the output interval, and tells observers what happened.
// The run never knows who listens: file writers, a progress line and the bus
// are all observers.
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "smps/run/diagnostics.hpp"
#include "smps/step/simulation.hpp"

namespace smps {

enum class RunStatus { Running, Completed, Failed, Stopped };
const char* to_string(RunStatus);

struct OutputEvent {
  long frame = 0;  // 0 = the initial state
  long step = 0;
  double time = 0.0;
  const std::vector<std::string>* names = nullptr;  // diagnostics columns
  const std::vector<double>* values = nullptr;      // diagnostics row
};

struct RunSummary {
  RunStatus status = RunStatus::Running;
  std::string reason;
  long steps = 0;
  double sim_time = 0.0;
  double wall_seconds = 0.0;
  double ppe_seconds = 0.0;
  std::size_t fluid = 0, wall = 0, dummy = 0;
  std::size_t removed = 0;  // fluid particles that left the domain
  long frames = 0;
  // Wall time per (particle x step), counting fluid and wall particles.
  double seconds_per_particle_step() const;
};

// Run's own state between steps, for a checkpoint: the next output and the
// summary so far (its status is Running).
struct RunState {
  long next_frame = 0;
  RunSummary summary;
};

template <int Dim>
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_start(const Simulation<Dim>&) {}
  virtual void on_step(const Simulation<Dim>&, const StepReport&) {}
  virtual void on_output(const Simulation<Dim>&, const OutputEvent&) {}
  virtual void on_finish(const Simulation<Dim>&, const RunSummary&) {}
};

template <int Dim>
class Run {
 public:
  explicit Run(Simulation<Dim>& sim);
  // Continues a run from a checkpoint (the simulation continued from the
  // same checkpoint): observers get on_start, but no frame 0; outputs,
  // frame numbers and the summary's counters and timings go on from
  // `state`.
  Run(Simulation<Dim>& sim, const RunState& state);
  void add_observer(RunObserver<Dim>* observer);  // not owned

  // Runs to output.end_time (or until stop() / failure). Returns the summary.
  RunSummary run_to_end();
  // Advances one step, emitting outputs that fall due. Returns false once the
  // run is over (completed, failed, or stopped). Lets a caller (the service)
  // interleave commands between steps. The step is also shortened so as not
  // to pass stop_at (lockstep "advance to time t").
  bool advance(double stop_at = std::numeric_limits<double>::infinity());
  // Asked between steps; true ends a long advance early (a shutdown, a
  // command that must not wait).
  using Cancel = std::function<bool()>;
  // Advances until simulated time reaches t exactly (or end_time), or until
  // `cancel` says so. Returns false once the run is over.
  bool advance_to(double t, const Cancel& cancel = {});
  // Advances by `steps` steps, or until `cancel` says so. Returns false once
  // the run is over.
  bool advance_steps(long steps, const Cancel& cancel = {});
  void stop(const std::string& reason = "stopped");
  void finish();  // emits on_finish once; called by run_to_end and on failure

  const RunSummary& summary() const { return summary_; }
  const Diagnostics<Dim>& diagnostics() const { return *diagnostics_; }
  double next_output_time() const;
  // For a checkpoint, between steps.
  RunState state() const;

 private:
  void emit_output();
  void fail(const std::string& reason);

  Simulation<Dim>& sim_;
  std::vector<RunObserver<Dim>*> observers_;
  std::unique_ptr<Diagnostics<Dim>> diagnostics_;
  RunSummary summary_;
  StepReport last_;
  long next_frame_ = 0;
  bool started_ = false;
  bool resumed_ = false;  // continued from a checkpoint: frame 0 is not emitted again
  bool finished_ = false;
  double start_wall_ = 0.0;
  std::vector<double> row_;
};

extern template class Run<2>;
extern template class Run<3>;

}  // namespace smps
