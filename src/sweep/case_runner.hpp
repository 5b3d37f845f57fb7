#pragma once
// One sweep case as a child process (`drumroll run BASE --set ... --out DIR`), so a case that
// crashes or is refused takes nothing else down. DIR/case.json records what the case is,
// DIR/result.json what came of it; a case with a result for the same overrides is finished.
#include <nlohmann/json.hpp>
#include <string>
#include <sys/types.h>

#include "sweep/sweep_spec.hpp"

namespace drumroll::sweep {

struct CaseJob {
  Case c;
  std::string dir;
  pid_t pid = -1;
  double started = 0;  // wall clock [s]
  std::string note{};  // what became of a checkpoint the case could not continue from, if any
};

// The results row of a finished case, or null if it has not finished (or was interrupted, or ran
// with other overrides).
nlohmann::json finished_result(const Case& c, const std::string& dir);

// Starts the case; `exe` is the drumroll binary. With `accept_other_build` a checkpoint of another
// build of the same scenario is resumed (the case's log and case.json say so) instead of set aside.
CaseJob start_case(const std::string& exe, const SweepSpec& spec, const Case& c, int threads,
                   bool accept_other_build = false);

// Called once the child exited with `wait_status`: writes and returns DIR/result.json.
nlohmann::json finish_case(const CaseJob& job, int wait_status);

}  // namespace drumroll::sweep
