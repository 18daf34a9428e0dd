#include "field_path.hpp"

#include <cctype>
#include <charconv>

namespace smps::scene_detail {

std::optional<std::vector<PathSegment>> parse_field_path(std::string_view path, std::string& error) {
  std::vector<PathSegment> segments;
  std::size_t pos = 0;
  if (path.empty()) {
    error = "empty field path";
    return std::nullopt;
  }
  while (true) {
    PathSegment seg;
    const std::size_t start = pos;
    while (pos < path.size() && (std::isalnum(static_cast<unsigned char>(path[pos])) || path[pos] == '_')) ++pos;
    seg.name = std::string(path.substr(start, pos - start));
    if (seg.name.empty()) {
      error = "expected a field name at position " + std::to_string(start + 1);
      return std::nullopt;
    }
    if (pos < path.size() && path[pos] == '[') {
      const std::size_t close = path.find(']', pos);
      if (close == std::string_view::npos) {
        error = "unclosed '[' after \"" + seg.name + "\"";
        return std::nullopt;
      }
      const std::string_view digits = path.substr(pos + 1, close - pos - 1);
      int index = -1;
      const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
      if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size() || index < 0) {
        error = "index of \"" + seg.name + "\" must be a non-negative integer, got \"" + std::string(digits) + "\"";
        return std::nullopt;
      }
      seg.index = index;
      pos = close + 1;
    }
    segments.push_back(std::move(seg));
    if (pos == path.size()) break;
    if (path[pos] != '.') {
      error = std::string("unexpected '") + path[pos] + "' at position " + std::to_string(pos + 1);
      return std::nullopt;
    }
    ++pos;
  }
  return segments;
}

std::string to_string(const std::vector<PathSegment>& path) {
  std::string text;
  for (const PathSegment& s : path) {
    if (!text.empty()) text += '.';
    text += s.name;
    if (s.index >= 0) text += '[' + std::to_string(s.index) + ']';
  }
  return text;
}

bool path_starts_with(std::string_view path, std::string_view prefix) {
  if (prefix.empty() || path.substr(0, prefix.size()) != prefix) return false;
  return path.size() == prefix.size() || path[prefix.size()] == '.' || path[prefix.size()] == '[';
}

}  // namespace smps::scene_detail
