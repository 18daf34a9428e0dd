#include "smps/io/run_json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "atomic_file.hpp"
#include "text_number.hpp"

namespace smps {

namespace {

void append_json_string(std::string& out, const std::string& s) {
  out += '"';
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += escaped;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

// JSON has no NaN or infinity; a failed run may produce them.
void append_json_number(std::string& out, double v) {
  if (std::isfinite(v)) io_detail::append_number(out, v);
  else out += "null";
}

}  // namespace

const char* run_status_name(RunStatus status) {
  switch (status) {
    case RunStatus::Running: return "running";
    case RunStatus::Completed: return "completed";
    case RunStatus::Failed: return "failed";
    case RunStatus::Stopped: return "stopped";
  }
  return "unknown";
}

RunRecord make_run_record(const SceneSetup& setup, const RunSummary& summary) {
  RunRecord r;
  r.status = run_status_name(summary.status);
  r.reason = summary.reason;
  r.scene = setup.name;
  r.method = to_string(setup.numerics.method);
  r.steps = summary.steps;
  r.sim_time = summary.sim_time;
  r.wall_seconds = summary.wall_seconds;
  r.ppe_seconds = summary.ppe_seconds;
  r.seconds_per_particle_step = summary.seconds_per_particle_step();
  r.frames = summary.frames;
  r.fluid = summary.fluid;
  r.wall = summary.wall;
  r.dummy = summary.dummy;
  r.removed = summary.removed;
  return r;
}

std::string to_json(const RunRecord& r) {
  std::string j = "{\n  \"status\": ";
  append_json_string(j, r.status);
  j += ",\n  \"reason\": ";
  append_json_string(j, r.reason);
  j += ",\n  \"scene\": ";
  append_json_string(j, r.scene);
  j += ",\n  \"method\": ";
  append_json_string(j, r.method);
  j += ",\n  \"steps\": ";
  io_detail::append_integer(j, r.steps);
  j += ",\n  \"sim_time\": ";
  append_json_number(j, r.sim_time);
  j += ",\n  \"wall_seconds\": ";
  append_json_number(j, r.wall_seconds);
  j += ",\n  \"ppe_seconds\": ";
  append_json_number(j, r.ppe_seconds);
  j += ",\n  \"seconds_per_particle_step\": ";
  append_json_number(j, r.seconds_per_particle_step);
  j += ",\n  \"frames\": ";
  io_detail::append_integer(j, r.frames);
  j += ",\n  \"particles\": {\"fluid\": ";
  io_detail::append_integer(j, r.fluid);
  j += ", \"wall\": ";
  io_detail::append_integer(j, r.wall);
  j += ", \"dummy\": ";
  io_detail::append_integer(j, r.dummy);
  j += ", \"removed\": ";
  io_detail::append_integer(j, r.removed);
  j += "}";
  if (r.has_stages) {
    j += ",\n  \"stage_seconds\": {\"neighbors\": ";
    append_json_number(j, r.neighbors_seconds);
    j += ", \"operators\": ";
    append_json_number(j, r.operators_seconds);
    j += ", \"ppe_assembly\": ";
    append_json_number(j, r.ppe_assembly_seconds);
    j += ", \"ppe_solve\": ";
    append_json_number(j, r.ppe_solve_seconds);
    j += ", \"output\": ";
    append_json_number(j, r.output_seconds);
    j += "},\n  \"ppe_setups\": ";
    io_detail::append_integer(j, r.ppe_setups);
    static const char* const names[] = {"total", "neighbors", "operators", "ppe_assembly", "ppe_solve", "ppe_iterations"};
    j += ",\n  \"settled_step_seconds\": {";
    for (std::size_t k = 0; k < r.settled.size(); ++k) {
      j += k ? ", \"" : "\"";
      j += names[k];
      j += "\": ";
      append_json_number(j, r.settled[k]);
    }
    j += "}";
  }
  j += "\n}\n";
  return j;
}

void write_run_json(const std::filesystem::path& file, const RunRecord& record) {
  io_detail::write_file_atomically(file, to_json(record));
}

template <int Dim>
void RunJsonObserver<Dim>::on_start(const Simulation<Dim>& sim) {
  RunRecord r;
  r.status = run_status_name(RunStatus::Running);
  r.scene = sim.setup().name;
  r.method = to_string(sim.setup().numerics.method);
  r.steps = sim.step_count();
  r.sim_time = sim.time();
  r.fluid = sim.particles().count(ParticleKind::Fluid);
  r.wall = sim.particles().count(ParticleKind::Wall);
  r.dummy = sim.particles().count(ParticleKind::Dummy);
  write_run_json(file_, r);
}

template <int Dim>
void RunJsonObserver<Dim>::on_step(const Simulation<Dim>&, const StepReport& rep) {
  RunTimings& t = timings_;
  t.neighbors_seconds += rep.seconds_neighbors;
  t.operators_seconds += rep.seconds_operators;
  t.ppe_assembly_seconds += rep.seconds_ppe_assembly;
  t.ppe_solve_seconds += rep.seconds_ppe_solve;
  t.ppe_setups += rep.ppe_setup ? 1 : 0;
  t.step_seconds += rep.seconds_total;
  t.steps.push_back({rep.seconds_total, rep.seconds_neighbors, rep.seconds_operators, rep.seconds_ppe_assembly,
                     rep.seconds_ppe_solve, static_cast<double>(rep.ppe_iterations)});
}

template <int Dim>
void RunJsonObserver<Dim>::on_finish(const Simulation<Dim>& sim, const RunSummary& summary) {
  const RunTimings& t = timings_;
  RunRecord r = make_run_record(sim.setup(), summary);
  r.has_stages = true;
  r.neighbors_seconds = t.neighbors_seconds;
  r.operators_seconds = t.operators_seconds;
  r.ppe_assembly_seconds = t.ppe_assembly_seconds;
  r.ppe_solve_seconds = t.ppe_solve_seconds;
  r.ppe_setups = t.ppe_setups;
  r.output_seconds = std::max(0.0, summary.wall_seconds - t.step_seconds);
  const std::size_t first = t.steps.size() / 2;
  std::vector<double> column;
  for (std::size_t k = 0; k < r.settled.size(); ++k) {
    column.clear();
    for (std::size_t s = first; s < t.steps.size(); ++s) column.push_back(t.steps[s][k]);
    if (column.empty()) continue;
    std::nth_element(column.begin(), column.begin() + static_cast<long>(column.size() / 2), column.end());
    r.settled[k] = column[column.size() / 2];
  }
  write_run_json(file_, r);
}

template class RunJsonObserver<2>;
template class RunJsonObserver<3>;

}  // namespace smps
