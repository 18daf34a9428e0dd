#include "frame_fields.hpp"

#include <array>
#include <string_view>

namespace smps::service {

std::optional<FieldKind> frame_field_kind(const std::string& name, int dimension) {
  static constexpr std::array<std::string_view, 4> kIntegers{"kind", "free_surface", "group", "id"};
  static constexpr std::array<std::string_view, 6> kPlanarReals{"x", "y", "u", "v", "p", "n"};
  for (auto field : kIntegers)
    if (name == field) return FieldKind::Integer;
  for (auto field : kPlanarReals)
    if (name == field) return FieldKind::Real;
  if (dimension == 3 && (name == "z" || name == "w")) return FieldKind::Real;
  return std::nullopt;
}

std::vector<std::string> default_frame_fields(int dimension) {
  if (dimension == 3) return {"x", "y", "z", "u", "v", "w", "p", "n", "kind", "free_surface"};
  return {"x", "y", "u", "v", "p", "n", "kind", "free_surface"};
}

std::string check_frame_fields(const std::vector<std::string>& names, int dimension) {
  for (const auto& name : names) {
    if (!frame_field_kind(name, dimension)) {
      return "unknown frame field '" + name + "' (known: x, y, " + (dimension == 3 ? "z, " : "") + "u, v, " +
             (dimension == 3 ? "w, " : "") + "p, n, kind, free_surface, group, id)";
    }
  }
  return {};
}

}  // namespace smps::service
