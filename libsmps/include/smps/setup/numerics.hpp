#pragma once
// Every numerical option of a run, resolved to a concrete choice (no "auto"
// left), and the presets of the named methods. The scene adapter
// (smps/scene/) fills this from the protobuf scene; each stage of the step
// builds its strategy from it once (see smps/step/).
#include <optional>

namespace smps {

enum class Method { Smps, Mps, SmpsPlus };
enum class KernelType { Rational, SphQuintic, ModifiedQuintic };
enum class GradientScheme { Mps, Symmetric };
enum class GradientFallback { Scalar, Mps };
// What the gradients subtract from p_j: p_i_min, the minimum over i and its
// neighbours (every pair force repulsive: the paper), p_i itself (exact for
// linear fields), or the minimum inside the fluid and p_i on the free surface.
enum class PressureReference { Minimum, Own, MinimumInterior };
enum class PpeSource { NumberDensity, MixedDivergence, ErrorCompensating, MixedCorrected };
// What pressure wall and dummy particles carry: walls solved in the PPE and
// dummies left out (the standard MPS wall, dp/dn = 0 behind the wall
// layers); walls solved and dummies extrapolated hydrostatically
// (p_i + rho g . r_ij from the particle i that sees them); or both
// extrapolated, so that only the fluid is solved for (a Neumann wall).
// WALL_SOLVED_WET: walls solved while wet, and a wall the surface detector
// flags (dry, above the waterline or at the contact line) extrapolated like
// the dummies. WALL_SOLVED_GRADIENT_DUMMIES: walls solved and dummies left
// out of the PPE, dummies extrapolated in the pressure gradient only.
enum class WallPressure { Solved, SolvedHydrostaticDummies, Hydrostatic, SolvedWet, SolvedGradientDummies };
// The Dirichlet value of a free-surface particle: 0 at its centre (MPS), or
// 0 on the interface half a spacing outside it, or the normal viscous stress
// of a traction-free surface.
enum class SurfacePressure { Zero, Extrapolated, Hydrostatic, ViscousStress };
// Particle shifting after the correction: none, or Fickian shifting (Lind et
// al. 2012) with the normal component removed at the free surface (Khayyer,
// Gotoh and Shimizu 2017).
// FickianMeanFrame measures the speed in D = A l0 |u| dt from the fluid's
// mean velocity, so that a uniform motion shifts nothing.
enum class Shifting { None, Fickian, FickianMeanFrame };
// A second projection after the correction that moves the particles, not
// their velocities, back towards the lattice's number density (the
// density-invariance step of Hu and Adams 2007): the velocity can then be
// made divergence-free without the density term that it otherwise needs.
enum class PositionCorrection { None, DensityProjection };
// The velocity a wall particle carries into the viscous term: its wall's
// (no slip at the wall particles' centres, half a spacing and more behind
// the wet face), or the mirror of the fluid beside it, 2 v_w - <u_f>, so
// that the velocity vanishes on the wet face itself (Adami, Hu and Adams
// 2012, eq. 23; Morris, Fox and Zhu 1997).
enum class WallVelocity { Prescribed, NoSlipMirrored };
// The approach speed the collision model takes away: the pair's relative
// velocity (Koshizuka, Nobe and Oka 1998), or its part that the local
// linear flow does not explain.
enum class CollisionVelocity { Relative, NonAffine };
// The viscous term's Laplacian: Koshizuka and Oka's, or the same pair sum
// normalised by the particle's own second moment, which a free surface's
// missing neighbours do not halve.
enum class ViscousLaplacian { Mps, Local };
enum class SurfaceRule { DensityThreshold, DensityAndDistribution, EigenvalueScan, Distribution };
enum class LinearSolverKind { Cholmod, Pcg, AmgPcg };

const char* to_string(Method);
const char* to_string(KernelType);
const char* to_string(GradientScheme);
const char* to_string(GradientFallback);
const char* to_string(PressureReference);
const char* to_string(PpeSource);
const char* to_string(SurfaceRule);
const char* to_string(LinearSolverKind);
const char* to_string(WallPressure);
const char* to_string(SurfacePressure);
const char* to_string(Shifting);
const char* to_string(PositionCorrection);
const char* to_string(CollisionVelocity);
const char* to_string(WallVelocity);
const char* to_string(ViscousLaplacian);

struct KernelSpec {
  KernelType type = KernelType::Rational;
  double radius = 2.1;  // support radius in units of l0
  bool operator==(const KernelSpec&) const = default;
};

struct NumericsConfig {
  Method method = Method::Smps;
  KernelSpec density_kernel{KernelType::Rational, 2.1};
  KernelSpec laplacian_kernel{KernelType::Rational, 3.1};
  KernelSpec gradient_kernel{KernelType::ModifiedQuintic, 3.6};
  // The number density in the density term of the mixed and error-
  // compensating sources; unset, the density kernel's.
  std::optional<KernelSpec> source_density_kernel;
  // Where a free-surface particle lies within the source density kernel's
  // support, the density term of a fluid particle reads the density kernel's
  // number density (and n0) instead: with the SPH quintic's term there, the
  // rows under the surface of a tank at rest close up. Where the two kernels
  // coincide it changes nothing.
  bool source_density_surface_fallback = false;
  GradientScheme gradient = GradientScheme::Symmetric;
  GradientFallback gradient_fallback = GradientFallback::Scalar;
  double fallback_det_ratio = 0.2;
  PressureReference gradient_reference = PressureReference::Minimum;
  PpeSource ppe_source = PpeSource::NumberDensity;
  double ppe_relaxation = 0.2;
  double mixed_source_gamma = 0.01;
  double compressibility = 0.0;  // 1/Pa
  WallPressure wall_pressure = WallPressure::Solved;
  SurfacePressure surface_pressure = SurfacePressure::Zero;
  Shifting shifting = Shifting::None;
  double shifting_coefficient = 2.0;  // A of D = A l0 |u| dt
  double shifting_max = 0.2;          // largest shift per step, l0
  // u_i += grad u_i . dr_i after a shift (Xu, Stansby and Laurence 2009;
  // Lind et al. 2012): the particle takes the velocity of where it lands.
  bool shifting_velocity_correction = false;
  PositionCorrection position_correction = PositionCorrection::None;
  double position_correction_relaxation = 0.5;  // fraction of n* - n0 removed per step
  double position_correction_max = 0.05;        // largest move per step, l0
  WallVelocity wall_velocity = WallVelocity::Prescribed;
  ViscousLaplacian viscous_laplacian = ViscousLaplacian::Mps;
  SurfaceRule surface_rule = SurfaceRule::DensityThreshold;
  double surface_beta = 0.97;
  double surface_neighbor_ratio = 0.85;
  double surface_centroid_offset = 0.2;  // l0
  // Fluid with fewer neighbours than this fraction of the lattice's is on
  // the surface whatever the rule says (spray); 0 = off.
  double spray_neighbor_ratio = 0.0;
  // A fluid fragment (fewer than half the lattice's neighbours) with
  // n* > n0 is interior whatever the rule and the guard say
  // (surface/compressed_interior.hpp).
  bool surface_compressed_interior = false;
  bool clip_negative_pressure = true;
  bool collision = false;
  double collision_distance = 0.5;  // l0
  double collision_restitution = 0.2;
  CollisionVelocity collision_velocity = CollisionVelocity::Relative;
  double courant = 0.2;
  double viscous_number = 0.125;
  double max_dt = 1e-3;
  double min_dt = 1e-10;
  // PCG warm-started from the last pressure beat CHOLMOD at every size in
  // docs/BENCHMARKS.md (2-5x), so it is the default.
  LinearSolverKind solver = LinearSolverKind::Pcg;
  double solver_tolerance = 1e-9;
  int solver_max_iterations = 5000;
  int reorder_interval = 100;
  double neighbor_skin = 0.4;  // l0
  int threads = 0;
  bool operator==(const NumericsConfig&) const = default;
};

// The preset of a method: SMPS = modified quintic kernel for the gradient +
// symmetric gradient, exactly as the paper writes it; MPS = rational kernel +
// standard gradient (Koshizuka and Oka 1996); SMPS_PLUS = SMPS with what the
// benchmark shows it needs (docs/BENCHMARKS.md). Fields that a scene sets
// explicitly are applied on top of this by the scene adapter.
NumericsConfig method_preset(Method method);

}  // namespace smps#include <optional>

