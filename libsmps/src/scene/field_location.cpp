#include "field_location.hpp"

#include <string>

#include "field_path.hpp"

namespace smps::scene_detail {

namespace pb = google::protobuf;

TextLocation locate_field(const pb::TextFormat::ParseInfoTree& tree, const pb::Descriptor* root,
                          std::string_view path) {
  std::string error;
  const auto segments = parse_field_path(path, error);
  TextLocation best;
  if (!segments) return best;

  const pb::TextFormat::ParseInfoTree* level = &tree;
  const pb::Descriptor* type = root;
  for (const PathSegment& seg : *segments) {
    if (!level || !type) break;
    const pb::FieldDescriptor* field = type->FindFieldByName(seg.name);
    if (!field) break;
    // The tree wants -1 for a singular field and a valid index for a repeated one.
    const int index = field->is_repeated() ? std::max(seg.index, 0) : -1;
    const pb::TextFormat::ParseLocation at = level->GetLocation(field, index);
    if (at.line < 0) break;
    best = {at.line + 1, at.column + 1};
    if (field->cpp_type() != pb::FieldDescriptor::CPPTYPE_MESSAGE) break;
    level = level->GetTreeForNested(field, index);
    type = field->message_type();
  }
  return best;
}

}  // namespace smps::scene_detail
