#pragma once
// Appending numbers to text without allocating, in the shortest form that
// reads back to the same double (full precision for diagnostics and frames).
// The (pointer, count) append: g++ 12 warns (-Wrestrict, a false positive of
// its own string code) on the iterator pair.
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
  out.append(buffer, static_cast<std::size_t>(result.ptr - buffer));
}

template <class Integer>
inline void append_integer(std::string& out, Integer v) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, static_cast<std::size_t>(result.ptr - buffer));
}

}  // namespace smps::io_detail
