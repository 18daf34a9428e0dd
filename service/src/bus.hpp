#pragma once
// The message bus as the service sees it: channels carrying opaque bytes.
// LcmBus is the real one; tests use the same class over LCM's in-process
// memq:// provider, so the service code has one path for both.
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace smps::service {

using MessageHandler = std::function<void(const std::string& channel, std::string_view data)>;

class Bus {
 public:
  virtual ~Bus() = default;
  // Safe from any thread. Returns false if the message could not be sent.
  virtual bool publish(const std::string& channel, std::string_view data) = 0;
  // `channel` is an exact channel name. Handlers run on the thread that
  // calls handle(). `queue_capacity` bounds the messages held between two
  // handle() calls (0: the transport's default).
  virtual void subscribe(const std::string& channel, MessageHandler handler, int queue_capacity = 0) = 0;
  // Dispatches the messages that arrive within `timeout` (at least one
  // wait). Returns false if the transport failed.
  virtual bool handle(std::chrono::milliseconds timeout) = 0;
};

}  // namespace smps::service
