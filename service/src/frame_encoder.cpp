#include "frame_encoder.hpp"

#include <algorithm>

#include "smps/v1/service.pb.h"

namespace smps::service {
namespace {

// Bytes of a varint holding v.
std::size_t varint_size(std::uint64_t v) {
  std::size_t n = 1;
  while (v >= 0x80) {
    v >>= 7;
    ++n;
  }
  return n;
}

std::uint64_t zigzag(std::int64_t v) {
  return (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
}

// The most bytes one particle adds to a chunk: exact for floats and doubles,
// the column's widest varint for integers.
std::size_t bytes_per_particle(const FrameSnapshot& frame) {
  std::size_t bytes = 0;
  for (const auto& column : frame.columns) {
    if (!column.f32.empty()) bytes += sizeof(float);
    if (!column.f64.empty()) bytes += sizeof(double);
    std::size_t widest = 0;
    for (auto v : column.ints) widest = std::max(widest, varint_size(zigzag(v)));
    bytes += widest;
  }
  return std::max<std::size_t>(bytes, 1);
}

// A chunk's bytes besides the arrays: header fields, group names, and per
// column its name, tags and length prefixes.
std::size_t fixed_overhead(const FrameSnapshot& frame) {
  std::size_t bytes = 64 + frame.run_id.size();
  for (const auto& group : frame.group_names) bytes += group.size() + 4;
  for (const auto& column : frame.columns) bytes += column.name.size() + 24;
  return bytes;
}

}  // namespace

struct FrameEncoder::Buffers {
  v1::Frame message;
  std::vector<std::string> chunks;
};

FrameEncoder::FrameEncoder() : buffers_(std::make_unique<Buffers>()) {}
FrameEncoder::~FrameEncoder() = default;

const std::vector<std::string>& FrameEncoder::encode(const FrameSnapshot& frame, std::size_t chunk_bytes) {
  chunk_bytes = std::clamp(chunk_bytes, kMinChunkBytes, kMaxChunkBytes);
  const std::size_t room = chunk_bytes > fixed_overhead(frame) ? chunk_bytes - fixed_overhead(frame) : 1;
  const std::size_t per_chunk = std::max<std::size_t>(1, room / bytes_per_particle(frame));
  const std::size_t chunks = std::max<std::size_t>(1, (frame.count + per_chunk - 1) / per_chunk);

  auto& out = buffers_->chunks;
  out.resize(chunks);
  v1::Frame& message = buffers_->message;
  for (std::size_t c = 0; c < chunks; ++c) {
    const std::size_t first = c * per_chunk;
    const std::size_t last = std::min<std::size_t>(frame.count, first + per_chunk);
    // Clear() keeps the arrays' capacity and the FieldData messages.
    message.Clear();
    message.set_run_id(frame.run_id);
    message.set_frame(frame.frame);
    message.set_step(frame.step);
    message.set_time(frame.time);
    message.set_count(frame.count);
    message.set_chunk_index(static_cast<std::uint32_t>(c));
    message.set_chunk_count(static_cast<std::uint32_t>(chunks));
    message.set_first(static_cast<std::uint32_t>(first));
    message.set_snapshot(frame.snapshot);
    if (c == 0)
      for (const auto& group : frame.group_names) message.add_group_names(group);
    for (const auto& column : frame.columns) {
      auto* field = message.add_fields();
      field->set_name(column.name);
      if (!column.f32.empty())
        field->mutable_f32()->Add(column.f32.begin() + first, column.f32.begin() + last);
      if (!column.f64.empty())
        field->mutable_f64()->Add(column.f64.begin() + first, column.f64.begin() + last);
      if (!column.ints.empty())
        field->mutable_ints()->Add(column.ints.begin() + first, column.ints.begin() + last);
    }
    message.SerializeToString(&out[c]);
  }
  return out;
}

std::vector<std::string> encode_frame(const FrameSnapshot& frame, std::size_t chunk_bytes) {
  FrameEncoder encoder;
  return encoder.encode(frame, chunk_bytes);
}

}  // namespace smps::service
