#pragma once
// A square block of fluid particles, optionally jittered, with its neighbour
// list and pair geometry: the fixture of the operator tests.
#include <random>

#include "smps/neighbors/pair_geometry.hpp"
#include "smps/operators/lattice_reference.hpp"
#include "smps/particles/particle_set.hpp"

namespace smps::testing {

struct Block {
  ParticleSet<2> ps;
  NeighborList<2> list;
  Kernel density{KernelType::Rational, 2.1, 2};
  Kernel gradient{KernelType::ModifiedQuintic, 3.6, 2};
  Kernel laplacian{KernelType::Rational, 3.1, 2};
  std::vector<std::uint8_t> all;

  // n x n fluid particles, spacing 1, each displaced by up to `jitter` per axis.
  Block(int n, double jitter, unsigned seed = 7) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) ps.add(Vec<2>(i + u(rng), j + u(rng)), Vec<2>::Zero(), ParticleKind::Fluid);
    list.build(ps.position, ps.kind, 3.6 + 0.1);
    all.assign(ps.size(), 1);
  }
  PairGeometry<2> pairs() const { return {list, ps.position}; }
  bool interior(std::size_t i, int n, double margin) const {
    const auto& x = ps.position[i];
    return x[0] > margin && x[1] > margin && x[0] < n - 1 - margin && x[1] < n - 1 - margin;
  }
};

inline std::vector<double> linear_field(const ParticleSet<2>& ps, const Vec<2>& g, double p0) {
  std::vector<double> p(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) p[i] = p0 + g.dot(ps.position[i]);
  return p;
}

}  // namespace smps::testing

