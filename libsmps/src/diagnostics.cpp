#include "smps/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace smps {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();


// Extent of the fluid along axis d, optionally only below a height and
// only over particles whose number density is at least min_density.
template <int Dim>
double fluid_extent(const ParticleSet<Dim>& ps, int d, double below = kInf, double min_density = -kInf) {
  double lo = kInf, hi = -kInf;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != ParticleKind::Fluid || ps.position[i][Dim - 1] >= below) continue;
    if (ps.number_density[i] < min_density) continue;
    lo = std::min(lo, ps.position[i][d]);
    hi = std::max(hi, ps.position[i][d]);
  }
  return hi >= lo ? hi - lo : 0.0;
}

// Top of a wall group's particles plus half a spacing: its wetted face.
template <int Dim>
double wall_top(const ParticleSet<Dim>& ps, const std::string& group, double l0) {
  const int g = group.empty() ? -1 : ps.group_index(group);
  double top = -kInf;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == ParticleKind::Wall && (g < 0 || ps.wall_group[i] == g))
      top = std::max(top, ps.position[i][Dim - 1]);
  return top + 0.5 * l0;
}
}  // namespace

template <int Dim>
Diagnostics<Dim>::Diagnostics(const std::vector<DiagnosticSpec>& specs, const ParticleSet<Dim>&) : specs_(specs) {
  names_ = {"step",           "time",          "dt",           "kinetic_energy", "max_speed",
            "min_pair_distance", "ppe_iterations", "ppe_residual", "surface_particles", "gradient_fallbacks"};
  for (const auto& s : specs_) {
    switch (s.kind) {
      case DiagnosticKind::DropletWidth:
        names_.insert(names_.end(), {"t_star", "D_over_D0"});
        break;
      case DiagnosticKind::ContactWidth:
        names_.push_back("contact_over_D0");
        break;
      case DiagnosticKind::SurgeFront:
        names_.insert(names_.end(), {"T_front", "front_over_L"});
        break;
      case DiagnosticKind::EllipseAxes:
        names_.insert(names_.end(), {"semi_axis_x", "semi_axis_y"});
        break;
      case DiagnosticKind::CenterPressure:
        names_.push_back("center_pressure");
        break;
      case DiagnosticKind::WallForce:
        names_.push_back(s.group + "_fx");
        names_.push_back(s.group + "_fy");
        if (Dim == 3) names_.push_back(s.group + "_fz");
        break;
      case DiagnosticKind::PressureProfileError:
        names_.insert(names_.end(), {"pressure_rms_error", "pressure_max_error"});
        break;
    }
  }
}

template <int Dim>
std::vector<double> Diagnostics<Dim>::evaluate(const Simulation<Dim>& sim, const StepReport& last) const {
  const ParticleSet<Dim>& ps = sim.particles();
  const double l0 = sim.spacing();
  std::vector<double> row = {static_cast<double>(sim.step_count()),
                             sim.time(),
                             last.dt,
                             sim.kinetic_energy(),
                             last.max_speed,
                             sim.min_pair_distance(),
                             static_cast<double>(last.ppe_iterations),
                             last.ppe_residual,
                             static_cast<double>(last.surface_particles),
                             static_cast<double>(last.gradient_fallbacks)};
  row.reserve(names_.size());
  const double t = sim.time();
  const double spray = 0.5 * sim.reference_density();
  for (const auto& s : specs_) {
    switch (s.kind) {
      case DiagnosticKind::DropletWidth:
        // Particle centres span D - l0: each particle stands for a cell l0
        // wide. Detached spray (a particle with less than half the number
        // density of a lattice site: alone in the air or alone on the wall)
        // is not part of the drop; a one-particle sheet on the wall is.
        row.push_back(t * s.reference_speed / s.reference_length);
        row.push_back((fluid_extent(ps, 0, kInf, spray) + l0) / s.reference_length);
        break;
      case DiagnosticKind::ContactWidth: {
        const double below = wall_top(ps, s.group, l0) + 1.5 * l0;
        const double e = fluid_extent(ps, 0, below, spray);
        row.push_back(e > 0.0 ? (e + l0) / s.reference_length : 0.0);
        break;
      }
      case DiagnosticKind::SurgeFront: {
        double front = -kInf;
        for (std::size_t i = 0; i < ps.size(); ++i)
          if (ps.kind[i] == ParticleKind::Fluid) front = std::max(front, ps.position[i][0]);
        const Vec3& g = sim.setup().gravity;
        const double gn = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
        row.push_back(t * std::sqrt(2.0 * gn / s.reference_length));
        row.push_back((front + 0.5 * l0 - s.point[0]) / s.reference_length);
        break;
      }
      case DiagnosticKind::EllipseAxes:
        row.push_back(0.5 * (fluid_extent(ps, 0) + l0));
        row.push_back(0.5 * (fluid_extent(ps, 1) + l0));
        break;
      case DiagnosticKind::CenterPressure: {
        const Vec<Dim> c = to_vec<Dim>(s.point);
        double best = kInf, p = 0.0;
        for (std::size_t i = 0; i < ps.size(); ++i) {
          if (ps.kind[i] != ParticleKind::Fluid) continue;
          const double d2 = (ps.position[i] - c).squaredNorm();
          if (d2 < best) {
            best = d2;
            p = ps.pressure[i];
          }
        }
        row.push_back(p);
        break;
      }
      case DiagnosticKind::WallForce: {
        const int g = ps.group_index(s.group);
        const auto forces = sim.wall_forces();
        for (int d = 0; d < Dim; ++d)
          row.push_back(g >= 0 && static_cast<std::size_t>(g) < forces.size() ? forces[static_cast<std::size_t>(g)][d]
                                                                              : 0.0);
        break;
      }
      case DiagnosticKind::PressureProfileError: {
        const Vec3& gv = sim.setup().gravity;
        const double g = std::abs(gv[static_cast<std::size_t>(Dim - 1)]);
        const double rho = sim.setup().material.density;
        const double scale = rho * g * s.level;
        double sum2 = 0.0, worst = 0.0;
        std::size_t count = 0;
        for (std::size_t i = 0; i < ps.size(); ++i) {
          if (ps.kind[i] != ParticleKind::Fluid) continue;
          const double exact = rho * g * (s.level - ps.position[i][Dim - 1]);
          const double e = std::abs(ps.pressure[i] - exact) / scale;
          sum2 += e * e;
          worst = std::max(worst, e);
          ++count;
        }
        row.push_back(count ? std::sqrt(sum2 / static_cast<double>(count)) : 0.0);
        row.push_back(worst);
        break;
      }
    }
  }
  return row;
}

template class Diagnostics<2>;
template class Diagnostics<3>;

}  // namespace smps
