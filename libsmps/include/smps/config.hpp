#pragma once
// Plain-C++ description of a run: what the scene asks for, with every
// numerical choice resolved to a concrete option. The library reads only
// this; the protobuf scene is converted to it by smps/scene/ (an adapter), so
// the numerics carry no protobuf or bus dependency.
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace smps {

using Vec3 = std::array<double, 3>;  // scene-level vector; 2D ignores z

enum class Method { Smps, Mps };
enum class KernelType { Rational, SphQuintic, ModifiedQuintic };
enum class GradientScheme { Mps, Symmetric };
enum class GradientFallback { Scalar, Mps };
enum class PressureReference { Minimum, Own };
enum class PpeSource { NumberDensity, MixedDivergence };
enum class SurfaceRule { DensityThreshold, DensityAndDistribution };
enum class LinearSolverKind { Cholmod, Pcg };
enum class FrameFormat { Vtu, Csv, None };
enum class Face { MinusX, PlusX, MinusY, PlusY, MinusZ, PlusZ };

const char* to_string(Method);
const char* to_string(KernelType);
const char* to_string(GradientScheme);
const char* to_string(GradientFallback);
const char* to_string(PpeSource);
const char* to_string(SurfaceRule);
const char* to_string(LinearSolverKind);

struct KernelSpec {
  KernelType type = KernelType::Rational;
  double radius = 2.1;  // support radius in units of l0
};

// Every numerical option, resolved (no "auto" left).
struct NumericsConfig {
  Method method = Method::Smps;
  KernelSpec density_kernel{KernelType::Rational, 2.1};
  KernelSpec laplacian_kernel{KernelType::Rational, 3.1};
  KernelSpec gradient_kernel{KernelType::ModifiedQuintic, 3.6};
  GradientScheme gradient = GradientScheme::Symmetric;
  GradientFallback gradient_fallback = GradientFallback::Scalar;
  double fallback_det_ratio = 0.2;
  PressureReference gradient_reference = PressureReference::Minimum;
  PpeSource ppe_source = PpeSource::NumberDensity;
  double ppe_relaxation = 0.2;
  double mixed_source_gamma = 0.01;
  double compressibility = 0.0;  // 1/Pa
  SurfaceRule surface_rule = SurfaceRule::DensityThreshold;
  double surface_beta = 0.97;
  double surface_neighbor_ratio = 0.85;
  double surface_centroid_offset = 0.2;  // l0
  bool clip_negative_pressure = true;
  bool collision = false;
  double collision_distance = 0.5;  // l0
  double collision_restitution = 0.2;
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
};

// The preset of a method: SMPS = modified quintic kernel for the gradient +
// symmetric gradient; MPS = rational kernel + standard gradient. Fields that
// a scene sets explicitly are applied on top of this by the scene adapter.
NumericsConfig method_preset(Method method);

struct Material {
  double density = 1000.0;
  double kinematic_viscosity = 1e-6;
};

struct BoxSpec {
  Vec3 min{0, 0, 0};
  Vec3 max{0, 0, 0};
};

struct BallSpec {
  Vec3 center{0, 0, 0};
  double radius = 0;
};

struct FluidRegionSpec {
  enum class Shape { Box, Ball } shape = Shape::Box;
  BoxSpec box;
  BallSpec ball;
  Vec3 velocity{0, 0, 0};                  // uniform part
  std::vector<double> velocity_gradient;   // row-major d x d, or empty
  Vec3 velocity_origin{0, 0, 0};
  double compression = 1.0;                // lattice spacing factor
};

struct WallSpec {
  std::string group = "wall";
  enum class Shape { Tank, Slab } shape = Shape::Tank;
  BoxSpec box;
  bool open_top = true;
  Face wet_face = Face::PlusY;
  int layers = 2;
  int dummy_layers = 2;
  Vec3 velocity{0, 0, 0};
};

enum class DiagnosticKind {
  DropletWidth,
  ContactWidth,
  SurgeFront,
  EllipseAxes,
  CenterPressure,
  WallForce,
  PressureProfileError
};

struct DiagnosticSpec {
  DiagnosticKind kind = DiagnosticKind::DropletWidth;
  double reference_length = 1.0;
  double reference_speed = 1.0;
  Vec3 point{0, 0, 0};
  std::string group;
  double level = 0.0;
};

struct OutputConfig {
  double end_time = 1.0;
  double output_interval = 0.01;
  FrameFormat frame_format = FrameFormat::Vtu;
  std::vector<std::string> fields;  // empty = all
  bool include_walls = true;
  std::vector<DiagnosticSpec> diagnostics;
};

// A whole scene in library terms.
struct SceneSetup {
  std::string name = "scene";
  int dimension = 2;
  double spacing = 0.0;  // l0 (m)
  Vec3 gravity{0, 0, 0};
  Material material;
  std::vector<FluidRegionSpec> fluid;
  std::vector<WallSpec> walls;
  std::optional<BoxSpec> domain;
  NumericsConfig numerics;
  OutputConfig output;
};

// Checks the relations between parameters that silently break a run
// (support radii against the skin, time-step limits, positive spacing...).
// Returns one message per problem, each naming the field; empty = valid.
std::vector<std::string> validate(const SceneSetup& setup);

}  // namespace smps
