// Names of the numerical options and the method presets.
#include "smps/setup/numerics.hpp"

namespace smps {

const char* to_string(Method m) {
  switch (m) {
    case Method::Smps: return "SMPS";
    case Method::Mps: return "MPS";
    case Method::SmpsPlus: return "SMPS_PLUS";
  }
  return "?";
}

const char* to_string(KernelType k) {
  switch (k) {
    case KernelType::Rational: return "RATIONAL";
    case KernelType::SphQuintic: return "SPH_QUINTIC";
    case KernelType::ModifiedQuintic: return "MODIFIED_QUINTIC";
  }
  return "?";
}

const char* to_string(GradientScheme g) {
  switch (g) {
    case GradientScheme::Mps: return "GRADIENT_MPS";
    case GradientScheme::Symmetric: return "GRADIENT_SYMMETRIC";
  }
  return "?";
}

const char* to_string(GradientFallback f) {
  switch (f) {
    case GradientFallback::Scalar: return "FALLBACK_SCALAR";
    case GradientFallback::Mps: return "FALLBACK_MPS";
  }
  return "?";
}

const char* to_string(PressureReference r) {
  switch (r) {
    case PressureReference::Minimum: return "REFERENCE_MINIMUM";
    case PressureReference::Own: return "REFERENCE_OWN";
    case PressureReference::MinimumInterior: return "REFERENCE_MINIMUM_INTERIOR";
  }
  return "?";
}

const char* to_string(PpeSource s) {
  switch (s) {
    case PpeSource::NumberDensity: return "NUMBER_DENSITY";
    case PpeSource::MixedDivergence: return "MIXED_DIVERGENCE";
    case PpeSource::ErrorCompensating: return "ERROR_COMPENSATING";
    case PpeSource::MixedCorrected: return "MIXED_CORRECTED";
  }
  return "?";
}

const char* to_string(SurfaceRule r) {
  switch (r) {
    case SurfaceRule::DensityThreshold: return "DENSITY_THRESHOLD";
    case SurfaceRule::DensityAndDistribution: return "DENSITY_AND_DISTRIBUTION";
    case SurfaceRule::EigenvalueScan: return "EIGENVALUE_SCAN";
    case SurfaceRule::Distribution: return "DISTRIBUTION";
  }
  return "?";
}

const char* to_string(LinearSolverKind s) {
  switch (s) {
    case LinearSolverKind::Cholmod: return "CHOLMOD";
    case LinearSolverKind::Pcg: return "PCG";
    case LinearSolverKind::AmgPcg: return "AMG_PCG";
  }
  return "?";
}

const char* to_string(WallPressure w) {
  switch (w) {
    case WallPressure::Solved: return "WALL_SOLVED";
    case WallPressure::SolvedHydrostaticDummies: return "WALL_SOLVED_HYDROSTATIC_DUMMIES";
    case WallPressure::Hydrostatic: return "WALL_HYDROSTATIC";
    case WallPressure::SolvedWet: return "WALL_SOLVED_WET";
    case WallPressure::SolvedGradientDummies: return "WALL_SOLVED_GRADIENT_DUMMIES";
  }
  return "?";
}

const char* to_string(SurfacePressure s) {
  switch (s) {
    case SurfacePressure::Zero: return "SURFACE_ZERO";
    case SurfacePressure::Extrapolated: return "SURFACE_EXTRAPOLATED";
    case SurfacePressure::Hydrostatic: return "SURFACE_HYDROSTATIC";
    case SurfacePressure::ViscousStress: return "SURFACE_VISCOUS_STRESS";
  }
  return "?";
}

const char* to_string(Shifting s) {
  switch (s) {
    case Shifting::None: return "SHIFTING_NONE";
    case Shifting::Fickian: return "SHIFTING_FICKIAN";
    case Shifting::FickianMeanFrame: return "SHIFTING_FICKIAN_MEAN_FRAME";
  }
  return "?";
}

const char* to_string(PositionCorrection c) {
  switch (c) {
    case PositionCorrection::None: return "POSITION_CORRECTION_NONE";
    case PositionCorrection::DensityProjection: return "DENSITY_PROJECTION";
  }
  return "?";
}

const char* to_string(CollisionVelocity v) {
  switch (v) {
    case CollisionVelocity::Relative: return "COLLISION_RELATIVE";
    case CollisionVelocity::NonAffine: return "COLLISION_NON_AFFINE";
  }
  return "?";
}

const char* to_string(WallVelocity v) {
  switch (v) {
    case WallVelocity::Prescribed: return "WALL_VELOCITY_PRESCRIBED";
    case WallVelocity::NoSlipMirrored: return "WALL_VELOCITY_MIRRORED";
  }
  return "?";
}

NumericsConfig method_preset(Method method) {
  NumericsConfig n;
  n.method = method;
  n.density_kernel = {KernelType::Rational, 2.1};
  n.laplacian_kernel = {KernelType::Rational, 3.1};
  switch (method) {
    case Method::Mps:
      n.gradient_kernel = {KernelType::Rational, 2.1};
      n.gradient = GradientScheme::Mps;
      break;
    case Method::Smps:
    case Method::SmpsPlus:
      // h = 1.2 l0, support 3h: wide enough that L_i stays invertible on the
      // free surface of a regular lattice.
      n.gradient_kernel = {KernelType::ModifiedQuintic, 3.6};
      n.gradient = GradientScheme::Symmetric;
      n.gradient_fallback = GradientFallback::Scalar;
      break;
  }
  if (method == Method::SmpsPlus) {
    // What the benchmark and the stress suite show SMPS needs: the mixed
    // source (Tanaka and Masunaga 2010), whose small density term keeps the
    // volume while the divergence keeps the pressure smooth (it halves the
    // impact-pressure noise of the dam break and the tank's energy), and
    // the collision model for impacts, without which every method here
    // blows up at the dam break's impact; and the spray guard, without which
    // two splash particles squeezed together in one step pass the density
    // test as interior and are flung out (the 2D Lobovsky dam break); and
    // the mirrored wall velocity in the viscous term (Adami, Hu and Adams
    // 2012), which puts no slip on the wet face instead of at the wall
    // particles' centres: it halves the viscous drop's width error against
    // interFoam and leaves the inviscid cases as they were; and on the free
    // surface the gradient's own pressure as its reference, the same as the
    // paper's minimum while p >= 0, without which a patch under tension is
    // pushed apart from its surface.
    //
    // The collision model acts from 0.9 l0 rather than its 0.5 l0 default:
    // a pair of the tank at rest closing in on each other by a tenth of the
    // spacing is the start of the contact-line pair collapse that pumps the
    // tank's kinetic energy up (docs/VALIDATION.md), and stopping it there
    // cuts that energy fiftyfold, halves the elliptical drop's error and
    // keeps the patch under tension whole three times as long
    // (docs/TECHNIQUES.md, column SMPS_PLUS+collision-0.9).
    n.ppe_source = PpeSource::MixedDivergence;
    n.mixed_source_gamma = 0.05;
    n.collision = true;
    n.collision_distance = 0.9;
    // And the centroid test beside the density test on the free surface
    // (Tanaka and Masunaga 2010's count, Khayyer, Gotoh and Shao 2009's
    // asymmetry): particles that reach the tank's surface row from its
    // contact lines crowd it at 0.7 l0 until its n* passes beta n0, and the
    // density test alone then takes them for interior and solves a pressure
    // there (2.8 % RMS error at 5.8 s of the H/40 tank, 1.4 % with it).
    n.surface_rule = SurfaceRule::DensityAndDistribution;
    n.surface_neighbor_ratio = 0.5;
    n.spray_neighbor_ratio = 0.5;
    n.wall_velocity = WallVelocity::NoSlipMirrored;
    n.gradient_reference = PressureReference::MinimumInterior;
  }
  return n;
}

}  // namespace smps
