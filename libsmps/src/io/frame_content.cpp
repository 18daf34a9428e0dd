#include "smps/io/frame_content.hpp"

#include <stdexcept>
#include <string>

namespace smps {

FrameContent FrameContent::from(const OutputConfig& output) {
  FrameContent c;
  c.include_walls = output.include_walls;
  if (output.fields.empty()) return c;
  c.fields.reset();
  for (const std::string& name : output.fields) {
    bool known = false;
    for (int f = 0; f < kFrameFieldCount; ++f)
      if (kFrameFieldNames[static_cast<std::size_t>(f)] == name) {
        c.fields.set(static_cast<std::size_t>(f));
        known = true;
      }
    if (!known)
      throw std::invalid_argument("output.fields: unknown frame field \"" + name +
                                  "\"; expected one of x,y,u,v,p,n,kind,free_surface");
  }
  return c;
}

template <int Dim>
void select_frame_particles(const ParticleSet<Dim>& particles, bool include_walls, std::vector<std::uint32_t>& out) {
  out.clear();
  const std::size_t n = particles.size();
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    if (include_walls || particles.kind[i] == ParticleKind::Fluid) out.push_back(static_cast<std::uint32_t>(i));
}

template void select_frame_particles<2>(const ParticleSet<2>&, bool, std::vector<std::uint32_t>&);
template void select_frame_particles<3>(const ParticleSet<3>&, bool, std::vector<std::uint32_t>&);

}  // namespace smps
