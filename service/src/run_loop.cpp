#include "run_loop.hpp"

#include <spdlog/spdlog.h>

#include "status_report.hpp"

namespace smps::service {

RunLoop::RunLoop(CommandInbox& inbox, CommandProcessor& processor, Publisher& publisher, StatusBoard& board,
                 Heartbeat& heartbeat)
    : inbox_(inbox), processor_(processor), publisher_(publisher), board_(board), heartbeat_(heartbeat),
      thread_([this] { loop(); }) {}

RunLoop::~RunLoop() { stop(); }

void RunLoop::stop() {
  stopping_ = true;
  processor_.cancel();
  inbox_.wake();
  if (thread_.joinable()) thread_.join();
}

void RunLoop::take_command(const std::string& bytes) {
  const v1::Reply reply = processor_.handle(bytes);
  publisher_.send(publisher_.channels().reply, reply);
  if (reply.code() != v1::OK && reply.code() != v1::BUSY)
    spdlog::warn("command {} refused: {}: {}", reply.request_id(), v1::ErrorCode_Name(reply.code()), reply.message());
  after_change();
}

void RunLoop::after_change() {
  const RunSession* session = processor_.session();
  const v1::State state = session ? session->state() : v1::IDLE;
  const bool changed = state != last_state_ || session != last_session_;
  const bool over = session != nullptr && (state == v1::FAILED || state == v1::FINISHED || state == v1::STOPPED);
  // A client that sees the final state has every frame and row of the run
  // already: the run is over, so this wait costs it nothing. (Before the
  // board changes, so that no heartbeat shows the final state early.)
  if (changed && over) publisher_.flush(std::chrono::seconds(2));
  report_status(session, board_);
  if (!changed) return;
  if (over) {
    const auto& summary = session->summary();
    if (state == v1::FAILED)
      spdlog::error("run {} failed at step {}, t = {:g} s: {}", session->run_id(), summary.steps, summary.sim_time,
                    session->reason());
    else
      spdlog::info("run {} {} after {} steps, t = {:g} s, {:.1f} s", session->run_id(),
                   state == v1::FINISHED ? "finished" : "stopped", summary.steps, summary.sim_time,
                   summary.wall_seconds);
  }
  last_state_ = state;
  last_session_ = session;
  heartbeat_.beat();
}

void RunLoop::loop() {
  using std::chrono::milliseconds;
  while (!stopping_) {
    RunSession* session = processor_.session();
    if (session != nullptr && session->free_running()) {
      // Commands are applied between steps; a free run never waits for one.
      while (auto bytes = inbox_.pop(milliseconds(0))) take_command(*bytes);
      session = processor_.session();
      if (session != nullptr && session->free_running()) {
        session->advance();
        after_change();
      }
    } else if (auto bytes = inbox_.pop(milliseconds(200))) {
      take_command(*bytes);
    }
  }
  processor_.shut_down();
  after_change();
}

}  // namespace smps::service
