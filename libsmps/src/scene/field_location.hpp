#pragma once
// Where a field path was written in a parsed text scene.
#include <google/protobuf/text_format.h>

#include <string_view>

namespace smps::scene_detail {

struct TextLocation {
  int line = 0;    // 1-based; 0 = not found
  int column = 0;  // 1-based
};

// The location of the deepest part of `path` that the text sets: the field
// itself when it was written, otherwise the message that should hold it.
TextLocation locate_field(const google::protobuf::TextFormat::ParseInfoTree& tree,
                          const google::protobuf::Descriptor* root, std::string_view path);

}  // namespace smps::scene_detail
