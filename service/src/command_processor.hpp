#pragma once
// Turns the bytes of one command into its reply, on the run thread: decodes,
// answers a repeated request id from the cache, and carries out the action
// on the current run. Never throws: whatever goes wrong becomes an error
// reply and the service carries on.
#include <atomic>
#include <memory>
#include <string>
#include <string_view>

#include "publisher.hpp"
#include "reply_cache.hpp"
#include "run_id.hpp"
#include "run_session.hpp"
#include "service_options.hpp"
#include "smps/v1/service.pb.h"

namespace smps::service {

class CommandProcessor {
 public:
  CommandProcessor(const ServiceOptions& options, Publisher& publisher);
  ~CommandProcessor();

  v1::Reply handle(std::string_view bytes);

  RunSession* session() { return session_.get(); }
  const RunSession* session() const { return session_.get(); }
  // Stops the run in progress (service shutdown); the recording is flushed.
  void shut_down();
  // Ends a long Step command early (from another thread, at shutdown).
  void cancel() { cancel_ = true; }

 private:
  v1::Reply execute(const v1::Command& command);
  void start(const v1::Start& start, v1::Reply& reply);
  RunSession& active_session(const char* action);

  const ServiceOptions& options_;
  Publisher& publisher_;
  ReplyCache cache_;
  RunIdGenerator run_ids_;
  std::unique_ptr<RunSession> session_;
  std::atomic<bool> cancel_{false};
};

}  // namespace smps::service
