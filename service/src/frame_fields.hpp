#pragma once
// The particle fields a frame can carry and what the service publishes when
// a client does not say.
#include <optional>
#include <string>
#include <vector>

namespace smps::service {

enum class FieldKind { Real, Integer };

// x, y, z, u, v, w, p, n, kind, free_surface, group, id (z and w in 3D only).
std::optional<FieldKind> frame_field_kind(const std::string& name, int dimension);
// The fields of a frame when neither the client nor the scene lists any.
std::vector<std::string> default_frame_fields(int dimension);
// An empty string when every name is a field of this dimension, else a
// message naming the first one that is not.
std::string check_frame_fields(const std::vector<std::string>& names, int dimension);

}  // namespace smps::service
