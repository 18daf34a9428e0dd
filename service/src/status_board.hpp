#pragma once
// The service's latest status, written by the run thread after each step and
// read by the heartbeat, so that a heartbeat goes out on time even while a
// long step is in progress.
#include <functional>
#include <mutex>

#include "smps/v1/service.pb.h"

namespace smps::service {

class StatusBoard {
 public:
  void update(const std::function<void(v1::Status&)>& change) {
    std::lock_guard lock(mutex_);
    change(status_);
  }
  v1::Status read() const {
    std::lock_guard lock(mutex_);
    return status_;
  }

 private:
  mutable std::mutex mutex_;
  v1::Status status_;
};

}  // namespace smps::service
