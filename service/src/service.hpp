#pragma once
// smps-service put together: the bus, the publisher thread, the heartbeat,
// the run thread and the command inbox. The thread that calls run() handles
// the bus: it only moves received commands into the inbox, so it stays
// responsive however long a step takes.
#include <atomic>
#include <memory>

#include "bus.hpp"
#include "channels.hpp"
#include "command_inbox.hpp"
#include "command_processor.hpp"
#include "heartbeat.hpp"
#include "publisher.hpp"
#include "run_loop.hpp"
#include "service_options.hpp"
#include "status_board.hpp"

namespace smps::service {

class Service {
 public:
  Service(const ServiceOptions& options, Bus& bus);
  ~Service();
  Service(const Service&) = delete;
  Service& operator=(const Service&) = delete;

  // Handles the bus until `stop_requested` becomes true (a signal), then
  // shuts down: the run is stopped, its recording completed, and what is
  // queued is published. Returns false if the bus failed.
  bool run(const std::atomic<bool>& stop_requested);
  void shut_down();

  const Channels& channels() const { return channels_; }
  Publisher& publisher() { return publisher_; }

 private:
  void on_command(std::string_view data);

  ServiceOptions options_;
  Bus& bus_;
  Channels channels_;
  Publisher publisher_;
  StatusBoard board_;
  Heartbeat heartbeat_;
  CommandInbox inbox_;
  CommandProcessor processor_;
  std::unique_ptr<RunLoop> run_loop_;
  bool shut_down_ = false;
};

}  // namespace smps::service
