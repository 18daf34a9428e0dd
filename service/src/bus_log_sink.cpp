#include "bus_log_sink.hpp"

#include <chrono>

#include "lcm_types.hpp"
#include "smps/v1/service.pb.h"
#include "utf8_text.hpp"

namespace smps::service {
namespace {
constexpr std::size_t kMaxLineBytes = 4096;
}  // namespace

BusLogSink::BusLogSink(Publisher& publisher, std::string service_id)
    : publisher_(&publisher), service_id_(std::move(service_id)) {}

void BusLogSink::detach() {
  std::lock_guard lock(mutex_);
  publisher_ = nullptr;
}

void BusLogSink::sink_it_(const spdlog::details::log_msg& message) {
  if (publisher_ == nullptr) return;
  v1::LogLine line;
  line.set_service_id(service_id_);
  line.set_timestamp_us(
      std::chrono::duration_cast<std::chrono::microseconds>(message.time.time_since_epoch()).count());
  const auto level = spdlog::level::to_string_view(message.level);
  line.set_level(level.data(), level.size());
  // Log lines quote what commands sent: UTF-8 and bounded on the bus.
  std::string text = valid_utf8(std::string_view(message.payload.data(), message.payload.size()));
  if (text.size() > kMaxLineBytes) text = valid_utf8(text.substr(0, kMaxLineBytes)) + " ...";
  line.set_message(text);
  publisher_->send(publisher_->channels().log, line);
  publisher_->send_bytes(publisher_->channels().log_lcm, lcm_log(line));
}

}  // namespace smps::service
