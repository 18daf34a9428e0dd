#pragma once
// One LCM channel per message kind, each behind the service's prefix.
#include <string>

namespace smps::service {

struct Channels {
  std::string command, reply, status, frame, diag, log;

  static Channels for_prefix(const std::string& prefix) {
    return {prefix + "_COMMAND", prefix + "_REPLY", prefix + "_STATUS",
            prefix + "_FRAME",   prefix + "_DIAG",  prefix + "_LOG"};
  }
};

}  // namespace smps::service
