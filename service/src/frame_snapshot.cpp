#include "frame_snapshot.hpp"

#include <stdexcept>

#include "frame_fields.hpp"

namespace smps::service {
namespace {

template <int Dim>
double real_value(const ParticleSet<Dim>& p, const std::string& name, std::size_t i) {
  switch (name[0]) {
    case 'x': return p.position[i][0];
    case 'y': return p.position[i][1];
    case 'z': return p.position[i][Dim - 1];
    case 'u': return p.velocity[i][0];
    case 'v': return p.velocity[i][1];
    case 'w': return p.velocity[i][Dim - 1];
    case 'p': return p.pressure[i];
    case 'n': return p.number_density[i];
  }
  throw std::logic_error("not a real frame field: " + name);
}

template <int Dim>
std::int64_t integer_value(const ParticleSet<Dim>& p, const std::string& name, std::size_t i) {
  if (name == "kind") return static_cast<std::int64_t>(p.kind[i]);
  if (name == "free_surface") return p.free_surface[i];
  if (name == "group") return p.wall_group[i];
  if (name == "id") return p.id[i];
  throw std::logic_error("not an integer frame field: " + name);
}

}  // namespace

template <int Dim>
FrameSnapshot take_frame(const ParticleSet<Dim>& particles, const FrameSelection& selection) {
  // The indices to publish: all, or the fluid only.
  std::vector<std::uint32_t> chosen;
  const std::size_t n = particles.size();
  if (!selection.include_walls) {
    chosen.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
      if (particles.kind[i] == ParticleKind::Fluid) chosen.push_back(static_cast<std::uint32_t>(i));
  }
  const bool all = selection.include_walls;
  const std::size_t count = all ? n : chosen.size();
  auto index = [&](std::size_t k) { return all ? k : chosen[k]; };

  FrameSnapshot frame;
  frame.count = static_cast<std::uint32_t>(count);
  frame.group_names = particles.group_names;
  frame.columns.reserve(selection.fields.size());
  for (const auto& name : selection.fields) {
    FrameColumn& column = frame.columns.emplace_back();
    column.name = name;
    if (frame_field_kind(name, Dim) == FieldKind::Integer) {
      column.ints.resize(count);
      for (std::size_t k = 0; k < count; ++k) column.ints[k] = integer_value(particles, name, index(k));
    } else if (selection.float64) {
      column.f64.resize(count);
      for (std::size_t k = 0; k < count; ++k) column.f64[k] = real_value(particles, name, index(k));
    } else {
      column.f32.resize(count);
      for (std::size_t k = 0; k < count; ++k)
        column.f32[k] = static_cast<float>(real_value(particles, name, index(k)));
    }
  }
  return frame;
}

template FrameSnapshot take_frame<2>(const ParticleSet<2>&, const FrameSelection&);

}  // namespace smps::service
