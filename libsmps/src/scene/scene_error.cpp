#include "smps/scene/scene_error.hpp"

namespace smps {

namespace {

std::string join_problems(const std::string& file, const std::vector<SceneProblem>& problems) {
  std::string text;
  for (const SceneProblem& p : problems) {
    if (!text.empty()) text += '\n';
    text += SceneError::format(file, p);
  }
  return text;
}

std::vector<SceneProblem> at_least_one(std::vector<SceneProblem> problems) {
  if (problems.empty()) problems.push_back({0, 0, "", "invalid scene"});
  return problems;
}

}  // namespace

SceneError::SceneError(std::string file, std::vector<SceneProblem> problems)
    : std::runtime_error(join_problems(file, at_least_one(problems))),
      file_(std::move(file)),
      problems_(at_least_one(std::move(problems))) {}

SceneError::SceneError(std::string file, int line, int column, std::string field, std::string message)
    : SceneError(std::move(file), std::vector<SceneProblem>{{line, column, std::move(field), std::move(message)}}) {}

std::string SceneError::format(const std::string& file, const SceneProblem& p) {
  std::string text = file;
  if (p.line > 0) {
    text.append(":").append(std::to_string(p.line));
    if (p.column > 0) text.append(":").append(std::to_string(p.column));
  }
  for (const std::string* part : {&p.field, &p.message}) {
    if (part->empty()) continue;
    if (!text.empty()) text.append(": ");
    text.append(*part);
  }
  return text;
}

}  // namespace smps
