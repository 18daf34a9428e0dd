#pragma once
// Neighbour search: a uniform cell grid (cell size = list radius) and a
// Verlet neighbour list in CSR form (offsets + indices). The list is built
// with a skin beyond the largest kernel radius, so it stays valid until some
// particle has moved more than half the skin; every operator of a step (and
// of the following steps, until then) reuses it, filtering by its own
// kernel radius. Indices in each row are sorted, so PPE rows come out sorted.
#include <cstdint>
#include <vector>

#include "smps/particles/particle_set.hpp"

namespace smps {

template <int Dim>
class NeighborList {
 public:
  // Rebuilds the list for every non-dummy particle (dummies only appear as
  // neighbours). radius: list radius in metres (kernel radius + skin).
  void build(const std::vector<Vec<Dim>>& x, const std::vector<ParticleKind>& kind, double radius);
  // True once a particle has moved more than skin/2 since the last build.
  bool stale(const std::vector<Vec<Dim>>& x, double skin) const;
  // Order that sorts particles by cell (for cache locality): new[i] = old[order[i]].
  std::vector<std::uint32_t> cell_order(const std::vector<Vec<Dim>>& x, double cell_size) const;

  std::size_t size() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  std::uint32_t begin(std::size_t i) const { return offsets_[i]; }
  std::uint32_t end(std::size_t i) const { return offsets_[i + 1]; }
  const std::vector<std::uint32_t>& offsets() const { return offsets_; }
  const std::vector<std::uint32_t>& indices() const { return indices_; }
  std::size_t pairs() const { return indices_.size(); }
  double radius() const { return radius_; }
  long builds() const { return builds_; }
  // The positions of the last build.
  const std::vector<Vec<Dim>>& built_at() const { return built_at_; }
  // Builds at `x` (the positions of an earlier build) and takes over that
  // list's build count: a list restored from a checkpoint.
  void restore(const std::vector<Vec<Dim>>& x, const std::vector<ParticleKind>& kind, double radius, long builds) {
    build(x, kind, radius);
    builds_ = builds;
  }
  // Wall time spent in build() and cell_order() so far (s).
  double seconds() const { return seconds_; }

 private:
  void bin(const std::vector<Vec<Dim>>& x, double cell_size);

  // cell grid (rebuilt each build)
  Vec<Dim> origin_;
  Eigen::Matrix<int, Dim, 1> cells_;
  double cell_size_ = 0.0;
  std::vector<std::uint32_t> cell_start_, cell_particles_, particle_cell_;
  std::vector<std::uint32_t> cell_fill_;  // bin()'s cursor per cell, kept so a rebuild allocates nothing
  // CSR list
  std::vector<std::uint32_t> offsets_, indices_;
  std::vector<Vec<Dim>> built_at_;
  double radius_ = 0.0;
  long builds_ = 0;
  mutable double seconds_ = 0.0;
};

extern template class NeighborList<2>;
extern template class NeighborList<3>;

}  // namespace smps
