#include "heartbeat.hpp"

#include "lcm_types.hpp"

namespace smps::service {

Heartbeat::Heartbeat(StatusBoard& board, Publisher& publisher, std::string service_id,
                     std::chrono::milliseconds period, std::uint64_t instance, std::int64_t started_us)
    : board_(board),
      publisher_(publisher),
      service_id_(std::move(service_id)),
      period_(period),
      instance_(instance),
      started_us_(started_us),
      thread_([this] { loop(); }) {}

Heartbeat::~Heartbeat() { stop(); }

void Heartbeat::beat() {
  std::lock_guard order(beat_mutex_);
  v1::Status status = board_.read();
  const auto stats = publisher_.stats();
  status.set_service_id(service_id_);
  status.set_instance(instance_);
  status.set_started_us(started_us_);
  status.set_sequence(++sequence_);
  status.set_timestamp_us(std::chrono::duration_cast<std::chrono::microseconds>(
                              std::chrono::system_clock::now().time_since_epoch())
                              .count());
  const bool this_run = !status.run_id().empty() && stats.run_id == status.run_id();
  status.set_frames_published(this_run ? stats.run_frames_published : 0);
  status.set_frames_dropped(this_run ? stats.run_frames_dropped : 0);
  publisher_.send(publisher_.channels().status, status);
  publisher_.send_bytes(publisher_.channels().status_lcm, lcm_status(status));
}

void Heartbeat::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void Heartbeat::loop() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    lock.unlock();
    beat();
    lock.lock();
    wake_.wait_for(lock, period_, [this] { return stopping_; });
  }
}

}  // namespace smps::service
