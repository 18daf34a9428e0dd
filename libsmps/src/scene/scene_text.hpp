#pragma once
// Protobuf text parsing with source locations, shared by parse_scene_text
// and load_scene (which needs the locations to place validation problems).
#include <google/protobuf/text_format.h>

#include <string>
#include <string_view>

#include "smps/v1/scene.pb.h"

namespace smps::scene_detail {

// Parses `text`; throws SceneError naming `source_name`, line and column.
// Field locations are written to `locations` when it is not null.
v1::Scene parse_scene_text_located(std::string_view text, const std::string& source_name,
                                   google::protobuf::TextFormat::ParseInfoTree* locations);

// Best guess at the protobuf path of the field being parsed at a 0-based
// line and column (tabs expanded to 8, as the protobuf tokenizer counts), so
// that a syntax error can name the field as well as the line.
std::string field_path_at(std::string_view text, int line, int column,
                          const google::protobuf::Descriptor* root);

}  // namespace smps::scene_detail
