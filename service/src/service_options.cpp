#include "service_options.hpp"

#include <unistd.h>

#include <charconv>
#include <string_view>

#include "lcm_url.hpp"

namespace smps::service {
namespace {

constexpr const char* kUsage =
    "usage: smps-service [--lcm-url URL] [--prefix P] [--record DIR] [--max-particles N]\n"
    "                    [--service-id ID] [--log-level LEVEL] [--threads N] [--heartbeat-hz HZ]\n"
    "\n"
    "Runs SMPS simulations on command over LCM. Channels: P_COMMAND, P_REPLY, P_STATUS,\n"
    "P_FRAME, P_DIAG, P_LOG (P defaults to SMPS). The URL defaults to $LCM_DEFAULT_URL or\n"
    "udpm://239.255.76.67:7667?ttl=0, which stays on this host. See docs/SERVICE.md.\n";

template <class T>
bool parse_number(std::string_view text, T& out) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), out);
  return error == std::errc() && end == text.data() + text.size();
}

std::string default_service_id() {
  char host[256] = "host";
  gethostname(host, sizeof host - 1);
  return std::string(host) + ":" + std::to_string(getpid());
}

}  // namespace

ParsedOptions parse_service_options(int argc, const char* const* argv) {
  ServiceOptions options;
  options.lcm_url = default_lcm_url();
  options.service_id = default_service_id();
  auto fail = [](std::string message) { return ParsedOptions{std::nullopt, 2, message + "\n" + kUsage}; };
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "-h" || arg == "--help") return {std::nullopt, 0, kUsage};
    // Every option takes a value, as "--name VALUE" or "--name=VALUE".
    std::string_view name = arg, value;
    if (auto eq = arg.find('='); eq != std::string_view::npos) {
      name = arg.substr(0, eq);
      value = arg.substr(eq + 1);
    } else if (i + 1 < argc) {
      value = argv[++i];
    } else {
      return fail("smps-service: " + std::string(arg) + " needs a value");
    }
    if (name == "--lcm-url") {
      options.lcm_url = value;
    } else if (name == "--prefix") {
      if (value.empty()) return fail("smps-service: --prefix must not be empty");
      options.prefix = value;
    } else if (name == "--record") {
      options.record_root = std::string(value);
    } else if (name == "--max-particles") {
      if (!parse_number(value, options.max_particles) || options.max_particles == 0)
        return fail("smps-service: --max-particles needs a positive whole number, got '" + std::string(value) + "'");
    } else if (name == "--service-id") {
      options.service_id = value;
    } else if (name == "--log-level") {
      options.log_level = value;
    } else if (name == "--threads") {
      if (!parse_number(value, options.threads) || options.threads < 0)
        return fail("smps-service: --threads needs a whole number >= 0, got '" + std::string(value) + "'");
    } else if (name == "--heartbeat-hz") {
      if (!parse_number(value, options.heartbeat_hz) || !(options.heartbeat_hz >= 2.0) ||
          options.heartbeat_hz > 1000.0)
        return fail("smps-service: --heartbeat-hz needs a rate between 2 and 1000, got '" + std::string(value) + "'");
    } else {
      return fail("smps-service: unknown option '" + std::string(name) + "'");
    }
  }
  return {options, 0, {}};
}

}  // namespace smps::service
