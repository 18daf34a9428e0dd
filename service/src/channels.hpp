#pragma once
// One LCM channel per message kind, each behind the service's prefix. The
// status, diagnostics and log go out twice: as protobuf (the service's
// clients) and as lcm-gen types on the *_LCM channels (lcm-spy and other
// LCM tools; service/src/lcm_types.hpp).
#include <string>

namespace smps::service {

struct Channels {
  std::string command, reply, status, frame, diag, log;
  std::string status_lcm, diag_lcm, log_lcm;

  static Channels for_prefix(const std::string& prefix) {
    return {prefix + "_COMMAND",    prefix + "_REPLY",    prefix + "_STATUS",  prefix + "_FRAME",
            prefix + "_DIAG",       prefix + "_LOG",      prefix + "_STATUS_LCM", prefix + "_DIAG_LCM",
            prefix + "_LOG_LCM"};
  }
};

}  // namespace smps::service
