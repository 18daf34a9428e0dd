#pragma once
// A small 2D tank of water on its initial lattice, with the pair geometry at
// those positions and the exact hydrostatic pressure rho g (H - y) on fluid
// and wall particles: the fixture of the wall, surface and source tests.
#include "smps/particles/lattice.hpp"
#include "smps/setup/scene_setup.hpp"
#include "smps/step/discretisation.hpp"

namespace smps::testing {

struct Tank {
  static constexpr double kWidth = 0.2, kDepth = 0.2, kSpacing = 0.01, kRho = 1000.0, kG = 9.81;
  SceneSetup setup;
  ParticleSet<2> ps;
  Discretisation<2> disc;

  explicit Tank(NumericsConfig numerics = method_preset(Method::Smps)) {
    setup.spacing = kSpacing;
    setup.gravity = {0.0, -kG, 0.0};
    setup.material.density = kRho;
    FluidRegionSpec water;
    water.box = {{0, 0, 0}, {kWidth, kDepth, 0}};
    setup.fluid.push_back(water);
    WallSpec tank;
    tank.box = {{0, 0, 0}, {kWidth, kDepth + 0.05, 0}};
    tank.layers = 2;
    tank.dummy_layers = 2;
    setup.walls.push_back(tank);
    setup.numerics = numerics;
    ps = build_particles<2>(setup);
    disc = Discretisation<2>(setup.numerics, kSpacing);
    disc.refresh(ps, 0);
    disc.use_positions(ps.position);
    for (std::size_t i = 0; i < ps.size(); ++i)
      ps.pressure[i] = ps.kind[i] == ParticleKind::Dummy ? 0.0 : exact_pressure(ps.position[i]);
  }
  static double exact_pressure(const Vec<2>& x) { return kRho * kG * (kDepth - x[1]); }
  Vec<2> gravity() const { return Vec<2>(0.0, -kG); }
  bool top_row(std::size_t i) const {
    return ps.kind[i] == ParticleKind::Fluid && ps.position[i][1] > kDepth - kSpacing;
  }
};

}  // namespace smps::testing
