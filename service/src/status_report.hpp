#pragma once
// Fills the status board from the run in progress (or the last one).
#include "run_session.hpp"
#include "status_board.hpp"

namespace smps::service {

// `session` may be null (no run yet).
void report_status(const RunSession* session, StatusBoard& board);

}  // namespace smps::service
