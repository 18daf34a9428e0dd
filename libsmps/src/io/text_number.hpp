#pragma once
// Appending numbers to text without allocating, in the shortest form that
// reads back to the same double (full precision for diagnostics and frames).
#include <charconv>
#include <cmath>
#include <string>

namespace smps::io_detail {

inline void append_number(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  if (std::isinf(v)) {
    out += v > 0 ? "inf" : "-inf";
    return;
  }
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, result.ptr);
}

template <class Integer>
inline void append_integer(std::string& out, Integer v) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, result.ptr);
}

}  // namespace smps::io_detail
