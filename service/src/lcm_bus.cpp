#include "lcm_bus.hpp"

#include <lcm/lcm.h>

#include <cerrno>
#include <stdexcept>

namespace smps::service {

LcmBus::LcmBus(const std::string& url) : url_(url) {
  lcm_ = lcm_create(url.c_str());
  if (lcm_ == nullptr) throw std::runtime_error("cannot open LCM at '" + url + "'");
}

LcmBus::~LcmBus() {
  if (lcm_ != nullptr) lcm_destroy(lcm_);
}

bool LcmBus::publish(const std::string& channel, std::string_view data) {
  return lcm_publish(lcm_, channel.c_str(), data.data(), static_cast<unsigned>(data.size())) == 0;
}

void LcmBus::subscribe(const std::string& channel, MessageHandler handler, int queue_capacity) {
  std::lock_guard lock(subscribe_mutex_);
  auto& subscription = subscriptions_.emplace_back(Subscription{std::move(handler)});
  // LCM subscribes by (anchored) regular expression; escaping makes the name
  // match itself only.
  std::string pattern;
  for (char c : channel) {
    if (std::string_view("\\^$.|?*+()[]{}").find(c) != std::string_view::npos) pattern += '\\';
    pattern += c;
  }
  lcm_subscription_t* handle = lcm_subscribe(lcm_, pattern.c_str(), &LcmBus::dispatch, &subscription);
  if (handle == nullptr) throw std::runtime_error("cannot subscribe to LCM channel '" + channel + "'");
  if (queue_capacity > 0) lcm_subscription_set_queue_capacity(handle, queue_capacity);
}

bool LcmBus::handle(std::chrono::milliseconds timeout) {
  const int status = lcm_handle_timeout(lcm_, static_cast<int>(timeout.count()));
  if (status < 0) return errno == EINTR;  // a signal (SIGTERM) is not a failure of the bus
  // Drain what is already waiting without blocking again.
  while (status > 0 && lcm_handle_timeout(lcm_, 0) > 0) {
  }
  return true;
}

void LcmBus::dispatch(const lcm_recv_buf_t* rbuf, const char* channel, void* user) {
  auto* subscription = static_cast<Subscription*>(user);
  // An exception must not unwind through LCM's C frames.
  try {
    subscription->handler(channel, std::string_view(static_cast<const char*>(rbuf->data), rbuf->data_size));
  } catch (...) {
  }
}

}  // namespace smps::service
