#pragma once
// A protobuf field path such as "fluid[0].velocity.gradient[2]": the names
// and optional indices that --set overrides and error locations share.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace smps::scene_detail {

struct PathSegment {
  std::string name;
  int index = -1;  // -1 = no index given
};

// Splits a path into segments; nullopt with `error` set when it is malformed.
std::optional<std::vector<PathSegment>> parse_field_path(std::string_view path, std::string& error);

// The canonical spelling, "a.b[0].c".
std::string to_string(const std::vector<PathSegment>& path);

// True when `prefix` names `path` or a message that contains it.
bool path_starts_with(std::string_view path, std::string_view prefix);

}  // namespace smps::scene_detail
