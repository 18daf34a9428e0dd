#pragma once
// SceneError: everything that is wrong with a scene, each problem placed as
// precisely as it can be (file, 1-based line and column, protobuf field path),
// so that a user can go straight to the line to fix.
#include <stdexcept>
#include <string>
#include <vector>

namespace smps {

struct SceneProblem {
  int line = 0;       // 1-based; 0 = not known
  int column = 0;     // 1-based; 0 = not known
  std::string field;  // protobuf path, e.g. "numerics.courant"; may be empty
  std::string message;
};

class SceneError : public std::runtime_error {
 public:
  // `file` is the scene's source: a path, "--set" for an override, or the
  // name a caller gave a scene received over the bus.
  SceneError(std::string file, std::vector<SceneProblem> problems);
  SceneError(std::string file, int line, int column, std::string field, std::string message);

  // The first problem (there is always at least one).
  const std::string& file() const { return file_; }
  int line() const { return problems_.front().line; }
  int column() const { return problems_.front().column; }
  const std::string& field() const { return problems_.front().field; }
  const std::string& message() const { return problems_.front().message; }

  const std::vector<SceneProblem>& problems() const { return problems_; }

  // One problem formatted as "file:line:column: field: message" (parts that
  // are not known are left out).
  static std::string format(const std::string& file, const SceneProblem& problem);

 private:
  std::string file_;
  std::vector<SceneProblem> problems_;
};

}  // namespace smps
