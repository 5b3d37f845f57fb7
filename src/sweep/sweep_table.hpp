#pragma once
// The sweep's results table: one row per case with its parameters and results, as CSV and JSON.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sweep/sweep_spec.hpp"

namespace drumroll::sweep {

// `rows` are the cases' result.json objects (null for a case that has not run).
void write_table(const SweepSpec& spec, const std::vector<Case>& cases, const std::vector<nlohmann::json>& rows);

}  // namespace drumroll::sweep
