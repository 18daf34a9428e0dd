#include "smps/surface/surface_detector.hpp"

#include "smps/surface/compressed_interior.hpp"
#include "smps/surface/density_and_distribution.hpp"
#include "smps/surface/density_threshold.hpp"
#include "smps/surface/distribution_surface.hpp"
#include "smps/surface/eigenvalue_scan.hpp"
#include "smps/surface/spray_guard.hpp"

namespace smps {

namespace {

template <int Dim>
std::unique_ptr<SurfaceDetector<Dim>> make_rule(const NumericsConfig& num, const KernelSet& kernels, double l0) {
  const DensityThresholdSurface<Dim> density(num.surface_beta, kernels.ref_density.n0);
  if (num.surface_rule == SurfaceRule::DensityThreshold)
    return std::make_unique<DensityThresholdSurface<Dim>>(density);
  if (num.surface_rule == SurfaceRule::EigenvalueScan)
    return std::make_unique<EigenvalueScanSurface<Dim>>(kernels.ref_density.n0, l0);
  DistributionCriteria c;
  c.neighbor_ratio = num.surface_neighbor_ratio;
  c.n0_neighbors = kernels.ref_density.neighbors;
  c.centroid_offset = num.surface_centroid_offset * l0;
  if (num.surface_rule == SurfaceRule::Distribution)
    return std::make_unique<DistributionSurface<Dim>>(density, kernels.ref_density.n0, c);
  return std::make_unique<DensityAndDistributionSurface<Dim>>(density, c);
}

template <int Dim>
std::unique_ptr<SurfaceDetector<Dim>> make_guarded_rule(const NumericsConfig& num, const KernelSet& kernels,
                                                        double l0) {
  std::unique_ptr<SurfaceDetector<Dim>> rule = make_rule<Dim>(num, kernels, l0);
  // DENSITY_AND_DISTRIBUTION's own count test already flags every fluid
  // particle the guard would when it counts at the guard's ratio or above:
  // the guard would only count each neighbourhood a second time.
  const bool rule_counts = num.surface_rule == SurfaceRule::DensityAndDistribution &&
                           num.surface_neighbor_ratio >= num.spray_neighbor_ratio;
  if (num.spray_neighbor_ratio <= 0.0 || rule_counts) return rule;
  return std::make_unique<SprayGuardSurface<Dim>>(std::move(rule), num.spray_neighbor_ratio,
                                                  kernels.ref_density.neighbors);
}

}  // namespace

template <int Dim>
std::unique_ptr<SurfaceDetector<Dim>> make_surface_detector(const NumericsConfig& num, const KernelSet& kernels,
                                                            double l0) {
  std::unique_ptr<SurfaceDetector<Dim>> rule = make_guarded_rule<Dim>(num, kernels, l0);
  if (!num.surface_compressed_interior) return rule;
  return std::make_unique<CompressedInteriorSurface<Dim>>(std::move(rule), kernels.ref_density.n0,
                                                     kernels.ref_density.neighbors);
}

template std::unique_ptr<SurfaceDetector<2>> make_surface_detector<2>(const NumericsConfig&, const KernelSet&, double);
template std::unique_ptr<SurfaceDetector<3>> make_surface_detector<3>(const NumericsConfig&, const KernelSet&, double);

}  // namespace smps
