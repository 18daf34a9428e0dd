// A scene file on disk: read, parse, override, convert, and place each
// validation problem at the line that set the field (or at the --set that did).
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <tuple>

#include "field_location.hpp"
#include "field_path.hpp"
#include "scene_text.hpp"
#include "smps/scene/scene_loader.hpp"

namespace smps {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path, 0, 0, "", std::string("cannot open the scene file: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SceneError(path, 0, 0, "", "cannot read the scene file");
  return text.str();
}

// The canonical path an override assigns, e.g. "numerics.courant".
std::string override_path(const std::string& assignment) {
  const std::string path = assignment.substr(0, assignment.find('='));
  std::string error;
  const auto segments = scene_detail::parse_field_path(path, error);
  return segments ? scene_detail::to_string(*segments) : path;
}

}  // namespace

LoadedScene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  const std::string text = read_text(path);
  google::protobuf::TextFormat::ParseInfoTree locations;
  LoadedScene loaded;
  loaded.message = scene_detail::parse_scene_text_located(text, path, &locations);

  for (const std::string& assignment : overrides) apply_override(loaded.message, assignment);

  try {
    loaded.setup = to_setup(loaded.message, path);
  } catch (const SceneError& error) {
    std::vector<SceneProblem> placed = error.problems();
    for (SceneProblem& p : placed) {
      if (p.field.empty()) continue;
      // The last override wins, as it did when it was applied.
      const std::string* culprit = nullptr;
      for (const std::string& assignment : overrides) {
        const std::string set = override_path(assignment);
        if (scene_detail::path_starts_with(p.field, set) || scene_detail::path_starts_with(set, p.field))
          culprit = &assignment;
      }
      if (culprit) {
        p.message += " (from --set " + *culprit + ")";
        continue;
      }
      const scene_detail::TextLocation at = scene_detail::locate_field(locations, v1::Scene::descriptor(), p.field);
      p.line = at.line;
      p.column = at.column;
    }
    // In file order, so that fixing from the top down works; problems
    // without a line (missing fields, overrides) last.
    std::stable_sort(placed.begin(), placed.end(), [](const SceneProblem& a, const SceneProblem& b) {
      const auto key = [](const SceneProblem& p) { return std::tuple(p.line == 0, p.line, p.column); };
      return key(a) < key(b);
    });
    throw SceneError(path, std::move(placed));
  }
  return loaded;
}

SceneSetup load_scene_file(const std::string& path, const std::vector<std::string>& overrides) {
  return load_scene(path, overrides).setup;
}

}  // namespace smps
