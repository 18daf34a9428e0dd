#include "smps/neighbors/neighbor_list.hpp"

#include "smps/common/parallel.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace smps {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Calls f(offset vector) for each of the 3^Dim neighbouring cell offsets.
template <int Dim, class F>
void for_each_offset(F&& f) {
  Eigen::Matrix<int, Dim, 1> o;
  o.setConstant(-1);
  while (true) {
    f(o);
    int d = 0;
    while (d < Dim && o[d] == 1) o[d++] = -1;
    if (d == Dim) return;
    ++o[d];
  }
}
}  // namespace

template <int Dim>
void NeighborList<Dim>::bin(const std::vector<Vec<Dim>>& x, double cell_size) {
  const std::size_t n = x.size();
  Vec<Dim> lo = Vec<Dim>::Constant(0.0), hi = Vec<Dim>::Constant(0.0);
  if (n > 0) {
    lo = x[0];
    hi = x[0];
    for (const auto& p : x) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  // Keep the grid bounded even if a particle has flown far away (the run
  // will fail its domain check, but must not exhaust memory first).
  const double max_cells = std::max<double>(1 << 16, 8.0 * static_cast<double>(n));
  cell_size_ = cell_size;
  while (true) {
    double total = 1.0;
    for (int d = 0; d < Dim; ++d) total *= std::floor((hi[d] - lo[d]) / cell_size_) + 1.0;
    if (total <= max_cells) break;
    cell_size_ *= 2.0;
  }
  origin_ = lo;
  std::size_t total = 1;
  for (int d = 0; d < Dim; ++d) {
    cells_[d] = static_cast<int>(std::floor((hi[d] - lo[d]) / cell_size_)) + 1;
    total *= static_cast<std::size_t>(cells_[d]);
  }
  particle_cell_.resize(n);
  cell_start_.assign(total + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t c = 0;
    for (int d = Dim - 1; d >= 0; --d) {
      int k = static_cast<int>((x[i][d] - origin_[d]) / cell_size_);
      k = std::clamp(k, 0, cells_[d] - 1);
      c = c * static_cast<std::size_t>(cells_[d]) + static_cast<std::size_t>(k);
    }
    particle_cell_[i] = static_cast<std::uint32_t>(c);
    ++cell_start_[c + 1];
  }
  for (std::size_t c = 0; c < total; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_particles_.resize(n);
  cell_fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) cell_particles_[cell_fill_[particle_cell_[i]]++] = static_cast<std::uint32_t>(i);
}

template <int Dim>
void NeighborList<Dim>::build(const std::vector<Vec<Dim>>& x, const std::vector<ParticleKind>& kind,
                              double radius) {
  const auto t0 = Clock::now();
  radius_ = radius;
  ++builds_;
  bin(x, radius);
  const std::size_t n = x.size();
  const double r2 = radius * radius;
  offsets_.assign(n + 1, 0);

  // Calls on_cell(first, last) for the particles of each of the 3^Dim cells
  // around particle i's (cell_particles_[first, last)).
  auto for_each_cell = [&](std::size_t i, auto&& on_cell) {
    const std::uint32_t ci = particle_cell_[i];
    Eigen::Matrix<int, Dim, 1> cc;
    std::uint32_t rest = ci;
    for (int d = 0; d < Dim; ++d) {
      cc[d] = static_cast<int>(rest % static_cast<std::uint32_t>(cells_[d]));
      rest /= static_cast<std::uint32_t>(cells_[d]);
    }
    for_each_offset<Dim>([&](const Eigen::Matrix<int, Dim, 1>& o) {
      std::size_t c = 0;
      for (int d = Dim - 1; d >= 0; --d) {
        const int k = cc[d] + o[d];
        if (k < 0 || k >= cells_[d]) return;
        c = c * static_cast<std::size_t>(cells_[d]) + static_cast<std::size_t>(k);
      }
      on_cell(cell_start_[c], cell_start_[c + 1]);
    });
  };
  // Visits every j within the radius of particle i.
  auto visit = [&](std::size_t i, auto&& on_neighbor) {
    for_each_cell(i, [&](std::uint32_t first, std::uint32_t last) {
      for (std::uint32_t s = first; s < last; ++s) {
        const std::uint32_t j = cell_particles_[s];
        if (j == i) continue;
        if ((x[j] - x[i]).squaredNorm() < r2) on_neighbor(j);
      }
    });
  };

  if (n < kParallelMinItems) {
    // One pass, appending each row (the capacity stays from the last build):
    // at a few thousand particles the second pass over the cells that the
    // parallel build needs costs a tenth of a step. Each candidate is
    // written and the cursor moves on only if it is a neighbour: about two
    // in three candidates are not, and a branch on that guesses wrong often.
    std::size_t pos = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t row = pos;
      if (kind[i] != ParticleKind::Dummy) {
        std::size_t candidates = 0;
        for_each_cell(i, [&](std::uint32_t first, std::uint32_t last) { candidates += last - first; });
        if (indices_.size() < pos + candidates) indices_.resize(pos + candidates);
        const Vec<Dim> xi = x[i];
        for_each_cell(i, [&](std::uint32_t first, std::uint32_t last) {
          for (std::uint32_t s = first; s < last; ++s) {
            const std::uint32_t j = cell_particles_[s];
            indices_[pos] = j;
            pos += static_cast<std::size_t>(((x[j] - xi).squaredNorm() < r2) & (j != i));
          }
        });
        std::sort(indices_.begin() + static_cast<std::ptrdiff_t>(row), indices_.begin() + static_cast<std::ptrdiff_t>(pos));
      }
      offsets_[i + 1] = static_cast<std::uint32_t>(pos);
    }
    indices_.resize(pos);
  } else {
    // Row lengths first, so that the threads write their rows in place.
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (kind[i] == ParticleKind::Dummy) continue;
      std::uint32_t count = 0;
      visit(i, [&](std::uint32_t) { ++count; });
      offsets_[i + 1] = count;
    }
    for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];
    indices_.resize(offsets_[n]);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (kind[i] == ParticleKind::Dummy) continue;
      std::uint32_t k = offsets_[i];
      visit(i, [&](std::uint32_t j) { indices_[k++] = j; });
      std::sort(indices_.begin() + offsets_[i], indices_.begin() + offsets_[i + 1]);
    }
  }
  built_at_ = x;
  seconds_ += seconds_since(t0);
}

template <int Dim>
bool NeighborList<Dim>::stale(const std::vector<Vec<Dim>>& x, double skin) const {
  if (built_at_.size() != x.size()) return true;
  const double limit2 = 0.25 * skin * skin;
  bool moved = false;
  parallel_region(threads_for(x.size()), [&] {
#pragma omp for reduction(|| : moved) schedule(static)
    for (std::size_t i = 0; i < x.size(); ++i) moved = moved || (x[i] - built_at_[i]).squaredNorm() > limit2;
  });
  return moved;
}

template <int Dim>
std::vector<std::uint32_t> NeighborList<Dim>::cell_order(const std::vector<Vec<Dim>>& x,
                                                         double cell_size) const {
  const auto t0 = Clock::now();
  NeighborList<Dim> grid;
  grid.bin(x, cell_size);
  seconds_ += seconds_since(t0);
  return std::move(grid.cell_particles_);
}

template class NeighborList<2>;
template class NeighborList<3>;

}  // namespace smps
