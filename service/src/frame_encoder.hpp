#pragma once
// Turns a frame snapshot into serialized smps.v1.Frame messages of at most
// `chunk_bytes` each, every chunk holding a consecutive range of particles,
// so that a lost datagram costs one frame and not the stream.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "frame_snapshot.hpp"

namespace smps::service {

inline constexpr std::size_t kMinChunkBytes = 4096;
inline constexpr std::size_t kMaxChunkBytes = 16 * 1024 * 1024;

// Keeps its message and buffers between frames: a steady stream of frames
// then allocates (and page-faults) nothing on the publisher thread.
class FrameEncoder {
 public:
  FrameEncoder();
  ~FrameEncoder();
  // The chunks, valid until the next call.
  const std::vector<std::string>& encode(const FrameSnapshot& frame, std::size_t chunk_bytes);

 private:
  struct Buffers;
  std::unique_ptr<Buffers> buffers_;
};

std::vector<std::string> encode_frame(const FrameSnapshot& frame, std::size_t chunk_bytes);

}  // namespace smps::service
