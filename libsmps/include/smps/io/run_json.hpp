#pragma once
// run.json: how a run ended and what it cost, for scripts and benchmarks.
// Keys: status (running|completed|failed|stopped), reason, scene, method,
// steps, sim_time, wall_seconds, ppe_seconds, seconds_per_particle_step,
// frames, particles {fluid, wall, dummy, removed} (fluid as built; removed:
// fluid taken out because it left the domain).
// Written by RunJsonObserver, also stage_seconds {neighbors, operators,
// ppe_assembly, ppe_solve, output}, where the wall time went (output: the
// wall time outside the steps: frames, diagnostics, observers), and
// ppe_setups, the steps in which the PPE solver rebuilt its analysis or
// hierarchy, and settled_step_seconds {total, neighbors, operators,
// ppe_assembly, ppe_solve, ppe_iterations}: medians over the second half of
// the steps (a run's cost once the start-up has passed, without the rare
// steps that rebuild a list or a hierarchy).
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "smps/run/run.hpp"

namespace smps {

struct RunRecord {
  std::string status = "running";
  std::string reason;
  std::string scene;
  std::string method;
  long steps = 0;
  double sim_time = 0.0;
  double wall_seconds = 0.0;
  double ppe_seconds = 0.0;
  double seconds_per_particle_step = 0.0;
  long frames = 0;
  // Sums of the steps' StepReport timings; absent (has_stages false)
  // without the observer that adds them up.
  bool has_stages = false;
  double neighbors_seconds = 0.0, operators_seconds = 0.0, ppe_assembly_seconds = 0.0, ppe_solve_seconds = 0.0;
  double output_seconds = 0.0;
  long ppe_setups = 0;
  // Medians over the second half of the steps: total, neighbors, operators,
  // ppe_assembly, ppe_solve (s), ppe_iterations.
  std::array<double, 6> settled{};
  std::size_t fluid = 0, wall = 0, dummy = 0, removed = 0;
};

// "completed", "failed", ... as run.json spells them.
const char* run_status_name(RunStatus status);

// The record of a finished (or failed, or stopped) run.
RunRecord make_run_record(const SceneSetup& setup, const RunSummary& summary);

// Writes `file` through a temporary and a rename; throws std::runtime_error.
void write_run_json(const std::filesystem::path& file, const RunRecord& record);

// The JSON text itself.
std::string to_json(const RunRecord& record);

// What RunJsonObserver adds up over the steps (a checkpoint carries it, so
// that a resumed run's run.json covers the whole run).
struct RunTimings {
  double neighbors_seconds = 0.0, operators_seconds = 0.0, ppe_assembly_seconds = 0.0, ppe_solve_seconds = 0.0;
  double step_seconds = 0.0;  // the steps' own wall time
  long ppe_setups = 0;
  std::vector<std::array<double, 6>> steps;  // each step's timings, as in RunRecord::settled
};

// Observer: writes run.json with status "running" at the start (so that a
// crash leaves a trace) and the final record at the finish.
template <int Dim>
class RunJsonObserver : public RunObserver<Dim> {
 public:
  explicit RunJsonObserver(std::filesystem::path file, RunTimings so_far = {})
      : file_(std::move(file)), timings_(std::move(so_far)) {}
  void on_start(const Simulation<Dim>& sim) override;
  void on_step(const Simulation<Dim>& sim, const StepReport& report) override;
  void on_finish(const Simulation<Dim>& sim, const RunSummary& summary) override;
  const RunTimings& timings() const { return timings_; }

 private:
  std::filesystem::path file_;
  RunTimings timings_;
};

extern template class RunJsonObserver<2>;
extern template class RunJsonObserver<3>;

}  // namespace smps
