#pragma once
// frames/frame_NNNNNN.<ext>: zero-padded so that a file listing sorts in time.
#include <cstdio>
#include <string>

namespace smps::io_detail {

inline std::string frame_file_name(long frame, const char* extension) {
  char name[48];
  std::snprintf(name, sizeof name, "frame_%06ld.%s", frame, extension);
  return name;
}

inline constexpr const char* kFramesFolder = "frames";

}  // namespace smps::io_detail
