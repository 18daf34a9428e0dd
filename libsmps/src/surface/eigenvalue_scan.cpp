#include "smps/surface/eigenvalue_scan.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
bool EigenvalueScanSurface<Dim>::scan_finds_neighbor(const SurfaceInput<Dim>& in, std::size_t i,
                                                     const Vec<Dim>& normal) const {
  const double h2 = h_ * h_;
  const double near2 = 2.0 * h2;  // (sqrt(2) h)^2
  for (std::uint32_t k = in.pairs.list().begin(i); k < in.pairs.list().end(i); ++k) {
    const Pair<Dim> p = in.pairs.at(i, k);  // p.r = x_j - x_i
    const Vec<Dim> from_t = p.r - h_ * normal;  // x_j - T
    const double d2 = p.d * p.d;
    if (d2 >= near2) {
      if (from_t.squaredNorm() < h2) return true;
    } else {
      // |n . (x_j - T)| + |t . (x_j - T)| < h: a square turned 45 degrees
      // around T; in 3D the tangential part is the distance from the axis.
      const double along = normal.dot(from_t);
      const double across = (from_t - along * normal).norm();
      if (std::abs(along) + across < h_) return true;
    }
  }
  return false;
}

template <int Dim>
std::size_t EigenvalueScanSurface<Dim>::detect(const SurfaceInput<Dim>& in, std::vector<std::uint8_t>& flag) {
  const std::size_t np = in.pairs.list().size();
  flag.assign(np, 0);
  const double coef = Dim / n0_;
  std::size_t surface = 0;
  parallel_region(threads_for(np), [&] {
#pragma omp for schedule(static) reduction(+ : surface)
    for (std::size_t i = 0; i < np; ++i) {
      if (in.kind[i] == ParticleKind::Dummy) continue;
      Mat<Dim> m = Mat<Dim>::Zero();
      Vec<Dim> centroid = Vec<Dim>::Zero();
      for (std::uint32_t k = in.pairs.list().begin(i); k < in.pairs.list().end(i); ++k) {
        Pair<Dim> p;
        if (!in.pairs.weighted(in.density, i, k, p)) continue;
        m.noalias() += (p.w / (p.d * p.d)) * p.r * p.r.transpose();
        centroid += p.w * p.r;
      }
      m *= coef;
      const double lambda = Eigen::SelfAdjointEigenSolver<Mat<Dim>>(m, Eigen::EigenvaluesOnly).eigenvalues()[0];
      bool on_surface = lambda <= kSurfaceLambda;
      if (!on_surface && lambda <= kInteriorLambda) {
        const double c = centroid.norm();
        on_surface = c > 0.0 && !scan_finds_neighbor(in, i, -centroid / c);
      }
      flag[i] = on_surface ? 1 : 0;
      surface += on_surface;
    }
  });
  return surface;
}

template class EigenvalueScanSurface<2>;
template class EigenvalueScanSurface<3>;

}  // namespace smps
