// smps-service: runs SMPS simulations on command over LCM (docs/SERVICE.md).
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>

#include "bus_log_sink.hpp"
#include "lcm_bus.hpp"
#include "lcm_url.hpp"
#include "service.hpp"
#include "service_options.hpp"

namespace {

std::atomic<bool> stop_requested{false};

extern "C" void request_stop(int) { stop_requested = true; }

void install_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = request_stop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace smps::service;
  const ParsedOptions parsed = parse_service_options(argc, argv);
  if (!parsed.options) {
    std::fputs(parsed.message.c_str(), parsed.exit_code == 0 ? stdout : stderr);
    return parsed.exit_code;
  }
  const ServiceOptions& options = *parsed.options;
  install_signal_handlers();

  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  auto logger = std::make_shared<spdlog::logger>("smps-service", console);
  logger->set_level(spdlog::level::from_str(options.log_level));
  spdlog::set_default_logger(logger);

  try {
    LcmBus bus(with_receive_buffer(options.lcm_url));
    Service service(options, bus);
    auto bus_sink = std::make_shared<BusLogSink>(service.publisher(), options.service_id);
    logger->sinks().push_back(bus_sink);
    spdlog::info("smps-service {} listening on {} (channels {}_*), max {} particles{}", options.service_id, bus.url(),
                 options.prefix, options.max_particles,
                 options.record_root ? ", recording into " + *options.record_root : "");
    const bool ok = service.run(stop_requested);
    bus_sink->detach();
    spdlog::info("smps-service stopped");
    return ok ? 0 : 1;
  } catch (const std::exception& error) {
    spdlog::critical("smps-service: {}", error.what());
    return 1;
  }
}
