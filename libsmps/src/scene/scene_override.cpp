// --set FIELD=VALUE: assigns one scene field by its protobuf path, through
// descriptors and reflection so that every field of the schema is reachable
// without a hand-written table that could drift from scene.proto.
#include <google/protobuf/descriptor.h>
#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/message.h>
#include <google/protobuf/text_format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <limits>

#include "field_path.hpp"
#include "field_suggestion.hpp"
#include "smps/scene/scene_loader.hpp"

namespace smps {
namespace {

namespace pb = google::protobuf;
using scene_detail::PathSegment;

constexpr const char* kSource = "--set";

[[noreturn]] void fail(const std::string& field, const std::string& message) {
  throw SceneError(kSource, 0, 0, field, message);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

std::string unknown_field_message(const pb::Descriptor* type, const std::string& name) {
  const std::string message = "unknown field \"" + name + "\" in " + type->full_name();
  const std::string suggestion = scene_detail::closest_field(type, name);
  if (!suggestion.empty()) return message + " (did you mean \"" + suggestion + "\"?)";
  return message + "; its fields are " + scene_detail::field_names(type);
}

std::string enum_values(const pb::EnumDescriptor* e) {
  std::string all;
  for (int i = 0; i < e->value_count(); ++i) all += (all.empty() ? "" : ", ") + e->value(i)->name();
  return all;
}

// A scalar value, parsed for its field before anything is modified.
struct Scalar {
  double real = 0;
  long long integer = 0;
  unsigned long long unsigned_integer = 0;
  bool boolean = false;
  const pb::EnumValueDescriptor* enumerator = nullptr;
  std::string text;
};

const char* type_name(const pb::FieldDescriptor* f) {
  switch (f->cpp_type()) {
    case pb::FieldDescriptor::CPPTYPE_DOUBLE: case pb::FieldDescriptor::CPPTYPE_FLOAT: return "a number";
    case pb::FieldDescriptor::CPPTYPE_INT32: case pb::FieldDescriptor::CPPTYPE_INT64: return "an integer";
    case pb::FieldDescriptor::CPPTYPE_UINT32: case pb::FieldDescriptor::CPPTYPE_UINT64: return "a non-negative integer";
    case pb::FieldDescriptor::CPPTYPE_BOOL: return "true or false";
    case pb::FieldDescriptor::CPPTYPE_ENUM: return "an enum name";
    case pb::FieldDescriptor::CPPTYPE_STRING: return "a string";
    case pb::FieldDescriptor::CPPTYPE_MESSAGE: return "a message";
  }
  return "a value";
}

template <class T>
bool parse_number(std::string_view s, T& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return !s.empty() && ec == std::errc() && end == s.data() + s.size();
}

Scalar parse_scalar(const pb::FieldDescriptor* f, std::string_view raw, const std::string& path) {
  const std::string_view s = trim(raw);
  Scalar v;
  const std::string bad = "expected " + std::string(type_name(f)) + ", got \"" + std::string(s) + "\"";
  switch (f->cpp_type()) {
    case pb::FieldDescriptor::CPPTYPE_DOUBLE:
    case pb::FieldDescriptor::CPPTYPE_FLOAT:
      if (!parse_number(s, v.real)) fail(path, bad);
      break;
    case pb::FieldDescriptor::CPPTYPE_INT32:
    case pb::FieldDescriptor::CPPTYPE_INT64: {
      if (!parse_number(s, v.integer)) fail(path, bad);
      const bool is32 = f->cpp_type() == pb::FieldDescriptor::CPPTYPE_INT32;
      if (is32 && (v.integer < std::numeric_limits<std::int32_t>::min() ||
                   v.integer > std::numeric_limits<std::int32_t>::max()))
        fail(path, "value " + std::string(s) + " does not fit a 32-bit integer");
      break;
    }
    case pb::FieldDescriptor::CPPTYPE_UINT32:
    case pb::FieldDescriptor::CPPTYPE_UINT64: {
      if (!parse_number(s, v.unsigned_integer)) fail(path, bad);
      if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_UINT32 &&
          v.unsigned_integer > std::numeric_limits<std::uint32_t>::max())
        fail(path, "value " + std::string(s) + " does not fit a 32-bit integer");
      break;
    }
    case pb::FieldDescriptor::CPPTYPE_BOOL: {
      const std::string u = upper(s);
      if (u == "TRUE" || u == "1") v.boolean = true;
      else if (u == "FALSE" || u == "0") v.boolean = false;
      else fail(path, bad);
      break;
    }
    case pb::FieldDescriptor::CPPTYPE_ENUM:
      v.enumerator = f->enum_type()->FindValueByName(upper(s));
      if (!v.enumerator)
        fail(path, "unknown value \"" + std::string(s) + "\" for " + f->enum_type()->full_name() +
                       "; expected one of " + enum_values(f->enum_type()));
      break;
    case pb::FieldDescriptor::CPPTYPE_STRING:
      v.text = std::string(s);
      if (v.text.size() >= 2 && (v.text.front() == '"' || v.text.front() == '\'') && v.text.back() == v.text.front())
        v.text = v.text.substr(1, v.text.size() - 2);
      break;
    case pb::FieldDescriptor::CPPTYPE_MESSAGE:
      break;
  }
  return v;
}

void set_scalar(pb::Message& m, const pb::FieldDescriptor* f, const Scalar& v) {
  const pb::Reflection* r = m.GetReflection();
  switch (f->cpp_type()) {
    case pb::FieldDescriptor::CPPTYPE_DOUBLE: r->SetDouble(&m, f, v.real); break;
    case pb::FieldDescriptor::CPPTYPE_FLOAT: r->SetFloat(&m, f, static_cast<float>(v.real)); break;
    case pb::FieldDescriptor::CPPTYPE_INT32: r->SetInt32(&m, f, static_cast<std::int32_t>(v.integer)); break;
    case pb::FieldDescriptor::CPPTYPE_INT64: r->SetInt64(&m, f, v.integer); break;
    case pb::FieldDescriptor::CPPTYPE_UINT32: r->SetUInt32(&m, f, static_cast<std::uint32_t>(v.unsigned_integer)); break;
    case pb::FieldDescriptor::CPPTYPE_UINT64: r->SetUInt64(&m, f, v.unsigned_integer); break;
    case pb::FieldDescriptor::CPPTYPE_BOOL: r->SetBool(&m, f, v.boolean); break;
    case pb::FieldDescriptor::CPPTYPE_ENUM: r->SetEnum(&m, f, v.enumerator); break;
    case pb::FieldDescriptor::CPPTYPE_STRING: r->SetString(&m, f, v.text); break;
    case pb::FieldDescriptor::CPPTYPE_MESSAGE: break;
  }
}

void add_scalar(pb::Message& m, const pb::FieldDescriptor* f, const Scalar& v) {
  const pb::Reflection* r = m.GetReflection();
  switch (f->cpp_type()) {
    case pb::FieldDescriptor::CPPTYPE_DOUBLE: r->AddDouble(&m, f, v.real); break;
    case pb::FieldDescriptor::CPPTYPE_FLOAT: r->AddFloat(&m, f, static_cast<float>(v.real)); break;
    case pb::FieldDescriptor::CPPTYPE_INT32: r->AddInt32(&m, f, static_cast<std::int32_t>(v.integer)); break;
    case pb::FieldDescriptor::CPPTYPE_INT64: r->AddInt64(&m, f, v.integer); break;
    case pb::FieldDescriptor::CPPTYPE_UINT32: r->AddUInt32(&m, f, static_cast<std::uint32_t>(v.unsigned_integer)); break;
    case pb::FieldDescriptor::CPPTYPE_UINT64: r->AddUInt64(&m, f, v.unsigned_integer); break;
    case pb::FieldDescriptor::CPPTYPE_BOOL: r->AddBool(&m, f, v.boolean); break;
    case pb::FieldDescriptor::CPPTYPE_ENUM: r->AddEnum(&m, f, v.enumerator); break;
    case pb::FieldDescriptor::CPPTYPE_STRING: r->AddString(&m, f, v.text); break;
    case pb::FieldDescriptor::CPPTYPE_MESSAGE: break;
  }
}

void set_repeated_scalar(pb::Message& m, const pb::FieldDescriptor* f, int index, const Scalar& v) {
  const pb::Reflection* r = m.GetReflection();
  switch (f->cpp_type()) {
    case pb::FieldDescriptor::CPPTYPE_DOUBLE: r->SetRepeatedDouble(&m, f, index, v.real); break;
    case pb::FieldDescriptor::CPPTYPE_FLOAT: r->SetRepeatedFloat(&m, f, index, static_cast<float>(v.real)); break;
    case pb::FieldDescriptor::CPPTYPE_INT32: r->SetRepeatedInt32(&m, f, index, static_cast<std::int32_t>(v.integer)); break;
    case pb::FieldDescriptor::CPPTYPE_INT64: r->SetRepeatedInt64(&m, f, index, v.integer); break;
    case pb::FieldDescriptor::CPPTYPE_UINT32: r->SetRepeatedUInt32(&m, f, index, static_cast<std::uint32_t>(v.unsigned_integer)); break;
    case pb::FieldDescriptor::CPPTYPE_UINT64: r->SetRepeatedUInt64(&m, f, index, v.unsigned_integer); break;
    case pb::FieldDescriptor::CPPTYPE_BOOL: r->SetRepeatedBool(&m, f, index, v.boolean); break;
    case pb::FieldDescriptor::CPPTYPE_ENUM: r->SetRepeatedEnum(&m, f, index, v.enumerator); break;
    case pb::FieldDescriptor::CPPTYPE_STRING: r->SetRepeatedString(&m, f, index, v.text); break;
    case pb::FieldDescriptor::CPPTYPE_MESSAGE: break;
  }
}

class CollectErrors : public pb::io::ErrorCollector {
 public:
  void AddError(int, pb::io::ColumnNumber column, const std::string& message) override {
    if (text.empty()) text = message + " (at character " + std::to_string(column + 1) + " of the value)";
  }
  std::string text;
};

// Protobuf text for a message value, "{x: 1 y: 2}" or "x: 1 y: 2".
void parse_message_value(pb::Message& target, std::string_view raw, const std::string& path) {
  std::string_view s = trim(raw);
  if (s.size() >= 2 && s.front() == '{' && s.back() == '}') s = trim(s.substr(1, s.size() - 2));
  std::unique_ptr<pb::Message> parsed(target.New());
  CollectErrors errors;
  pb::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(std::string(s), parsed.get()))
    fail(path, "bad " + target.GetDescriptor()->full_name() + " text: " +
                   (errors.text.empty() ? "cannot parse \"" + std::string(s) + "\"" : errors.text));
  target.CopyFrom(*parsed);
}

// "[a, b]" or "a, b" -> {"a", "b"}; "[]" -> {}.
std::vector<std::string_view> split_list(std::string_view raw) {
  std::string_view s = trim(raw);
  if (s.size() >= 2 && s.front() == '[' && s.back() == ']') s = trim(s.substr(1, s.size() - 2));
  std::vector<std::string_view> items;
  if (s.empty()) return items;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = s.find(',', start);
    items.push_back(trim(s.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return items;
}

std::string index_out_of_range(const std::string& name, int index, int size) {
  return "index " + std::to_string(index) + " is out of range: " + name + " has " + std::to_string(size) +
         (size == 1 ? " entry" : " entries") + " (index " + std::to_string(size) + " appends one)";
}

void assign(pb::Message& m, const pb::FieldDescriptor* f, int index, std::string_view value,
            const std::string& path) {
  const pb::Reflection* r = m.GetReflection();
  const bool is_message = f->cpp_type() == pb::FieldDescriptor::CPPTYPE_MESSAGE;
  if (!f->is_repeated()) {
    if (index >= 0) fail(path, "\"" + f->name() + "\" is not a repeated field; drop the [" + std::to_string(index) + "]");
    if (is_message) {
      parse_message_value(*r->MutableMessage(&m, f), value, path);
    } else {
      set_scalar(m, f, parse_scalar(f, value, path));
    }
    return;
  }

  const int size = r->FieldSize(m, f);
  if (index >= 0) {
    if (index > size) fail(path, index_out_of_range(f->name(), index, size));
    if (is_message) {
      pb::Message* element = index < size ? r->MutableRepeatedMessage(&m, f, index) : r->AddMessage(&m, f);
      parse_message_value(*element, value, path);
    } else {
      const Scalar v = parse_scalar(f, value, path);
      if (index < size) set_repeated_scalar(m, f, index, v);
      else add_scalar(m, f, v);
    }
    return;
  }

  if (is_message)
    fail(path, "\"" + f->name() + "\" is a repeated message; name one entry, e.g. " + path + "[0]");
  std::vector<Scalar> values;
  const std::vector<std::string_view> items = split_list(value);
  for (std::size_t i = 0; i < items.size(); ++i)
    values.push_back(parse_scalar(f, items[i], path + "[" + std::to_string(i) + "]"));
  r->ClearField(&m, f);
  for (const Scalar& v : values) add_scalar(m, f, v);
}

}  // namespace

void apply_override(v1::Scene& scene, std::string_view assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string_view::npos)
    fail("", "expected FIELD=VALUE, got \"" + std::string(assignment) + "\"");
  const std::string path_text(trim(assignment.substr(0, eq)));
  const std::string_view value = assignment.substr(eq + 1);

  std::string error;
  const auto segments = scene_detail::parse_field_path(path_text, error);
  if (!segments) fail(path_text, error);

  // Edit a copy so that a failed assignment leaves the scene as it was.
  v1::Scene edited = scene;
  pb::Message* message = &edited;
  for (std::size_t i = 0; i < segments->size(); ++i) {
    const PathSegment& seg = (*segments)[i];
    const std::string at = scene_detail::to_string({segments->begin(), segments->begin() + i + 1});
    const pb::Descriptor* type = message->GetDescriptor();
    const pb::FieldDescriptor* field = type->FindFieldByName(seg.name);
    if (!field) fail(at, unknown_field_message(type, seg.name));

    if (i + 1 == segments->size()) {
      assign(*message, field, seg.index, value, at);
      scene.Swap(&edited);
      return;
    }

    if (field->cpp_type() != pb::FieldDescriptor::CPPTYPE_MESSAGE)
      fail(at, "\"" + seg.name + "\" is " + type_name(field) + ", it has no fields below it");
    const pb::Reflection* r = message->GetReflection();
    if (field->is_repeated()) {
      if (seg.index < 0) fail(at, "\"" + seg.name + "\" is repeated; name one entry, e.g. " + at + "[0]");
      const int size = r->FieldSize(*message, field);
      if (seg.index > size) fail(at, index_out_of_range(seg.name, seg.index, size));
      message = seg.index < size ? r->MutableRepeatedMessage(message, field, seg.index) : r->AddMessage(message, field);
    } else {
      if (seg.index >= 0)
        fail(at, "\"" + seg.name + "\" is not a repeated field; drop the [" + std::to_string(seg.index) + "]");
      message = r->MutableMessage(message, field);  // created on demand; clears the other oneof members
    }
  }
}

}  // namespace smps
