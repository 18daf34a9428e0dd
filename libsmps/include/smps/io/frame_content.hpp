#pragma once
// What a frame holds: which of the fields x,y,u,v,p,n,kind,free_surface the
// scene asked for (output.fields; empty = all), and which particles
// (output.include_walls adds wall and dummy particles to the fluid).
#include <array>
#include <bitset>
#include <cstdint>
#include <string_view>
#include <vector>

#include "smps/config.hpp"
#include "smps/particles.hpp"

namespace smps {

enum class FrameField { X, Y, U, V, P, N, Kind, FreeSurface };
inline constexpr int kFrameFieldCount = 8;
// The names used by output.fields and as CSV column headers, in column order.
inline constexpr std::array<std::string_view, kFrameFieldCount> kFrameFieldNames = {
    "x", "y", "u", "v", "p", "n", "kind", "free_surface"};

struct FrameContent {
  std::bitset<kFrameFieldCount> fields = std::bitset<kFrameFieldCount>().set();
  bool include_walls = true;

  bool has(FrameField f) const { return fields.test(static_cast<std::size_t>(f)); }
  // Throws std::invalid_argument naming an unknown field.
  static FrameContent from(const OutputConfig& output);
};

// Indices of the particles a frame shows, in storage order, into `out`
// (cleared first; its capacity is kept so that frames reuse it).
template <int Dim>
void select_frame_particles(const ParticleSet<Dim>& particles, bool include_walls, std::vector<std::uint32_t>& out);

}  // namespace smps
