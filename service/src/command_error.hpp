#pragma once
// A command that cannot be carried out: the reply's code, the offending
// field (where there is one) and what is wrong.
#include <string>

#include "smps/v1/service.pb.h"

namespace smps::service {

struct CommandError {
  v1::ErrorCode code = v1::INTERNAL;
  std::string field;
  std::string message;
};

// The library's std::invalid_argument messages read "field: what"; this
// splits them so that the reply names the field.
inline CommandError argument_error(const std::string& what, const std::string& fallback_field = {}) {
  const auto colon = what.find(": ");
  const bool named = colon != std::string::npos && what.find(' ') >= colon && colon > 0;
  return {v1::INVALID_ARGUMENT, named ? what.substr(0, colon) : fallback_field, what};
}

}  // namespace smps::service
