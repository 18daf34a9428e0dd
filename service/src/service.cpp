#include "service.hpp"

#include <spdlog/spdlog.h>

namespace smps::service {

Service::Service(const ServiceOptions& options, Bus& bus)
    : options_(options),
      bus_(bus),
      channels_(Channels::for_prefix(options_.prefix)),
      publisher_(bus, channels_),
      heartbeat_(board_, publisher_, options_.service_id,
                 std::chrono::milliseconds(static_cast<long>(1000.0 / options_.heartbeat_hz))),
      processor_(options_, publisher_) {
  // Commands arrive in bursts (a client retrying, a fuzzer); LCM's default
  // of 30 queued messages per subscription would drop some.
  bus_.subscribe(channels_.command, [this](const std::string&, std::string_view data) { on_command(data); }, 10000);
  run_loop_ = std::make_unique<RunLoop>(inbox_, processor_, publisher_, board_, heartbeat_);
}

Service::~Service() { shut_down(); }

void Service::on_command(std::string_view data) {
  if (inbox_.push(std::string(data))) return;
  // The run thread is far behind: refuse at once rather than queue forever.
  v1::Command command;
  v1::Reply reply;
  if (command.ParseFromArray(data.data(), static_cast<int>(data.size()))) {
    reply.set_request_id(command.request_id());
    reply.set_client_id(command.client_id());
  }
  reply.set_service_id(options_.service_id);
  reply.set_code(v1::OVERLOADED);
  reply.set_message("too many commands waiting; try again");
  publisher_.send(channels_.reply, reply);
}

bool Service::run(const std::atomic<bool>& stop_requested) {
  bool ok = true;
  while (!stop_requested && ok) ok = bus_.handle(std::chrono::milliseconds(100));
  if (!ok) spdlog::error("the LCM bus failed; shutting down");
  shut_down();
  return ok;
}

void Service::shut_down() {
  if (shut_down_) return;
  shut_down_ = true;
  run_loop_->stop();  // stops the run, completes its recording, beats once more
  heartbeat_.stop();
  publisher_.stop(std::chrono::milliseconds(3000));
}

}  // namespace smps::service
