#include "scene_request.hpp"

#include <stdexcept>

namespace smps::service {
namespace {

std::string source_name(const v1::Start& start) {
  if (start.has_scene_name() && !start.scene_name().empty()) return start.scene_name();
  switch (start.source_case()) {
    case v1::Start::kScenePath: return start.scene_path();
    case v1::Start::kSceneText: return "scene text";
    default: return "scene message";
  }
}

LoadedScene resolve(const v1::Start& start) {
  const std::vector<std::string> overrides(start.overrides().begin(), start.overrides().end());
  const std::string name = source_name(start);
  if (start.source_case() == v1::Start::kScenePath) return load_scene(start.scene_path(), overrides);

  LoadedScene loaded;
  if (start.source_case() == v1::Start::kSceneText) {
    loaded.message = parse_scene_text(start.scene_text(), name);
  } else if (start.source_case() == v1::Start::kScene) {
    loaded.message = start.scene();
  } else {
    throw SceneRejection{"start.source", "start needs a scene: scene, scene_path or scene_text"};
  }
  for (const auto& assignment : overrides) apply_override(loaded.message, assignment);
  loaded.setup = to_setup(loaded.message, name);
  return loaded;
}

}  // namespace

LoadedScene resolve_scene(const v1::Start& start) {
  try {
    return resolve(start);
  } catch (const SceneError& error) {
    std::string message;
    for (const auto& problem : error.problems()) {
      if (!message.empty()) message += "; ";
      message += SceneError::format(error.file(), problem);
    }
    throw SceneRejection{error.field(), message};
  } catch (const SceneRejection&) {
    throw;
  } catch (const std::exception& error) {
    // The adapter promises SceneError; anything else is still the scene's fault.
    throw SceneRejection{"", error.what()};
  }
}

}  // namespace smps::service
