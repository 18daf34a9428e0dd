#include "field_suggestion.hpp"

#include <algorithm>
#include <limits>
#include <string_view>
#include <vector>

#include "field_path.hpp"

namespace smps::scene_detail {

namespace pb = google::protobuf;

namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string closest_field(const pb::Descriptor* type, const std::string& name) {
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (int i = 0; i < type->field_count(); ++i) {
    const std::string& candidate = type->field(i)->name();
    const std::size_t d = edit_distance(name, candidate);
    if (d < best_distance) best_distance = d, best = candidate;
  }
  // Close enough to be a typo rather than a different word.
  return best_distance <= std::max<std::size_t>(2, name.size() / 3) ? best : "";
}

std::string field_names(const pb::Descriptor* type) {
  std::string all;
  for (int i = 0; i < type->field_count(); ++i) {
    if (i) all += ", ";
    all += type->field(i)->name();
  }
  return all;
}

const pb::Descriptor* message_type_at(const pb::Descriptor* root, const std::string& path) {
  if (path.empty()) return root;
  std::string error;
  const auto segments = parse_field_path(path, error);
  if (!segments) return nullptr;
  const pb::Descriptor* type = root;
  for (const PathSegment& seg : *segments) {
    const pb::FieldDescriptor* f = type->FindFieldByName(seg.name);
    if (!f || f->cpp_type() != pb::FieldDescriptor::CPPTYPE_MESSAGE) return nullptr;
    type = f->message_type();
  }
  return type;
}

}  // namespace smps::scene_detail
