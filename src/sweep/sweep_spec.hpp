#pragma once
// A parameter sweep: a base scenario, overrides every case shares, linked cases (several keys
// changing together, e.g. grain count and size at a fixed fill mass) and the keys to vary (lists
// or ranges). The cases are the Cartesian product of the varied values, keys in sorted order (as
// TOML tables are unordered) with the last key varying fastest, so case i names the same
// parameters on every machine and every rerun.
#include <string>
#include <vector>

#include "scenario/scenario.hpp"

namespace drumroll::sweep {

struct Parameter {
  std::string key;                  // dotted scenario key, e.g. "contact.friction"
  std::vector<std::string> values;  // TOML literals, passed on as --set key=value
};

struct SweepSpec {
  std::string file;           // the sweep file
  std::string name;           // its stem
  std::string base_scenario;  // resolved path
  std::string out_dir;        // one folder per case inside
  std::vector<Override> fixed;
  std::vector<std::vector<Override>> linked;  // [[case]] tables: values that change together
  std::vector<Parameter> vary;
  int parallel = 0;           // cases at once on this machine (0: from the core count)
  int threads_per_case = 0;   // OpenMP threads of each case (0: cores / parallel)
};

struct Case {
  int index = 0;
  std::string name;                  // case_0007
  std::vector<Override> fixed;       // the sweep's [set]
  std::vector<Override> parameters;  // the varied values of this case
  std::vector<Override> overrides() const;  // what `drumroll run` gets: fixed, then parameters
};

// Throws InputError naming the file and key for bad input.
SweepSpec load_sweep(const std::string& file);
// Each [[case]] (or none) times the product of [vary]; the [vary] values change fastest.
std::vector<Case> expand_cases(const SweepSpec& spec);
// The keys that differ between cases: those of the [[case]] tables, then those of [vary].
std::vector<std::string> parameter_keys(const SweepSpec& spec);

}  // namespace drumroll::sweep
