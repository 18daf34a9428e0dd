#pragma once
// The status, diagnostics and log messages as lcm-gen types
// (messages/lcm/*.lcm), published on P_STATUS_LCM, P_DIAG_LCM and P_LOG_LCM
// beside their protobuf on P_STATUS, P_DIAG and P_LOG, so that lcm-spy (with
// the types' jar on its classpath, scripts/smps-spy) and LCM tools without
// protobuf decode them. Each returns the encoded bytes (fingerprint first).
#include <string>

#include "smps/v1/service.pb.h"

namespace smps::service {

std::string lcm_status(const v1::Status& status);
std::string lcm_diagnostics(const v1::DiagnosticsRow& row);
std::string lcm_log(const v1::LogLine& line);

}  // namespace smps::service
