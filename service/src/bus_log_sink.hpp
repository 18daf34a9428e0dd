#pragma once
// An spdlog sink that puts the service's log lines on the LOG channel, so
// that a remote user sees its warnings. Lines go through the Publisher's
// queue: logging never waits for the network.
#include <spdlog/sinks/base_sink.h>

#include <mutex>
#include <string>

#include "publisher.hpp"

namespace smps::service {

class BusLogSink final : public spdlog::sinks::base_sink<std::mutex> {
 public:
  BusLogSink(Publisher& publisher, std::string service_id);
  // Detaches from the publisher (before it goes away).
  void detach();

 protected:
  void sink_it_(const spdlog::details::log_msg& message) override;
  void flush_() override {}

 private:
  Publisher* publisher_;
  std::string service_id_;
};

}  // namespace smps::service
