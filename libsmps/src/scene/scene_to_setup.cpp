// smps.v1.Scene -> SceneSetup. The method's preset comes first; a field the
// scene sets explicitly (has_*) overrides it, and *_AUTO keeps the preset,
// so that "method: MPS" alone gives the whole standard method.
#include <algorithm>
#include <filesystem>

#include "smps/scene/scene_loader.hpp"
#include "smps/setup/validate.hpp"

namespace smps {
namespace {

Vec3 to_vec(const v1::Vector& v) { return {v.x(), v.y(), v.z()}; }

BoxSpec to_box(const v1::Box& b) { return {to_vec(b.min()), to_vec(b.max())}; }

KernelType to_kernel(v1::KernelType k) {
  switch (k) {
    case v1::SPH_QUINTIC: return KernelType::SphQuintic;
    case v1::MODIFIED_QUINTIC: return KernelType::ModifiedQuintic;
    default: return KernelType::Rational;
  }
}

Face to_face(v1::Face f) {
  switch (f) {
    case v1::MINUS_X: return Face::MinusX;
    case v1::PLUS_X: return Face::PlusX;
    case v1::MINUS_Y: return Face::MinusY;
    case v1::PLUS_Y: return Face::PlusY;
    case v1::MINUS_Z: return Face::MinusZ;
    case v1::PLUS_Z: return Face::PlusZ;
  }
  return Face::PlusY;
}

FrameFormat to_frame_format(v1::FrameFormat f) {
  switch (f) {
    case v1::CSV: return FrameFormat::Csv;
    case v1::NONE: return FrameFormat::None;
    default: return FrameFormat::Vtu;
  }
}

DiagnosticKind to_diagnostic(v1::DiagnosticKind k) {
  switch (k) {
    case v1::DROPLET_WIDTH: return DiagnosticKind::DropletWidth;
    case v1::CONTACT_WIDTH: return DiagnosticKind::ContactWidth;
    case v1::SURGE_FRONT: return DiagnosticKind::SurgeFront;
    case v1::ELLIPSE_AXES: return DiagnosticKind::EllipseAxes;
    case v1::CENTER_PRESSURE: return DiagnosticKind::CenterPressure;
    case v1::WALL_FORCE: return DiagnosticKind::WallForce;
    case v1::PRESSURE_PROFILE_ERROR: return DiagnosticKind::PressureProfileError;
    case v1::PRESSURE_PROBE: return DiagnosticKind::PressureProbe;
  }
  return DiagnosticKind::DropletWidth;
}

void apply_kernel(const v1::KernelChoice& choice, KernelSpec& kernel) {
  if (choice.type() != v1::KERNEL_AUTO) kernel.type = to_kernel(choice.type());
  if (choice.has_radius()) kernel.radius = choice.radius();
}

NumericsConfig to_numerics(const v1::Numerics& n) {
  const Method method = n.method() == v1::MPS ? Method::Mps : n.method() == v1::SMPS_PLUS ? Method::SmpsPlus : Method::Smps;
  NumericsConfig c = method_preset(method);
  if (n.has_density_kernel()) apply_kernel(n.density_kernel(), c.density_kernel);
  if (n.has_laplacian_kernel()) apply_kernel(n.laplacian_kernel(), c.laplacian_kernel);
  if (n.has_gradient_kernel()) apply_kernel(n.gradient_kernel(), c.gradient_kernel);
  if (n.has_source_density_kernel()) {
    KernelSpec k = c.source_density_kernel.value_or(c.density_kernel);
    apply_kernel(n.source_density_kernel(), k);
    c.source_density_kernel = k;
  }
  if (n.gradient() == v1::GRADIENT_MPS) c.gradient = GradientScheme::Mps;
  if (n.gradient() == v1::GRADIENT_SYMMETRIC) c.gradient = GradientScheme::Symmetric;
  if (n.gradient_fallback() == v1::FALLBACK_SCALAR) c.gradient_fallback = GradientFallback::Scalar;
  if (n.gradient_fallback() == v1::FALLBACK_MPS) c.gradient_fallback = GradientFallback::Mps;
  if (n.gradient_reference() == v1::REFERENCE_MINIMUM) c.gradient_reference = PressureReference::Minimum;
  if (n.gradient_reference() == v1::REFERENCE_OWN) c.gradient_reference = PressureReference::Own;
  if (n.gradient_reference() == v1::REFERENCE_MINIMUM_INTERIOR) c.gradient_reference = PressureReference::MinimumInterior;
  if (n.ppe_source() == v1::NUMBER_DENSITY) c.ppe_source = PpeSource::NumberDensity;
  if (n.ppe_source() == v1::MIXED_DIVERGENCE) c.ppe_source = PpeSource::MixedDivergence;
  if (n.ppe_source() == v1::ERROR_COMPENSATING) c.ppe_source = PpeSource::ErrorCompensating;
  if (n.ppe_source() == v1::MIXED_CORRECTED) c.ppe_source = PpeSource::MixedCorrected;
  if (n.wall_pressure() == v1::WALL_SOLVED) c.wall_pressure = WallPressure::Solved;
  if (n.wall_pressure() == v1::WALL_SOLVED_HYDROSTATIC_DUMMIES)
    c.wall_pressure = WallPressure::SolvedHydrostaticDummies;
  if (n.wall_pressure() == v1::WALL_HYDROSTATIC) c.wall_pressure = WallPressure::Hydrostatic;
  if (n.wall_pressure() == v1::WALL_SOLVED_WET) c.wall_pressure = WallPressure::SolvedWet;
  if (n.wall_pressure() == v1::WALL_SOLVED_GRADIENT_DUMMIES) c.wall_pressure = WallPressure::SolvedGradientDummies;
  if (n.surface_pressure() == v1::SURFACE_ZERO) c.surface_pressure = SurfacePressure::Zero;
  if (n.surface_pressure() == v1::SURFACE_EXTRAPOLATED) c.surface_pressure = SurfacePressure::Extrapolated;
  if (n.surface_pressure() == v1::SURFACE_HYDROSTATIC) c.surface_pressure = SurfacePressure::Hydrostatic;
  if (n.surface_pressure() == v1::SURFACE_VISCOUS_STRESS) c.surface_pressure = SurfacePressure::ViscousStress;
  if (n.shifting() == v1::SHIFTING_NONE) c.shifting = Shifting::None;
  if (n.shifting() == v1::SHIFTING_FICKIAN) c.shifting = Shifting::Fickian;
  if (n.shifting() == v1::SHIFTING_FICKIAN_MEAN_FRAME) c.shifting = Shifting::FickianMeanFrame;
  if (n.has_shifting_coefficient()) c.shifting_coefficient = n.shifting_coefficient();
  if (n.has_shifting_max()) c.shifting_max = n.shifting_max();
  if (n.has_shifting_velocity_correction()) c.shifting_velocity_correction = n.shifting_velocity_correction();
  if (n.has_source_density_surface_fallback())
    c.source_density_surface_fallback = n.source_density_surface_fallback();
  if (n.position_correction() == v1::POSITION_CORRECTION_NONE) c.position_correction = PositionCorrection::None;
  if (n.position_correction() == v1::DENSITY_PROJECTION) c.position_correction = PositionCorrection::DensityProjection;
  if (n.has_position_correction_relaxation()) c.position_correction_relaxation = n.position_correction_relaxation();
  if (n.has_position_correction_max()) c.position_correction_max = n.position_correction_max();
  if (n.wall_velocity() == v1::WALL_VELOCITY_PRESCRIBED) c.wall_velocity = WallVelocity::Prescribed;
  if (n.wall_velocity() == v1::WALL_VELOCITY_MIRRORED) c.wall_velocity = WallVelocity::NoSlipMirrored;
  if (n.viscous_laplacian() == v1::VISCOUS_LAPLACIAN_MPS) c.viscous_laplacian = ViscousLaplacian::Mps;
  if (n.viscous_laplacian() == v1::VISCOUS_LAPLACIAN_LOCAL) c.viscous_laplacian = ViscousLaplacian::Local;
  if (n.collision_velocity() == v1::COLLISION_RELATIVE) c.collision_velocity = CollisionVelocity::Relative;
  if (n.collision_velocity() == v1::COLLISION_NON_AFFINE) c.collision_velocity = CollisionVelocity::NonAffine;
  if (n.surface_rule() == v1::DENSITY_THRESHOLD) c.surface_rule = SurfaceRule::DensityThreshold;
  if (n.surface_rule() == v1::DENSITY_AND_DISTRIBUTION) c.surface_rule = SurfaceRule::DensityAndDistribution;
  if (n.surface_rule() == v1::EIGENVALUE_SCAN) c.surface_rule = SurfaceRule::EigenvalueScan;
  if (n.surface_rule() == v1::DISTRIBUTION) c.surface_rule = SurfaceRule::Distribution;
  if (n.solver() == v1::CHOLMOD) c.solver = LinearSolverKind::Cholmod;
  if (n.solver() == v1::PCG) c.solver = LinearSolverKind::Pcg;
  if (n.solver() == v1::AMG_PCG) c.solver = LinearSolverKind::AmgPcg;

  if (n.has_fallback_det_ratio()) c.fallback_det_ratio = n.fallback_det_ratio();
  if (n.has_ppe_relaxation()) c.ppe_relaxation = n.ppe_relaxation();
  if (n.has_mixed_source_gamma()) c.mixed_source_gamma = n.mixed_source_gamma();
  if (n.has_compressibility()) c.compressibility = n.compressibility();
  if (n.has_surface_beta()) c.surface_beta = n.surface_beta();
  if (n.has_surface_neighbor_ratio()) c.surface_neighbor_ratio = n.surface_neighbor_ratio();
  if (n.has_surface_centroid_offset()) c.surface_centroid_offset = n.surface_centroid_offset();
  if (n.has_spray_neighbor_ratio()) c.spray_neighbor_ratio = n.spray_neighbor_ratio();
  if (n.has_surface_compressed_interior()) c.surface_compressed_interior = n.surface_compressed_interior();
  if (n.has_clip_negative_pressure()) c.clip_negative_pressure = n.clip_negative_pressure();
  if (n.has_collision()) c.collision = n.collision();
  if (n.has_collision_distance()) c.collision_distance = n.collision_distance();
  if (n.has_collision_restitution()) c.collision_restitution = n.collision_restitution();
  if (n.has_courant()) c.courant = n.courant();
  if (n.has_viscous_number()) c.viscous_number = n.viscous_number();
  if (n.has_max_dt()) c.max_dt = n.max_dt();
  if (n.has_min_dt()) c.min_dt = n.min_dt();
  if (n.has_solver_tolerance()) c.solver_tolerance = n.solver_tolerance();
  if (n.has_solver_max_iterations()) c.solver_max_iterations = n.solver_max_iterations();
  if (n.has_reorder_interval()) c.reorder_interval = n.reorder_interval();
  if (n.has_neighbor_skin()) c.neighbor_skin = n.neighbor_skin();
  if (n.has_threads()) c.threads = n.threads();
  return c;
}

class Converter {
 public:
  SceneSetup convert(const v1::Scene& scene, const std::string& source_name) {
    SceneSetup s;
    s.name = scene_name(scene, source_name);
    s.dimension = scene.dimension();
    if (scene.has_spacing()) s.spacing = scene.spacing();
    else problem("spacing", "is required: the lattice spacing l0 in metres");
    s.gravity = to_vec(scene.gravity());
    s.material.density = scene.material().density();
    s.material.kinematic_viscosity = scene.material().kinematic_viscosity();
    for (int i = 0; i < scene.fluid_size(); ++i) s.fluid.push_back(fluid(scene.fluid(i), indexed("fluid", i)));
    for (int i = 0; i < scene.walls_size(); ++i) s.walls.push_back(wall(scene.walls(i), indexed("walls", i)));
    if (scene.has_domain()) s.domain = to_box(scene.domain());
    s.max_removed_fraction = scene.max_removed_fraction();
    s.numerics = to_numerics(scene.numerics());
    s.output = output(scene.output());
    return s;
  }

  std::vector<SceneProblem> problems;

 private:
  void problem(std::string field, std::string message) {
    problems.push_back({0, 0, std::move(field), std::move(message)});
  }

  static std::string indexed(const std::string& name, int i) { return name + "[" + std::to_string(i) + "]"; }

  std::string scene_name(const v1::Scene& scene, const std::string& source_name) {
    if (scene.name().empty()) {
      const std::string stem = std::filesystem::path(source_name).stem().string();
      return stem.empty() ? "scene" : stem;
    }
    // The name becomes the default output folder out/<name>.
    const std::string& name = scene.name();
    if (name.find_first_of("/\\") != std::string::npos || name == "." || name == "..")
      problem("name", "must be a plain name without path separators, got \"" + name + "\"");
    return name;
  }

  FluidRegionSpec fluid(const v1::FluidRegion& f, const std::string& at) {
    FluidRegionSpec r;
    switch (f.shape_case()) {
      case v1::FluidRegion::kBox:
        r.shape = FluidRegionSpec::Shape::Box;
        r.box = to_box(f.box());
        break;
      case v1::FluidRegion::kBall:
        r.shape = FluidRegionSpec::Shape::Ball;
        r.ball.center = to_vec(f.ball().center());
        r.ball.radius = f.ball().radius();
        if (!f.ball().has_radius()) problem(at + ".ball.radius", "is required (m)");
        break;
      case v1::FluidRegion::SHAPE_NOT_SET:
        problem(at, "needs a shape: box { ... } or ball { ... }");
        break;
    }
    r.velocity = to_vec(f.velocity().uniform());
    r.velocity_gradient.assign(f.velocity().gradient().begin(), f.velocity().gradient().end());
    r.velocity_origin = to_vec(f.velocity().origin());
    r.compression = f.compression();
    return r;
  }

  WallSpec wall(const v1::Wall& w, const std::string& at) {
    WallSpec s;
    s.group = w.group();
    switch (w.shape_case()) {
      case v1::Wall::kTank:
        s.shape = WallSpec::Shape::Tank;
        s.box = to_box(w.tank());
        break;
      case v1::Wall::kSlab:
        s.shape = WallSpec::Shape::Slab;
        s.box = to_box(w.slab());
        break;
      case v1::Wall::SHAPE_NOT_SET:
        problem(at, "needs a shape: tank { ... } or slab { ... }");
        break;
    }
    s.open_top = w.open_top();
    s.wet_face = to_face(w.wet_face());
    s.layers = w.layers();
    s.dummy_layers = w.dummy_layers();
    s.velocity = to_vec(w.velocity());
    return s;
  }

  DiagnosticSpec diagnostic(const v1::Diagnostic& d, const std::string& at) {
    DiagnosticSpec g;
    if (!d.has_kind()) problem(at + ".kind", "is required, e.g. kind: DROPLET_WIDTH");
    g.kind = to_diagnostic(d.kind());
    const std::string kind_name = v1::DiagnosticKind_Name(d.kind());
    // A silent default of 1 m or 1 m/s would give plausible-looking but
    // wrong dimensionless columns, so the diagnostics that scale by them
    // need them written.
    const bool needs_length = g.kind == DiagnosticKind::DropletWidth || g.kind == DiagnosticKind::ContactWidth ||
                              g.kind == DiagnosticKind::SurgeFront;
    const bool needs_speed = g.kind == DiagnosticKind::DropletWidth;
    if (d.has_kind() && needs_length && !d.has_reference_length())
      problem(at + ".reference_length", "is required for " + kind_name + " (m)");
    if (d.has_kind() && needs_speed && !d.has_reference_speed())
      problem(at + ".reference_speed", "is required for " + kind_name + " (m/s)");
    if (d.has_kind() && g.kind == DiagnosticKind::PressureProfileError && !d.has_level())
      problem(at + ".level", "is required for " + kind_name + ": the free-surface height H (m)");
    if (d.has_kind() && g.kind == DiagnosticKind::WallForce && !d.has_group())
      problem(at + ".group", "is required for " + kind_name + ": the wall group to report");
    if (d.has_reference_length()) g.reference_length = d.reference_length();
    if (d.has_reference_speed()) g.reference_speed = d.reference_speed();
    g.point = to_vec(d.point());
    g.group = d.group();
    g.level = d.level();
    g.name = d.name();
    if (d.has_kind() && g.kind == DiagnosticKind::PressureProbe && !d.has_point())
      problem(at + ".point", "is required for PRESSURE_PROBE: where the probe sits (m)");
    return g;
  }

  OutputConfig output(const v1::Output& o) {
    OutputConfig c;
    c.end_time = o.end_time();
    c.output_interval = o.output_interval();
    c.frame_format = to_frame_format(o.frame_format());
    c.fields.assign(o.fields().begin(), o.fields().end());
    c.include_walls = o.include_walls();
    for (int i = 0; i < o.diagnostics_size(); ++i)
      c.diagnostics.push_back(diagnostic(o.diagnostics(i), indexed("output.diagnostics", i)));
    return c;
  }
};

}  // namespace

SceneSetup to_setup(const v1::Scene& scene, const std::string& source_name) {
  Converter converter;
  SceneSetup setup = converter.convert(scene, source_name);
  std::vector<SceneProblem> problems = std::move(converter.problems);
  for (const std::string& text : validate(setup)) {
    const std::size_t colon = text.find(": ");
    SceneProblem p{0, 0, "", text};
    if (colon != std::string::npos) p = {0, 0, text.substr(0, colon), text.substr(colon + 2)};
    // A missing field is reported once, as missing, not again as zero.
    const bool already = std::any_of(problems.begin(), problems.end(),
                                     [&](const SceneProblem& q) { return !p.field.empty() && q.field == p.field; });
    if (!already) problems.push_back(std::move(p));
  }
  if (!problems.empty()) throw SceneError(source_name, std::move(problems));
  return setup;
}

}  // namespace smps
