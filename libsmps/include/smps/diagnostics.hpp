#pragma once
// Diagnostics: the named figures written per output interval (diagnostics.csv,
// the service's DIAG channel). The standard columns come first, then the
// scene's own (droplet width, surge front, ...).
#include <string>
#include <vector>

#include "smps/config.hpp"
#include "smps/simulation.hpp"

namespace smps {

template <int Dim>
class Diagnostics {
 public:
  Diagnostics(const std::vector<DiagnosticSpec>& specs, const ParticleSet<Dim>& initial);
  // Column names: step,time,dt,kinetic_energy,max_speed,min_pair_distance,
  // ppe_iterations,ppe_residual, then the scene's own.
  const std::vector<std::string>& names() const { return names_; }
  // One row, in the order of names().
  std::vector<double> evaluate(const Simulation<Dim>& sim, const StepReport& last) const;

 private:
  std::vector<DiagnosticSpec> specs_;
  std::vector<std::string> names_;
};

extern template class Diagnostics<2>;
extern template class Diagnostics<3>;

}  // namespace smps
