#pragma once
// A parameter sweep: a base scenario, overrides every case shares, and the keys to vary (lists or
// ranges). The cases are the Cartesian product of the varied values, in file order (the last key
// varies fastest), so case i names the same parameters on every machine and every rerun.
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
std::vector<Case> expand_cases(const SweepSpec& spec);

}  // namespace drumroll::sweep
