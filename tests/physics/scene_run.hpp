#pragma once
// Runs a shipped scene (with --set style overrides) in-process and keeps the
// diagnostics table, so physics tests read the same figures as a user's
// diagnostics.csv.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "smps/run/run.hpp"
#include "smps/scene/scene_loader.hpp"

namespace smps::physics {

template <int Dim = 2>
struct SceneResult {
  RunSummary summary;
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  ParticleSet<Dim> initial, final_state;

  std::vector<double> column(const std::string& name) const {
    std::size_t c = 0;
    while (c < names.size() && names[c] != name) ++c;
    std::vector<double> out;
    if (c == names.size()) return out;
    for (const auto& r : rows) out.push_back(r[c]);
    return out;
  }
};

// Observer hook for per-step checks.
template <int Dim = 2>
using StepCheck = std::function<void(const Simulation<Dim>&)>;

template <int Dim = 2>
SceneResult<Dim> run_scene(const std::string& scene, std::vector<std::string> overrides,
                           const StepCheck<Dim>& check = {}) {
  overrides.push_back("output.frame_format=NONE");
  const SceneSetup setup = load_scene_file(std::string(SMPS_SOURCE_DIR) + "/scenes/" + scene, overrides);
  Simulation<Dim> sim(setup);
  Run<Dim> run(sim);
  struct Recorder : RunObserver<Dim> {
    SceneResult<Dim>* result;
    const StepCheck<Dim>* check;
    void on_output(const Simulation<Dim>&, const OutputEvent& e) override {
      result->names = *e.names;
      result->rows.push_back(*e.values);
    }
    void on_step(const Simulation<Dim>& s, const StepReport&) override {
      if (*check) (*check)(s);
    }
  } recorder;
  SceneResult<Dim> result;
  recorder.result = &result;
  recorder.check = &check;
  result.initial = sim.particles();
  run.add_observer(&recorder);
  result.summary = run.run_to_end();
  result.final_state = sim.particles();
  return result;
}

// Mean of a diagnostics column over the outputs at t >= from.
template <int Dim>
double time_mean(const SceneResult<Dim>& r, const std::string& column, double from) {
  const auto t = r.column("time");
  const auto v = r.column(column);
  double sum = 0.0;
  int count = 0;
  for (std::size_t k = 0; k < t.size() && k < v.size(); ++k)
    if (t[k] >= from) {
      sum += v[k];
      ++count;
    }
  return count > 0 ? sum / count : 0.0;
}

// Height of the fluid's centroid along the vertical, the last axis.
template <int Dim>
double fluid_centroid_height(const ParticleSet<Dim>& ps) {
  double s = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == ParticleKind::Fluid) {
      s += ps.position[i][Dim - 1];
      ++n;
    }
  return s / static_cast<double>(n);
}

}  // namespace smps::physics
