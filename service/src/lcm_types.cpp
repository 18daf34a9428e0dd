#include "lcm_types.hpp"

#include "smpslcm/diagnostics_t.hpp"
#include "smpslcm/log_t.hpp"
#include "smpslcm/status_t.hpp"

namespace smps::service {
namespace {

template <class T>
std::string encoded(const T& message) {
  std::string bytes(static_cast<std::size_t>(message.getEncodedSize()), '\0');
  const int n = message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  bytes.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  return bytes;
}

}  // namespace

std::string lcm_status(const v1::Status& s) {
  smpslcm::status_t m;
  m.timestamp_us = s.timestamp_us();
  m.service_id = s.service_id();
  m.sequence = static_cast<int64_t>(s.sequence());
  m.state = v1::State_Name(s.state());
  m.reason = s.reason();
  m.run_id = s.run_id();
  m.scene_name = s.scene_name();
  m.lockstep = s.lockstep();
  m.step = s.step();
  m.time = s.time();
  m.end_time = s.end_time();
  m.dt = s.dt();
  m.steps_per_second = s.steps_per_second();
  m.ppe_iterations = s.ppe_iterations();
  m.ppe_residual = s.ppe_residual();
  m.fluid_particles = static_cast<int64_t>(s.counts().fluid());
  m.removed_particles = static_cast<int64_t>(s.counts().removed());
  m.wall_particles = static_cast<int64_t>(s.counts().wall());
  m.dummy_particles = static_cast<int64_t>(s.counts().dummy());
  m.max_speed = s.stability().max_speed();
  m.courant_number = s.stability().courant_number();
  m.min_pair_distance = s.stability().min_pair_distance();
  m.kinetic_energy = s.stability().kinetic_energy();
  m.surface_particles = static_cast<int64_t>(s.stability().surface_particles());
  m.gradient_fallbacks = static_cast<int64_t>(s.stability().gradient_fallbacks());
  m.frames_published = static_cast<int64_t>(s.frames_published());
  m.frames_dropped = static_cast<int64_t>(s.frames_dropped());
  m.record_dir = s.record_dir();
  return encoded(m);
}

std::string lcm_diagnostics(const v1::DiagnosticsRow& row) {
  smpslcm::diagnostics_t m;
  m.run_id = row.run_id();
  m.frame = row.frame();
  m.step = row.step();
  m.time = row.time();
  const int n = std::min(row.names_size(), row.values_size());
  m.count = n;
  m.names.assign(row.names().begin(), row.names().begin() + n);
  m.values.assign(row.values().begin(), row.values().begin() + n);
  return encoded(m);
}

std::string lcm_log(const v1::LogLine& line) {
  smpslcm::log_t m;
  m.timestamp_us = line.timestamp_us();
  m.service_id = line.service_id();
  m.level = line.level();
  m.message = line.message();
  m.run_id = line.run_id();
  return encoded(m);
}

}  // namespace smps::service
