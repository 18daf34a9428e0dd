#pragma once
// Shared by the service tests: small scenes whose physics the tests can
// predict, a bus that records what is published, and command builders.
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "bus.hpp"
#include "smps/v1/service.pb.h"

namespace smps::service::testing {

inline void set_box(v1::Box* box, double x0, double y0, double x1, double y1) {
  box->mutable_min()->set_x(x0);
  box->mutable_min()->set_y(y0);
  box->mutable_max()->set_x(x1);
  box->mutable_max()->set_y(y1);
}

// An n x n block in free fall, no walls: relative positions stay put, so the
// pressure stays zero and every particle's velocity is g t. (The lattice is
// cell-centred: a box n l0 wide holds n particles across.)
inline v1::Scene falling_block(int n = 6, double end_time = 0.05) {
  v1::Scene scene;
  scene.set_name("falling_block");
  scene.set_spacing(0.01);
  scene.mutable_gravity()->set_y(-9.81);
  scene.mutable_material()->set_kinematic_viscosity(0.0);
  set_box(scene.add_fluid()->mutable_box(), 0, 0, n * 0.01, n * 0.01);
  // Free fall covers g t^2 / 2 = 0.012 m by t = 0.05 s; the domain leaves room.
  set_box(scene.mutable_domain(), -0.1, -0.2, 0.2, 0.2);
  scene.mutable_numerics()->set_max_dt(1e-3);
  scene.mutable_numerics()->set_threads(1);
  scene.mutable_output()->set_end_time(end_time);
  scene.mutable_output()->set_output_interval(0.01);
  scene.mutable_output()->set_frame_format(v1::NONE);
  return scene;
}

// Thrown at 50 m/s with 0.1 m to the domain's edge: it leaves after about
// 2 ms, long before its end time of 1 s.
inline v1::Scene escaping_block() {
  v1::Scene scene = falling_block(4, 1.0);
  scene.set_name("escaping_block");
  scene.mutable_gravity()->set_y(0.0);
  scene.mutable_fluid(0)->mutable_velocity()->mutable_uniform()->set_x(50.0);
  set_box(scene.mutable_domain(), -0.1, -0.1, 0.13, 0.13);
  return scene;
}

// Water 0.1 m deep (10 rows of l0 = 0.01 m) and 0.3 m long between a tank
// and a vertical piston (group "piston", wet face +x at x = 0.1) that the
// tests move.
inline v1::Scene tank_with_piston() {
  v1::Scene scene;
  scene.set_name("piston_tank");
  scene.set_spacing(0.01);
  scene.mutable_gravity()->set_y(-9.81);
  set_box(scene.add_fluid()->mutable_box(), 0.1, 0.0, 0.4, 0.1);
  auto* tank = scene.add_walls();
  tank->set_group("tank");
  set_box(tank->mutable_tank(), 0.0, 0.0, 0.4, 0.3);
  auto* piston = scene.add_walls();
  piston->set_group("piston");
  set_box(piston->mutable_slab(), 0.06, 0.0, 0.1, 0.2);
  piston->set_wet_face(v1::PLUS_X);
  scene.mutable_numerics()->set_threads(1);
  scene.mutable_output()->set_end_time(1.0);
  scene.mutable_output()->set_output_interval(0.01);
  scene.mutable_output()->set_frame_format(v1::NONE);
  return scene;
}

inline v1::Command command(std::uint64_t id, const std::string& client = "test") {
  v1::Command c;
  c.set_request_id(id);
  c.set_client_id(client);
  return c;
}

inline std::string start_bytes(std::uint64_t id, const v1::Scene& scene, bool lockstep = false, bool replace = false) {
  v1::Command c = command(id);
  *c.mutable_start()->mutable_scene() = scene;
  c.mutable_start()->set_lockstep(lockstep);
  c.mutable_start()->set_replace(replace);
  return c.SerializeAsString();
}

inline std::string ping_bytes(std::uint64_t id) {
  v1::Command c = command(id);
  c.mutable_ping();
  return c.SerializeAsString();
}

// A Bus that keeps what is published (and can be slowed down to show that
// the publisher, not the caller, waits).
class RecordingBus final : public Bus {
 public:
  explicit RecordingBus(std::chrono::milliseconds delay = std::chrono::milliseconds(0)) : delay_(delay) {}

  bool publish(const std::string& channel, std::string_view data) override {
    if (delay_.count() > 0) std::this_thread::sleep_for(delay_);
    std::lock_guard lock(mutex_);
    messages_.push_back({channel, std::string(data)});
    published_.notify_all();
    return true;
  }
  void subscribe(const std::string&, MessageHandler, int) override {}
  bool handle(std::chrono::milliseconds timeout) override {
    std::this_thread::sleep_for(timeout);
    return true;
  }

  struct Message {
    std::string channel;
    std::string data;
  };
  std::vector<Message> on(const std::string& channel) const {
    std::lock_guard lock(mutex_);
    std::vector<Message> out;
    for (const auto& m : messages_)
      if (m.channel == channel) out.push_back(m);
    return out;
  }
  std::vector<Message> all() const {
    std::lock_guard lock(mutex_);
    return {messages_.begin(), messages_.end()};
  }
  template <class Proto>
  std::vector<Proto> decoded(const std::string& channel) const {
    std::vector<Proto> out;
    for (const auto& m : on(channel)) out.emplace_back().ParseFromString(m.data);
    return out;
  }

 private:
  std::chrono::milliseconds delay_;
  mutable std::mutex mutex_;
  std::condition_variable published_;
  std::deque<Message> messages_;
};

}  // namespace smps::service::testing
