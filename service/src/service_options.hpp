#pragma once
// smps-service's command line.
#include <cstddef>
#include <optional>
#include <string>

namespace smps::service {

struct ServiceOptions {
  std::string lcm_url;             // default: LCM_DEFAULT_URL or udpm on the host
  std::string prefix = "SMPS";
  std::optional<std::string> record_root;  // --record DIR: each run in DIR/<run id>
  std::size_t max_particles = 500000;
  std::string service_id;          // default: <host>:<pid>
  std::string log_level = "info";
  int threads = 0;                 // OpenMP threads for the runs; 0 = the scene's or OpenMP's default
  double heartbeat_hz = 4.0;
};

struct ParsedOptions {
  std::optional<ServiceOptions> options;  // empty: exit with `exit_code`
  int exit_code = 0;
  std::string message;  // usage or error text
};

ParsedOptions parse_service_options(int argc, const char* const* argv);

}  // namespace smps::service
