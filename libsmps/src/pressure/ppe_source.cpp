#include "smps/pressure/ppe_source.hpp"

#include "smps/pressure/corrected_mixed_source.hpp"
#include "smps/pressure/error_compensating_source.hpp"
#include "smps/pressure/mixed_divergence_source.hpp"
#include "smps/pressure/number_density_source.hpp"

namespace smps {

template <int Dim>
std::unique_ptr<PpeSourceTerm<Dim>> make_ppe_source(const NumericsConfig& num, const KernelSet& kernels) {
  const double n0 = kernels.ref_density.n0;
  // The density terms read the start state's number density, taken with the
  // source density kernel.
  const double density_n0 = kernels.ref_source_density.n0;
  if (num.ppe_source == PpeSource::MixedCorrected)
    return std::make_unique<CorrectedMixedSource<Dim>>(num.mixed_source_gamma, density_n0, kernels.laplacian,
                                                       kernels.ref_laplacian.n0, num.fallback_det_ratio);
  if (num.ppe_source == PpeSource::MixedDivergence)
    return std::make_unique<MixedDivergenceSource<Dim>>(num.mixed_source_gamma, n0, kernels.density, density_n0);
  if (num.ppe_source == PpeSource::ErrorCompensating)
    return std::make_unique<ErrorCompensatingSource<Dim>>(n0, kernels.density, density_n0);
  return std::make_unique<NumberDensitySource<Dim>>(num.ppe_relaxation, n0);
}

template std::unique_ptr<PpeSourceTerm<2>> make_ppe_source<2>(const NumericsConfig&, const KernelSet&);
template std::unique_ptr<PpeSourceTerm<3>> make_ppe_source<3>(const NumericsConfig&, const KernelSet&);

}  // namespace smps
