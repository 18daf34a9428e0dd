// Protobuf text -> Scene, with errors placed at file:line:column.
#include "scene_text.hpp"

#include <google/protobuf/io/tokenizer.h>

#include <cctype>
#include <map>
#include <vector>

#include "field_suggestion.hpp"
#include "smps/scene/scene_error.hpp"
#include "smps/scene/scene_loader.hpp"

namespace smps {
namespace scene_detail {
namespace {

namespace pb = google::protobuf;

class CollectErrors : public pb::io::ErrorCollector {
 public:
  void AddError(int line, pb::io::ColumnNumber column, const std::string& message) override {
    errors.push_back({line, column, message});
  }
  struct Entry {
    int line, column;  // 0-based; -1 when the parser knows no position
    std::string message;
  };
  std::vector<Entry> errors;
};

// Byte offset of a 0-based (line, column), column counted with tabs expanded
// to multiples of 8.
std::size_t offset_of(std::string_view text, int line, int column) {
  std::size_t pos = 0;
  for (int l = 0; l < line && pos < text.size(); ++pos)
    if (text[pos] == '\n') ++l;
  for (int c = 0; pos < text.size() && text[pos] != '\n' && c < column; ++pos)
    c = text[pos] == '\t' ? c + 8 - c % 8 : c + 1;
  return pos;
}

// "fluid[1].ball" -> "fluid.ball": types do not depend on the index.
std::string strip_index(const std::string& path) {
  std::string out;
  bool inside = false;
  for (char c : path) {
    if (c == '[') inside = true;
    else if (c == ']') inside = false;
    else if (!inside) out += c;
  }
  return out;
}

bool is_ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_ident(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Adds what protobuf's message leaves out: a likely spelling for an unknown
// field, and that an error at the very end means something was not closed.
void explain(SceneProblem& p, std::string_view text, int line, int column) {
  static const std::string unknown = "has no field named \"";
  if (const auto at = p.message.find(unknown); at != std::string::npos && !p.field.empty()) {
    const std::size_t start = at + unknown.size();
    const std::string name = p.message.substr(start, p.message.find('"', start) - start);
    const std::size_t dot = p.field.rfind('.');
    const std::string parent = dot == std::string::npos ? "" : p.field.substr(0, dot);
    if (const pb::Descriptor* type = message_type_at(v1::Scene::descriptor(), strip_index(parent))) {
      const std::string suggestion = closest_field(type, name);
      if (!suggestion.empty()) p.message.append(" Did you mean \"").append(suggestion).append("\"?");
    }
  }
  if (line >= 0 && text.find_first_not_of(" \t\r\n", offset_of(text, line, std::max(column, 0))) == std::string_view::npos)
    p.message += " (the text ends here: is a closing '}' missing?)";
}

}  // namespace

std::string field_path_at(std::string_view text, int line, int column, const pb::Descriptor* root) {
  if (line < 0) return "";
  std::size_t end = offset_of(text, line, std::max(column, 0));
  // An error reported at a field name (an unknown field) belongs to that name.
  while (end < text.size() && is_ident(text[end])) ++end;

  // Open messages, each with how often a repeated field has been seen in it.
  struct Level {
    std::string path;
    const pb::Descriptor* type;
    std::map<std::string, int> seen;
  };
  std::vector<Level> stack{{"", root, {}}};
  std::string last_field;  // path of the field most recently named at this level

  auto child_path = [&](Level& level, const std::string& name) {
    std::string path = level.path.empty() ? name : level.path + "." + name;
    const pb::FieldDescriptor* f = level.type ? level.type->FindFieldByName(name) : nullptr;
    if (f && f->is_repeated()) path.append("[").append(std::to_string(level.seen[name]++)).append("]");
    return std::pair{path, f};
  };

  std::size_t i = 0;
  while (i < end) {
    const char c = text[i];
    if (c == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      for (++i; i < end && text[i] != c && text[i] != '\n'; ++i)
        if (text[i] == '\\') ++i;
      ++i;
    } else if (c == '}' || c == '>') {
      if (stack.size() > 1) {
        last_field = stack.back().path;
        stack.pop_back();
      }
      ++i;
    } else if (is_ident_start(c)) {
      const std::size_t start = i;
      while (i < text.size() && is_ident(text[i])) ++i;
      const std::string name(text.substr(start, i - start));
      std::size_t j = i;
      while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      const bool colon = j < text.size() && text[j] == ':';
      if (colon) ++j;
      while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      const bool opens = j < text.size() && (text[j] == '{' || text[j] == '<');
      if (!colon && !opens) continue;  // an enum value or a literal, not a field name
      auto [path, field] = child_path(stack.back(), name);
      last_field = path;
      if (opens && j < end) {
        stack.push_back({path, field ? field->message_type() : nullptr, {}});
        i = j + 1;
      }
    } else {
      ++i;
    }
  }
  return last_field;
}

v1::Scene parse_scene_text_located(std::string_view text, const std::string& source_name,
                                   pb::TextFormat::ParseInfoTree* locations) {
  v1::Scene scene;
  CollectErrors errors;
  pb::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  parser.WriteLocationsTo(locations);
  const bool ok = parser.ParseFromString(std::string(text), &scene);
  if (ok && errors.errors.empty()) return scene;

  std::vector<SceneProblem> problems;
  for (const auto& e : errors.errors) {
    SceneProblem p;
    if (e.line >= 0) {
      p.line = e.line + 1;
      p.column = e.column + 1;
      p.field = field_path_at(text, e.line, e.column, v1::Scene::descriptor());
    }
    p.message = e.message;
    explain(p, text, e.line, e.column);
    problems.push_back(std::move(p));
  }
  if (problems.empty()) problems.push_back({0, 0, "", "not a valid smps.v1.Scene in protobuf text format"});
  throw SceneError(source_name, std::move(problems));
}

}  // namespace scene_detail

v1::Scene parse_scene_text(std::string_view text, const std::string& source_name) {
  return scene_detail::parse_scene_text_located(text, source_name, nullptr);
}

}  // namespace smps
