#pragma once
// Turns a frame snapshot into serialized smps.v1.Frame messages of at most
// `chunk_bytes` each, every chunk holding a consecutive range of particles,
// so that a lost datagram costs one frame and not the stream.
#include <cstddef>
#include <string>
#include <vector>

#include "frame_snapshot.hpp"

namespace smps::service {

inline constexpr std::size_t kMinChunkBytes = 4096;
inline constexpr std::size_t kMaxChunkBytes = 16 * 1024 * 1024;

std::vector<std::string> encode_frame(const FrameSnapshot& frame, std::size_t chunk_bytes);

}  // namespace smps::service
