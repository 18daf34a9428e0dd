#include "smps/operators/pressure_gradient.hpp"

#include "smps/operators/mps_gradient.hpp"
#include "smps/operators/symmetric_gradient.hpp"

namespace smps {

template <int Dim>
std::unique_ptr<PressureGradient<Dim>> make_pressure_gradient(const NumericsConfig& num, const KernelSet& kernels) {
  const PressureReference reference = num.gradient_reference;
  if (num.gradient == GradientScheme::Mps)
    return std::make_unique<MpsGradient<Dim>>(kernels.gradient, kernels.ref_gradient.n0, reference);
  SymmetricGradientOptions options;
  options.reference = reference;
  options.fallback = num.gradient_fallback;
  options.min_det_ratio = num.fallback_det_ratio;
  options.self_value = kernels.gradient.self_value();
  options.lattice_volume_density = kernels.ref_gradient.n0 + kernels.gradient.self_value();
  // The MPS fallback uses the density kernel, whose n0 normalises it.
  return std::make_unique<SymmetricGradient<Dim>>(
      kernels.gradient, options, MpsGradient<Dim>(kernels.density, kernels.ref_density.n0, reference));
}

template std::unique_ptr<PressureGradient<2>> make_pressure_gradient<2>(const NumericsConfig&, const KernelSet&);
template std::unique_ptr<PressureGradient<3>> make_pressure_gradient<3>(const NumericsConfig&, const KernelSet&);

}  // namespace smps
