#pragma once
// "did you mean ...?" for a misspelt field name.
#include <google/protobuf/descriptor.h>

#include <string>

namespace smps::scene_detail {

// The field of `type` closest to `name`, or "" when none is close.
std::string closest_field(const google::protobuf::Descriptor* type, const std::string& name);

// "name, dimension, spacing, ...": every field of `type`.
std::string field_names(const google::protobuf::Descriptor* type);

// The message type at a field path ("numerics" -> smps.v1.Numerics), or null.
const google::protobuf::Descriptor* message_type_at(const google::protobuf::Descriptor* root, const std::string& path);

}  // namespace smps::scene_detail
