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

const char* to_string(ViscousLaplacian v) {
  switch (v) {
    case ViscousLaplacian::Mps: return "VISCOUS_LAPLACIAN_MPS";
    case ViscousLaplacian::Local: return "VISCOUS_LAPLACIAN_LOCAL";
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
    // What the benchmark and the stress suite show SMPS needs.
    //
    // The PPE source: the divergence of u* (Tanaka and Masunaga 2010's mixed
    // source, density weight 0.003), taken with the gradient corrected on the
    // particle's own neighbourhood, exact for a linear field on any
    // arrangement. The uncorrected divergence of a strained lattice grew the
    // elliptical drop's area by 18 % while its b error stayed at 2 %. The
    // density projection of Hu and Adams (2007) puts back the volume that a
    // near-divergence-free source leaves to drift, and Fickian shifting
    // (Lind et al. 2012, A = 10, the normal part removed at the surface, the
    // speed taken from the fluid's mean velocity so that a body in uniform
    // motion is not shifted) keeps the drop's rows from closing to 0.6 l0
    // along its axis of compression. With them the drop's area drift at
    // R/40 is 2.4 % (18 % before), its b error 1.1 % (2.2 %), and the
    // tank's pressure error 0.7 % (1.0 %) (docs/BENCHMARKS.md).
    n.ppe_source = PpeSource::MixedCorrected;
    n.mixed_source_gamma = 0.003;
    n.position_correction = PositionCorrection::DensityProjection;
    n.shifting = Shifting::FickianMeanFrame;
    n.shifting_coefficient = 10.0;
    // The collision model for impacts, without which every method here blows
    // up at the dam break's impact, acting from 0.9 l0 rather than its 0.5 l0
    // default: a pair of the tank at rest closing in by a tenth of the
    // spacing is the start of the contact-line pair collapse that pumps the
    // tank's kinetic energy up (docs/VALIDATION.md); stopping it there cuts
    // that energy fiftyfold.
    n.collision = true;
    n.collision_distance = 0.9;
    // The free surface by the neighbourhood's centroid alone (Khayyer, Gotoh
    // and Shao 2009's asymmetry), which a strained interior does not fail:
    // the density test put a third of the drop at p = 0. With the spray
    // guard (Tanaka and Masunaga 2010's count test), without which two
    // splash particles squeezed together in one step pass as interior and
    // are flung out (the 2D Lobovsky dam break).
    n.surface_rule = SurfaceRule::Distribution;
    n.spray_neighbor_ratio = 0.5;
    // And a fluid fragment squeezed together (fewer than half the lattice's
    // neighbours, n* > n0) kept in the pressure equation, whatever the rule
    // and the guard say: the sheet that the drop at 16 m/s ejects along the
    // plate is all fragments on the free surface, and without the collision
    // model two of them closing at p = 0 came within 0.08 l0; with it the
    // closest pair keeps 0.2 l0. No benchmark case forms such a fragment:
    // their errors are the same to every digit (docs/TECHNIQUES.md, column
    // SMPS_PLUS+compressed-interior).
    n.surface_compressed_interior = true;
    // At the walls: the mirrored wall velocity in the viscous term (Adami, Hu
    // and Adams 2012), no slip on the wet face instead of at the wall
    // particles' centres, which halves the viscous drop's width error; in
    // the pressure gradient a dummy seen from i carries p_i + rho g . r_ij,
    // without which a particle beside a wall is drawn towards it; and the
    // scalar gradient wherever the symmetric one's matrix is not close to
    // the lattice's (det ratio below 0.8, not 0.2), without which the patch
    // under tension blows up at 1.2 s.
    n.wall_velocity = WallVelocity::NoSlipMirrored;
    // The viscous Laplacian over each particle's own second moment, without
    // which the free surface of a spreading sheet feels half its viscous
    // force: the viscous drop (Re = 5) spreads 5.3 % wider than interFoam's
    // at D0/30 with the standard form, 2.8 % with this one.
    n.viscous_laplacian = ViscousLaplacian::Local;
    n.wall_pressure = WallPressure::SolvedGradientDummies;
    n.fallback_det_ratio = 0.8;
    // On the free surface the gradient's own pressure as its reference, the
    // same as the paper's minimum while p >= 0, without which a patch under
    // tension is pushed apart from its surface.
    n.gradient_reference = PressureReference::MinimumInterior;
    // The density term of the source over the SPH quintic (3 l0), smooth
    // where the rational kernel's kink at re makes a strained lattice's
    // density jump, and over the rational kernel wherever the free surface
    // cuts the quintic's support, where the quintic's term closes up the rows
    // under the surface of a tank at rest. The paper's drop against
    // interFoam at D0/40: 2.5 % (3.3 % before); the rotating patch under
    // tension keeps its kinetic energy within 5 % to 5 s (4.1 s); the tank's
    // pressure error over 20,000 steps 0.93 % on average (0.48 %), within
    // the 1 % (docs/TECHNIQUES.md, column
    // SMPS_PLUS+source-quintic+surface-fallback).
    n.source_density_kernel = KernelSpec{KernelType::SphQuintic, 3.0};
    n.source_density_surface_fallback = true;
  }
  return n;
}

}  // namespace smps
