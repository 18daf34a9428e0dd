#pragma once
// Commands received from the bus, waiting for the run thread, which applies
// them between steps. Bounded: past the bound a command is refused at once
// (OVERLOADED) rather than queued without limit.
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <string>

namespace smps::service {

class CommandInbox {
 public:
  explicit CommandInbox(std::size_t capacity = 10000) : capacity_(capacity) {}

  // False when full.
  bool push(std::string bytes) {
    {
      std::lock_guard lock(mutex_);
      if (queue_.size() >= capacity_) return false;
      queue_.push_back(std::move(bytes));
    }
    ready_.notify_one();
    return true;
  }

  // The next command, waiting up to `timeout` for one.
  std::optional<std::string> pop(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    if (!ready_.wait_for(lock, timeout, [this] { return !queue_.empty() || woken_; })) return std::nullopt;
    woken_ = false;
    if (queue_.empty()) return std::nullopt;
    std::string bytes = std::move(queue_.front());
    queue_.pop_front();
    return bytes;
  }

  // Ends a pop() that is waiting (shutdown).
  void wake() {
    {
      std::lock_guard lock(mutex_);
      woken_ = true;
    }
    ready_.notify_all();
  }

 private:
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::string> queue_;
  bool woken_ = false;
};

}  // namespace smps::service
