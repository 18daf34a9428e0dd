#pragma once
// Bus over LCM's C library (udpm://, memq://, file://...).
#include <list>
#include <mutex>
#include <string>

#include "bus.hpp"

typedef struct _lcm_t lcm_t;
typedef struct _lcm_recv_buf_t lcm_recv_buf_t;

namespace smps::service {

class LcmBus final : public Bus {
 public:
  // Throws std::runtime_error if LCM cannot open the URL.
  explicit LcmBus(const std::string& url);
  ~LcmBus() override;
  LcmBus(const LcmBus&) = delete;
  LcmBus& operator=(const LcmBus&) = delete;

  bool publish(const std::string& channel, std::string_view data) override;
  void subscribe(const std::string& channel, MessageHandler handler, int queue_capacity = 0) override;
  bool handle(std::chrono::milliseconds timeout) override;

  const std::string& url() const { return url_; }

 private:
  struct Subscription {
    MessageHandler handler;
  };
  static void dispatch(const lcm_recv_buf_t* rbuf, const char* channel, void* user);

  std::string url_;
  lcm_t* lcm_ = nullptr;
  std::mutex subscribe_mutex_;
  std::list<Subscription> subscriptions_;  // stable addresses for LCM's user pointer
};

}  // namespace smps::service
