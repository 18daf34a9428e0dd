// The scene adapter: shipped scenes load, malformed text and bad overrides
// are reported where they are, and the method preset / explicit field logic.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "smps/scene/scene_loader.hpp"
#include "smps/setup/validate.hpp"

namespace fs = std::filesystem;
using smps::SceneError;

namespace {

const fs::path kScenes = fs::path(SMPS_SOURCE_DIR) / "scenes";

// A minimal valid scene to start from.
constexpr const char* kMinimal = R"(name: "minimal"
spacing: 0.01
fluid {
  box {
    min { x: 0 y: 0 }
    max { x: 0.1 y: 0.1 }
  }
}
)";

fs::path temp_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(SMPS_BINARY_DIR) / "test-output" / "scene_loader";
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file) << text;
  return file;
}

// Runs `f`, expecting a SceneError, and returns it.
template <class F>
SceneError expect_scene_error(F&& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a SceneError";
  return SceneError("", 0, 0, "", "none thrown");
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST(ShippedScenes, EveryOneParsesAndValidates) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(kScenes)) {
    if (entry.path().extension() != ".pbtxt") continue;
    SCOPED_TRACE(entry.path().string());
    smps::SceneSetup setup;
    ASSERT_NO_THROW(setup = smps::load_scene_file(entry.path().string())) << entry.path();
    EXPECT_EQ(setup.name, entry.path().stem().string()) << "the scene name gives its output folder";
    EXPECT_TRUE(smps::validate(setup).empty());
    names.insert(setup.name);
  }
  for (const char* required : {"droplet_impact", "droplet_splash", "dam_break", "dam_break_lobovsky", "hydrostatic",
                               "elliptic_drop", "rotating_patch"})
    EXPECT_TRUE(names.count(required)) << required << ".pbtxt is missing";
}

TEST(ShippedScenes, DropletImpactIsTheBenchmarkOfFangEtAl) {
  // Fang, Owens, Tacher and Parriaux (2006): D0 = 0.02 m, centre 0.04 m
  // above the plate, 1 m/s downward, mu = 4 Pa s with rho = 1000 (Re = 5),
  // g = 9.81, to t = 0.15 s.
  const smps::SceneSetup s = smps::load_scene_file((kScenes / "droplet_impact.pbtxt").string());
  const double D0 = 0.02, V = 1.0;
  ASSERT_EQ(s.fluid.size(), 1u);
  EXPECT_EQ(s.fluid[0].shape, smps::FluidRegionSpec::Shape::Ball);
  EXPECT_DOUBLE_EQ(2 * s.fluid[0].ball.radius, D0);
  EXPECT_DOUBLE_EQ(s.fluid[0].ball.center[1], 0.04);
  EXPECT_DOUBLE_EQ(s.fluid[0].velocity[1], -V);
  EXPECT_DOUBLE_EQ(s.material.density, 1000.0);
  EXPECT_NEAR(s.material.density * s.material.kinematic_viscosity, 4.0, 1e-12) << "mu = 4 Pa s";
  EXPECT_NEAR(V * D0 / s.material.kinematic_viscosity, 5.0, 1e-9) << "Re";
  EXPECT_DOUBLE_EQ(s.gravity[1], -9.81);
  EXPECT_DOUBLE_EQ(s.output.end_time, 0.15);
  ASSERT_EQ(s.walls.size(), 1u);
  EXPECT_EQ(s.walls[0].wet_face, smps::Face::PlusY);
  EXPECT_DOUBLE_EQ(s.walls[0].box.max[1], 0.0);
  ASSERT_EQ(s.output.diagnostics.size(), 2u);
  EXPECT_EQ(s.output.diagnostics[0].kind, smps::DiagnosticKind::DropletWidth);
  EXPECT_DOUBLE_EQ(s.output.diagnostics[0].reference_length, D0);
  EXPECT_DOUBLE_EQ(s.output.diagnostics[0].reference_speed, V);
}

TEST(ShippedScenes, DropletSplashHasTheStatedParameters) {
  const smps::SceneSetup s = smps::load_scene_file((kScenes / "droplet_splash.pbtxt").string());
  const double D0 = 0.01, V = 2.0;
  ASSERT_EQ(s.fluid.size(), 1u);
  EXPECT_EQ(s.fluid[0].shape, smps::FluidRegionSpec::Shape::Ball);
  EXPECT_DOUBLE_EQ(2 * s.fluid[0].ball.radius, D0);
  EXPECT_DOUBLE_EQ(s.fluid[0].velocity[1], -V);
  EXPECT_DOUBLE_EQ(s.spacing, D0 / 40);
  EXPECT_NEAR(V * D0 / s.material.kinematic_viscosity, 200.0, 1e-9) << "Re stated in the scene";
  EXPECT_NEAR(s.output.end_time * V / D0, 3.0, 1e-12) << "t* at the end";
  ASSERT_EQ(s.walls.size(), 1u);
  EXPECT_EQ(s.walls[0].group, "plate");
  EXPECT_EQ(s.walls[0].shape, smps::WallSpec::Shape::Slab);
  EXPECT_EQ(s.walls[0].wet_face, smps::Face::PlusY);
  EXPECT_DOUBLE_EQ(s.walls[0].box.max[1], 0.0);
  EXPECT_DOUBLE_EQ(s.walls[0].box.min[0], -3 * D0);
  EXPECT_DOUBLE_EQ(s.walls[0].box.max[0], 3 * D0);
  ASSERT_EQ(s.output.diagnostics.size(), 2u);
  EXPECT_EQ(s.output.diagnostics[0].kind, smps::DiagnosticKind::DropletWidth);
  EXPECT_DOUBLE_EQ(s.output.diagnostics[0].reference_length, D0);
  EXPECT_DOUBLE_EQ(s.output.diagnostics[0].reference_speed, V);
  EXPECT_EQ(s.numerics.method, smps::Method::SmpsPlus);
}

TEST(ParseSceneText, SyntaxErrorGivesFileLineColumnAndField) {
  const std::string text = std::string(kMinimal) + "numerics {\n  courant: fast\n}\n";
  const SceneError e = expect_scene_error([&] { smps::parse_scene_text(text, "my.pbtxt"); });
  EXPECT_EQ(e.file(), "my.pbtxt");
  EXPECT_EQ(e.line(), 10);  // 1-based: the line with "courant: fast"
  EXPECT_EQ(e.column(), 12);
  EXPECT_EQ(e.field(), "numerics.courant");
  EXPECT_EQ(std::string(e.what()).rfind("my.pbtxt:10:12: numerics.courant: ", 0), 0u) << e.what();
}

TEST(ParseSceneText, FieldOfAnErrorInsideARepeatedMessageHasItsIndex) {
  const std::string text = std::string(kMinimal) + "fluid {\n  ball {\n    radius: big\n  }\n}\n";
  const SceneError e = expect_scene_error([&] { smps::parse_scene_text(text, "s"); });
  EXPECT_EQ(e.line(), 11);
  EXPECT_EQ(e.field(), "fluid[1].ball.radius");
}

TEST(ParseSceneText, UnknownFieldIsNamedWithASuggestion) {
  const SceneError e = expect_scene_error([] { smps::parse_scene_text("name: \"x\"\noutput {\n  end_tme: 1\n}\n", "s"); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.field(), "output.end_tme");
  EXPECT_TRUE(contains(e.message(), "end_tme")) << e.message();
  EXPECT_TRUE(contains(e.message(), "Did you mean \"end_time\"")) << e.message();
}

TEST(ParseSceneText, UnclosedMessageIsReportedAtTheEnd) {
  const SceneError e = expect_scene_error([] { smps::parse_scene_text("name: \"x\"\nnumerics {\n  courant: 0.1\n", "s"); });
  EXPECT_EQ(e.line(), 4);
  EXPECT_TRUE(contains(e.message(), "closing '}'")) << e.message();
}

TEST(ParseSceneText, UnknownEnumValue) {
  const SceneError e = expect_scene_error([] { smps::parse_scene_text("numerics { method: FAST }", "s"); });
  EXPECT_EQ(e.line(), 1);
  EXPECT_TRUE(contains(e.message(), "FAST")) << e.message();
}

TEST(ApplyOverride, SetsScalarsNestedMessagesEnumsAndBools) {
  smps::v1::Scene scene = smps::parse_scene_text(kMinimal, "s");
  smps::apply_override(scene, "gravity.y=-9.81");
  smps::apply_override(scene, "numerics.method=MPS");
  smps::apply_override(scene, "output.end_time=0.5");
  smps::apply_override(scene, "spacing=0.005");
  smps::apply_override(scene, "numerics.clip_negative_pressure=false");
  smps::apply_override(scene, "numerics.solver=pcg");  // enum names are case-insensitive
  smps::apply_override(scene, "numerics.solver_max_iterations=200");
  smps::apply_override(scene, "name=\"renamed\"");
  EXPECT_DOUBLE_EQ(scene.gravity().y(), -9.81);
  EXPECT_EQ(scene.numerics().method(), smps::v1::MPS);
  EXPECT_DOUBLE_EQ(scene.output().end_time(), 0.5);
  EXPECT_DOUBLE_EQ(scene.spacing(), 0.005);
  EXPECT_TRUE(scene.numerics().has_clip_negative_pressure());
  EXPECT_FALSE(scene.numerics().clip_negative_pressure());
  EXPECT_EQ(scene.numerics().solver(), smps::v1::PCG);
  EXPECT_EQ(scene.numerics().solver_max_iterations(), 200);
  EXPECT_EQ(scene.name(), "renamed");
}

TEST(ApplyOverride, RepeatedFieldsTakeListsAndIndices) {
  smps::v1::Scene scene = smps::parse_scene_text(kMinimal, "s");
  smps::apply_override(scene, "fluid[0].velocity.gradient=[-100, 0, 0, 100]");
  ASSERT_EQ(scene.fluid(0).velocity().gradient_size(), 4);
  EXPECT_DOUBLE_EQ(scene.fluid(0).velocity().gradient(3), 100);
  smps::apply_override(scene, "fluid[0].velocity.gradient[1]=5");
  EXPECT_DOUBLE_EQ(scene.fluid(0).velocity().gradient(1), 5);
  smps::apply_override(scene, "output.fields=x,y,p");
  ASSERT_EQ(scene.output().fields_size(), 3);
  EXPECT_EQ(scene.output().fields(2), "p");
  smps::apply_override(scene, "output.fields=[]");
  EXPECT_EQ(scene.output().fields_size(), 0);

  // One past the end appends; a shape set on an entry replaces its oneof.
  smps::apply_override(scene, "fluid[1].ball.radius=0.02");
  ASSERT_EQ(scene.fluid_size(), 2);
  EXPECT_TRUE(scene.fluid(1).has_ball());
  smps::apply_override(scene, "fluid[0].ball={center {x: 1} radius: 0.5}");
  EXPECT_TRUE(scene.fluid(0).has_ball());
  EXPECT_FALSE(scene.fluid(0).has_box());
  EXPECT_DOUBLE_EQ(scene.fluid(0).ball().center().x(), 1);
  smps::apply_override(scene, "output.diagnostics[0].kind=ELLIPSE_AXES");
  EXPECT_EQ(scene.output().diagnostics(0).kind(), smps::v1::ELLIPSE_AXES);
}

TEST(ApplyOverride, UnknownPathIsAnErrorNamingThePath) {
  smps::v1::Scene scene = smps::parse_scene_text(kMinimal, "s");
  SceneError e = expect_scene_error([&] { smps::apply_override(scene, "numerics.courantt=0.1"); });
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.field(), "numerics.courantt");
  EXPECT_TRUE(contains(e.message(), "did you mean \"courant\"")) << e.message();

  e = expect_scene_error([&] { smps::apply_override(scene, "nonsense=1"); });
  EXPECT_EQ(e.field(), "nonsense");
  EXPECT_TRUE(contains(e.message(), "spacing")) << "lists the fields: " << e.message();

  e = expect_scene_error([&] { smps::apply_override(scene, "spacing.x=1"); });
  EXPECT_EQ(e.field(), "spacing");
  e = expect_scene_error([&] { smps::apply_override(scene, "fluid.ball.radius=1"); });
  EXPECT_EQ(e.field(), "fluid");
  e = expect_scene_error([&] { smps::apply_override(scene, "fluid[3].ball.radius=1"); });
  EXPECT_EQ(e.field(), "fluid[3]");
  EXPECT_TRUE(contains(e.message(), "out of range")) << e.message();
  e = expect_scene_error([&] { smps::apply_override(scene, "spacing"); });
  EXPECT_TRUE(contains(e.message(), "FIELD=VALUE")) << e.message();
  e = expect_scene_error([&] { smps::apply_override(scene, "numerics..courant=1"); });
  EXPECT_EQ(e.field(), "numerics..courant");
}

TEST(ApplyOverride, BadValueIsAnErrorNamingThePathAndTheValue) {
  smps::v1::Scene scene = smps::parse_scene_text(kMinimal, "s");
  const smps::v1::Scene before = scene;
  struct Case {
    const char* assignment;
    const char* field;
    const char* says;
  };
  for (const Case& c : {Case{"spacing=abc", "spacing", "\"abc\""},
                        Case{"spacing=", "spacing", "expected a number"},
                        Case{"numerics.method=FAST", "numerics.method", "SMPS, MPS"},
                        Case{"numerics.collision=perhaps", "numerics.collision", "true or false"},
                        Case{"numerics.threads=2.5", "numerics.threads", "integer"},
                        Case{"numerics.threads=9999999999", "numerics.threads", "32-bit"},
                        Case{"fluid[0].velocity.gradient=1,x", "fluid[0].velocity.gradient[1]", "\"x\""},
                        Case{"gravity={y: down}", "gravity", "Vector"}}) {
    SCOPED_TRACE(c.assignment);
    const SceneError e = expect_scene_error([&] { smps::apply_override(scene, c.assignment); });
    EXPECT_EQ(e.field(), c.field);
    EXPECT_TRUE(contains(e.message(), c.says)) << e.message();
    EXPECT_TRUE(contains(e.what(), c.field)) << e.what();
  }
  EXPECT_EQ(scene.DebugString(), before.DebugString()) << "a failed override leaves the scene untouched";
}

TEST(ToSetup, MethodPresetsResolveEveryAutoChoice) {
  smps::v1::Scene scene = smps::parse_scene_text(kMinimal, "s");
  smps::SceneSetup smps_setup = smps::to_setup(scene, "s");
  EXPECT_EQ(smps_setup.numerics.method, smps::Method::Smps);
  EXPECT_EQ(smps_setup.numerics.gradient_kernel.type, smps::KernelType::ModifiedQuintic);
  EXPECT_DOUBLE_EQ(smps_setup.numerics.gradient_kernel.radius, 3.6);
  EXPECT_EQ(smps_setup.numerics.gradient, smps::GradientScheme::Symmetric);
  EXPECT_EQ(smps_setup.numerics.gradient_fallback, smps::GradientFallback::Scalar);
  EXPECT_EQ(smps_setup.numerics.density_kernel.type, smps::KernelType::Rational);
  EXPECT_DOUBLE_EQ(smps_setup.numerics.density_kernel.radius, 2.1);
  EXPECT_DOUBLE_EQ(smps_setup.numerics.laplacian_kernel.radius, 3.1);
  EXPECT_EQ(smps_setup.numerics.solver, smps::LinearSolverKind::Pcg);

  smps::apply_override(scene, "numerics.method=MPS");
  const smps::SceneSetup mps = smps::to_setup(scene, "s");
  EXPECT_EQ(mps.numerics.gradient_kernel.type, smps::KernelType::Rational);
  EXPECT_DOUBLE_EQ(mps.numerics.gradient_kernel.radius, 2.1);
  EXPECT_EQ(mps.numerics.gradient, smps::GradientScheme::Mps);
  EXPECT_DOUBLE_EQ(mps.numerics.laplacian_kernel.radius, 3.1);
}

TEST(ToSetup, ExplicitFieldsOverrideThePreset) {
  smps::v1::Scene scene = smps::parse_scene_text(kMinimal, "s");
  smps::apply_override(scene, "numerics.method=MPS");
  smps::apply_override(scene, "numerics.gradient_kernel.type=MODIFIED_QUINTIC");  // radius stays the preset's
  smps::apply_override(scene, "numerics.laplacian_kernel.radius=4.0");           // type stays the preset's
  smps::apply_override(scene, "numerics.gradient=GRADIENT_SYMMETRIC");
  smps::apply_override(scene, "numerics.courant=0.1");
  smps::apply_override(scene, "numerics.density_kernel.type=KERNEL_AUTO");
  const smps::SceneSetup s = smps::to_setup(scene, "s");
  EXPECT_EQ(s.numerics.method, smps::Method::Mps);
  EXPECT_EQ(s.numerics.gradient_kernel.type, smps::KernelType::ModifiedQuintic);
  EXPECT_DOUBLE_EQ(s.numerics.gradient_kernel.radius, 2.1);
  EXPECT_EQ(s.numerics.laplacian_kernel.type, smps::KernelType::Rational);
  EXPECT_DOUBLE_EQ(s.numerics.laplacian_kernel.radius, 4.0);
  EXPECT_EQ(s.numerics.gradient, smps::GradientScheme::Symmetric);
  EXPECT_DOUBLE_EQ(s.numerics.courant, 0.1);
  EXPECT_EQ(s.numerics.density_kernel.type, smps::KernelType::Rational);
}

TEST(ToSetup, SourceDensityKernelIsTheDensityKernelUnlessSet) {
  smps::v1::Scene scene = smps::parse_scene_text(kMinimal, "s");
  EXPECT_FALSE(smps::to_setup(scene, "s").numerics.source_density_kernel.has_value());
  // Only the type given: the radius is the density kernel's.
  smps::apply_override(scene, "numerics.source_density_kernel.type=SPH_QUINTIC");
  const smps::SceneSetup typed = smps::to_setup(scene, "s");
  ASSERT_TRUE(typed.numerics.source_density_kernel.has_value());
  EXPECT_EQ(typed.numerics.source_density_kernel->type, smps::KernelType::SphQuintic);
  EXPECT_DOUBLE_EQ(typed.numerics.source_density_kernel->radius, 2.1);
  EXPECT_EQ(typed.numerics.density_kernel.type, smps::KernelType::Rational);
  smps::apply_override(scene, "numerics.source_density_kernel.radius=3.0");
  EXPECT_DOUBLE_EQ(smps::to_setup(scene, "s").numerics.source_density_kernel->radius, 3.0);
  EXPECT_FALSE(smps::to_setup(scene, "s").numerics.source_density_surface_fallback);
  smps::apply_override(scene, "numerics.source_density_surface_fallback=true");
  const smps::SceneSetup fallback = smps::to_setup(scene, "s");
  EXPECT_TRUE(fallback.numerics.source_density_surface_fallback);
  EXPECT_TRUE(smps::validate(fallback).empty());
}

TEST(ToSetup, SurfaceCompressedInteriorIsOffUnlessSet) {
  smps::v1::Scene scene = smps::parse_scene_text(kMinimal, "s");
  EXPECT_FALSE(smps::to_setup(scene, "s").numerics.surface_compressed_interior);
  smps::apply_override(scene, "numerics.surface_compressed_interior=true");
  const smps::SceneSetup kept = smps::to_setup(scene, "s");
  EXPECT_TRUE(kept.numerics.surface_compressed_interior);
  EXPECT_TRUE(smps::validate(kept).empty());
}

TEST(ToSetup, ConvertsGeometryAndOutput) {
  const std::string text = std::string(kMinimal) + R"(
gravity { y: -9.81 }
walls { group: "plate" slab { min { x: -1 y: -0.1 } max { x: 1 y: 0 } } wet_face: PLUS_Y layers: 3 dummy_layers: 1 }
output { frame_format: CSV fields: "p" include_walls: false
         diagnostics { kind: WALL_FORCE group: "plate" } }
)";
  const smps::SceneSetup s = smps::to_setup(smps::parse_scene_text(text, "s"), "s");
  EXPECT_DOUBLE_EQ(s.gravity[1], -9.81);
  ASSERT_EQ(s.walls.size(), 1u);
  EXPECT_EQ(s.walls[0].group, "plate");
  EXPECT_EQ(s.walls[0].layers, 3);
  EXPECT_EQ(s.walls[0].dummy_layers, 1);
  EXPECT_EQ(s.output.frame_format, smps::FrameFormat::Csv);
  EXPECT_EQ(s.output.fields, std::vector<std::string>{"p"});
  EXPECT_FALSE(s.output.include_walls);
  ASSERT_EQ(s.output.diagnostics.size(), 1u);
  EXPECT_EQ(s.output.diagnostics[0].group, "plate");
  EXPECT_FALSE(s.domain.has_value());
  EXPECT_DOUBLE_EQ(s.material.density, 1000.0) << "proto default";
}

TEST(ToSetup, NameFallsBackToTheSourceStem) {
  smps::v1::Scene scene = smps::parse_scene_text(kMinimal, "s");
  scene.clear_name();
  EXPECT_EQ(smps::to_setup(scene, "scenes/my_tank.pbtxt").name, "my_tank");
  scene.set_name("../escape");
  const SceneError e = expect_scene_error([&] { smps::to_setup(scene, "s"); });
  EXPECT_EQ(e.field(), "name");
}

TEST(ToSetup, MissingRequiredFieldsAreReportedOnce) {
  const SceneError e = expect_scene_error([] {
    smps::to_setup(smps::parse_scene_text("fluid { }\noutput { diagnostics { kind: DROPLET_WIDTH } }", "s"), "s");
  });
  std::set<std::string> fields;
  for (const auto& p : e.problems()) {
    EXPECT_TRUE(fields.insert(p.field).second) << "reported twice: " << p.field;
  }
  EXPECT_TRUE(fields.count("spacing"));
  EXPECT_TRUE(fields.count("fluid[0]"));
  EXPECT_TRUE(fields.count("output.diagnostics[0].reference_length"));
  EXPECT_TRUE(fields.count("output.diagnostics[0].reference_speed"));
}

TEST(Validate, MessagesNameTheFieldAndTheValue) {
  smps::SceneSetup s = smps::to_setup(smps::parse_scene_text(kMinimal, "s"), "s");
  ASSERT_TRUE(smps::validate(s).empty());
  auto first = [](const smps::SceneSetup& setup) {
    const auto problems = smps::validate(setup);
    return problems.empty() ? std::string("(valid)") : problems.front();
  };
  smps::SceneSetup t = s;
  t.numerics.courant = 1.5;
  EXPECT_EQ(first(t), "numerics.courant: must be in (0, 1], got 1.5");
  t = s;
  t.dimension = 4;
  EXPECT_EQ(first(t), "dimension: must be 2 or 3, got 4");
  t = s;
  t.spacing = 0;
  EXPECT_EQ(first(t), "spacing: must be > 0, got 0");
  t = s;
  t.fluid.clear();
  EXPECT_EQ(first(t), "fluid: at least one fluid region is required");
  t = s;
  t.fluid[0].velocity_gradient = {1, 2, 3};
  EXPECT_EQ(first(t).rfind("fluid[0].velocity.gradient: must hold 0 or 4 values", 0), 0u) << first(t);
  t = s;
  t.fluid[0].compression = 2.0;
  EXPECT_EQ(first(t), "fluid[0].compression: must be in (0, 1.5], got 2");
  t = s;
  t.fluid[0].box.max[0] = -1;
  EXPECT_EQ(first(t).rfind("fluid[0].box.max.x: must be > min.x", 0), 0u) << first(t);
  t = s;
  t.numerics.gradient_kernel.radius = 0.5;
  EXPECT_EQ(first(t).rfind("numerics.gradient_kernel.radius: must be >= 1", 0), 0u) << first(t);
  t = s;
  t.material.kinematic_viscosity = -1;
  EXPECT_EQ(first(t), "material.kinematic_viscosity: must be >= 0, got -1");
  t = s;
  t.output.output_interval = 0;
  EXPECT_EQ(first(t), "output.output_interval: must be > 0, got 0");
  t = s;
  t.walls.push_back({});
  t.walls[0].box = {{0, 0, 0}, {1, 1, 0}};
  t.walls[0].layers = 0;
  EXPECT_EQ(first(t), "walls[0].layers: must be >= 1, got 0");
  t.walls[0].layers = 1;
  t.walls[0].dummy_layers = 1;
  EXPECT_EQ(first(t).rfind("walls[0].dummy_layers: layers + dummy_layers = 2 is too thin", 0), 0u) << first(t);
  t = s;
  t.numerics.courant = std::nan("");
  EXPECT_EQ(first(t).rfind("numerics.courant: must be in (0, 1]", 0), 0u) << "NaN fails too";
  // A fallback from the density kernel to itself is a no-op, not an error:
  // SMPS_PLUS turns it on, and a scene that takes one kernel for every
  // number density must still load.
  t = s;
  t.numerics.source_density_surface_fallback = true;
  EXPECT_TRUE(smps::validate(t).empty());
  t.numerics.source_density_kernel = t.numerics.density_kernel;
  EXPECT_TRUE(smps::validate(t).empty());
}

TEST(LoadSceneFile, ValidationProblemsPointAtTheLineThatSetTheField) {
  const fs::path file = temp_file("bad_courant.pbtxt", std::string(kMinimal) + "numerics {\n  courant: 1.5\n}\n");
  const SceneError e = expect_scene_error([&] { smps::load_scene_file(file.string()); });
  EXPECT_EQ(e.file(), file.string());
  EXPECT_EQ(e.line(), 10);
  EXPECT_EQ(e.field(), "numerics.courant");
  EXPECT_TRUE(contains(e.what(), "bad_courant.pbtxt:10:3: numerics.courant: must be in (0, 1], got 1.5")) << e.what();
}

TEST(LoadSceneFile, OverridesApplyAndTheirProblemsNameTheOverride) {
  const fs::path file = temp_file("minimal.pbtxt", kMinimal);
  const smps::SceneSetup s = smps::load_scene_file(file.string(), {"numerics.method=MPS", "spacing=0.02"});
  EXPECT_EQ(s.numerics.method, smps::Method::Mps);
  EXPECT_DOUBLE_EQ(s.spacing, 0.02);

  SceneError e = expect_scene_error([&] { smps::load_scene_file(file.string(), {"numerics.courant=1.5"}); });
  EXPECT_EQ(e.field(), "numerics.courant");
  EXPECT_EQ(e.line(), 0) << "the file did not set it";
  EXPECT_TRUE(contains(e.message(), "from --set numerics.courant=1.5")) << e.message();

  e = expect_scene_error([&] { smps::load_scene_file(file.string(), {"numerics.courantt=0.5"}); });
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.field(), "numerics.courantt");
}

TEST(LoadSceneFile, MissingFileIsASceneError) {
  const SceneError e = expect_scene_error([] { smps::load_scene_file("/nonexistent/scene.pbtxt"); });
  EXPECT_EQ(e.file(), "/nonexistent/scene.pbtxt");
  EXPECT_TRUE(contains(e.message(), "cannot open")) << e.message();
}

TEST(MethodPreset, NamesRoundTrip) {
  EXPECT_STREQ(smps::to_string(smps::Method::Smps), "SMPS");
  EXPECT_STREQ(smps::to_string(smps::Method::Mps), "MPS");
  EXPECT_STREQ(smps::to_string(smps::KernelType::ModifiedQuintic), "MODIFIED_QUINTIC");
  EXPECT_STREQ(smps::to_string(smps::LinearSolverKind::Pcg), "PCG");
  // The C++ names match the protobuf enum names, so logs and scenes agree.
  EXPECT_EQ(smps::v1::KernelType_Name(smps::v1::SPH_QUINTIC), smps::to_string(smps::KernelType::SphQuintic));
  EXPECT_EQ(smps::v1::PpeSource_Name(smps::v1::MIXED_DIVERGENCE), smps::to_string(smps::PpeSource::MixedDivergence));
  EXPECT_EQ(smps::v1::SurfaceRule_Name(smps::v1::DENSITY_AND_DISTRIBUTION),
            smps::to_string(smps::SurfaceRule::DensityAndDistribution));
  EXPECT_EQ(smps::v1::GradientScheme_Name(smps::v1::GRADIENT_SYMMETRIC), smps::to_string(smps::GradientScheme::Symmetric));
  EXPECT_EQ(smps::v1::GradientFallback_Name(smps::v1::FALLBACK_MPS), smps::to_string(smps::GradientFallback::Mps));
}
