#include "parameter_update.hpp"

#include <array>
#include <stdexcept>
#include <string_view>

#include "command_error.hpp"

namespace smps::service {
namespace {

// The scene fields that may change between steps; the rest (particles,
// walls, spacing, output) are fixed once a run is built.
bool changeable(std::string_view path) {
  static constexpr std::array<std::string_view, 3> kPrefixes{"numerics.", "gravity", "material.kinematic_viscosity"};
  for (auto prefix : kPrefixes)
    if (path.substr(0, prefix.size()) == prefix) return true;
  return false;
}

std::string_view field_of(std::string_view assignment) {
  return assignment.substr(0, std::min(assignment.find('='), assignment.size()));
}

struct Touched {
  bool gravity = false, viscosity = false, courant = false, max_dt = false, numerics = false;
};

void merge_vector(v1::Vector& target, const v1::Vector& given) {
  if (given.has_x()) target.set_x(given.x());
  if (given.has_y()) target.set_y(given.y());
  if (given.has_z()) target.set_z(given.z());
}

}  // namespace

LoadedScene apply_parameters(Simulation<2>& sim, const LoadedScene& current, const v1::SetParameters& parameters) {
  LoadedScene next{current.message, {}};
  Touched touched;
  v1::Scene& scene = next.message;
  if (parameters.has_gravity()) {
    merge_vector(*scene.mutable_gravity(), parameters.gravity());
    touched.gravity = true;
  }
  if (parameters.has_kinematic_viscosity()) {
    scene.mutable_material()->set_kinematic_viscosity(parameters.kinematic_viscosity());
    touched.viscosity = true;
  }
  if (parameters.has_courant()) {
    scene.mutable_numerics()->set_courant(parameters.courant());
    touched.courant = true;
  }
  if (parameters.has_max_dt()) {
    scene.mutable_numerics()->set_max_dt(parameters.max_dt());
    touched.max_dt = true;
  }
  for (const auto& assignment : parameters.overrides()) {
    const std::string field(field_of(assignment));
    if (!changeable(field))
      throw CommandError{v1::INVALID_ARGUMENT, field,
                         field + " cannot change during a run (only numerics.*, gravity and "
                                 "material.kinematic_viscosity can)"};
    try {
      apply_override(scene, assignment);
    } catch (const SceneError& e) {
      throw CommandError{v1::INVALID_ARGUMENT, e.field().empty() ? field : e.field(), e.message()};
    }
    touched.gravity |= field.rfind("gravity", 0) == 0;
    touched.viscosity |= field.rfind("material.", 0) == 0;
    touched.numerics |= field.rfind("numerics.", 0) == 0;
  }
  try {
    next.setup = to_setup(scene, current.setup.name);
  } catch (const SceneError& e) {
    throw CommandError{v1::INVALID_ARGUMENT, e.field(), e.message()};
  }

  // Setters in the order most likely to refuse first; undo on refusal.
  const SceneSetup& old = current.setup;
  const SceneSetup& now = next.setup;
  int applied = 0;  // how many of the steps below went in
  try {
    if (touched.numerics) sim.set_numerics(now.numerics);
    ++applied;
    if (touched.courant) sim.set_courant(now.numerics.courant);
    ++applied;
    if (touched.max_dt) sim.set_max_dt(now.numerics.max_dt);
    ++applied;
    if (touched.viscosity) sim.set_viscosity(now.material.kinematic_viscosity);
    ++applied;
    if (touched.gravity) sim.set_gravity(now.gravity);
  } catch (const std::invalid_argument& e) {
    // The old values were accepted before, so putting them back cannot throw.
    if (applied > 3 && touched.viscosity) sim.set_viscosity(old.material.kinematic_viscosity);
    if (applied > 2 && touched.max_dt) sim.set_max_dt(old.numerics.max_dt);
    if (applied > 1 && touched.courant) sim.set_courant(old.numerics.courant);
    if (applied > 0 && touched.numerics) sim.set_numerics(old.numerics);
    throw argument_error(e.what());
  }
  return next;
}

}  // namespace smps::service
