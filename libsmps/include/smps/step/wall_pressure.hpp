#pragma once
// How the pressure stages see wall and dummy particles (numerics.wall_pressure):
//   WALL_SOLVED                      walls are PPE unknowns, dummies carry no
//                                    pressure (Koshizuka and Oka 1996);
//   WALL_SOLVED_HYDROSTATIC_DUMMIES  walls solved, and a dummy j seen from i
//                                    carries p_i + G . r_ij;
//   WALL_HYDROSTATIC                 walls and dummies both carry
//                                    p_i + G . r_ij: a Neumann wall, and
//                                    only the fluid is solved for;
//   WALL_SOLVED_GRADIENT_DUMMIES     as WALL_SOLVED in the PPE, and a dummy
//                                    carries p_i + G . r_ij in the pressure
//                                    gradient only;
// G = rho g (fixed walls, or walls at constant velocity: a wall's own
// acceleration is not included). The extrapolated particles appear to the
// PPE and the gradient as dummies with an extrapolation gradient.
#include <vector>

#include "smps/step/discretisation.hpp"

namespace smps {

template <int Dim>
class WallPressureModel {
 public:
  WallPressureModel() = default;
  WallPressureModel(const NumericsConfig& numerics, double density, const Vec<Dim>& gravity);

  // The kinds as the pressure sees them (walls appear as dummies under
  // WALL_HYDROSTATIC). Valid until the next call.
  const std::vector<ParticleKind>& pressure_kinds(const ParticleSet<Dim>& particles);
  // G for the extrapolated particles as the PPE sees them, or null when
  // dummies carry no pressure there.
  const Vec<Dim>* extrapolation_gradient() const {
    return mode_ == WallPressure::Solved || mode_ == WallPressure::SolvedGradientDummies ? nullptr : &gradient_;
  }
  // The same as the pressure gradient sees them: also under
  // WALL_SOLVED_GRADIENT_DUMMIES, where only the gradient extrapolates.
  const Vec<Dim>* gradient_extrapolation() const { return mode_ == WallPressure::Solved ? nullptr : &gradient_; }
  // Under WALL_HYDROSTATIC, gives each wall particle the pressure the fluid
  // around it extrapolates to (a Shepard average of p_f + G . (x_w - x_f)
  // over its fluid neighbours, after Adami, Hu and Adams 2012), so that
  // frames and wall forces see a wall pressure. Otherwise does nothing.
  void fill_wall_pressure(ParticleSet<Dim>& particles, const Discretisation<Dim>& disc) const;

 private:
  WallPressure mode_ = WallPressure::Solved;
  Vec<Dim> gradient_ = Vec<Dim>::Zero();
  std::vector<ParticleKind> kinds_;  // work array, reused
};

extern template class WallPressureModel<2>;
extern template class WallPressureModel<3>;

}  // namespace smps
