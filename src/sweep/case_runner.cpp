#include "sweep/case_runner.hpp"

#include <fcntl.h>
#include <omp.h>
#include <spawn.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "restart/checkpoint_file.hpp"
#include "scenario/scenario.hpp"

extern char** environ;

namespace drumroll::sweep {
namespace fs = std::filesystem;

namespace {

nlohmann::json overrides_json(const std::vector<Override>& overrides) {
  nlohmann::json j = nlohmann::json::object();
  for (const Override& o : overrides) j[o.key] = o.value;
  return j;
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nullptr;  // half-written: the case did not finish
  }
}

void write_json_atomically(const std::string& path, const nlohmann::json& j) {
  const std::string tmp = path + ".tmp";
  std::ofstream(tmp) << j.dump(2) << "\n";
  fs::rename(tmp, path);
}

// The last line of the case's log that says what went wrong.
std::string last_error_line(const std::string& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find("error") != std::string::npos || line.find("unstable") != std::string::npos) last = line;
  return last;
}

std::string last_line(const std::string& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace

nlohmann::json finished_result(const Case& c, const std::string& dir) {
  const nlohmann::json r = read_json(dir + "/result.json");
  if (r.is_null() || r.value("status", "") == "interrupted") return nullptr;
  if (r.value("overrides", nlohmann::json()) != overrides_json(c.overrides())) return nullptr;
  return r;
}

namespace {
// A checkpoint this case cannot continue from is moved aside, never deleted: it may hold days of
// computing under overrides changed by mistake, and renamed back it resumes as before.
std::string set_aside(const std::string& path) {
  for (int n = 1;; ++n) {
    const std::string to = path + ".superseded" + (n > 1 ? "." + std::to_string(n) : "");
    if (!fs::exists(to)) {
      fs::rename(path, to);
      return to;
    }
  }
}

// A case stopped with a checkpoint (SIGTERM, or output.checkpoint_every) continues from it when
// the checkpoint is of this case's scenario and of this build (or of any build, with
// `accept_other_build`); one it cannot continue is set aside (`note` says so) and the case starts again. If the case's scenario does not load (a
// typo in the base scenario or a bad value), whose checkpoint it is cannot be told: it stays, and
// the case is started to resume it, so that the run stops on that same error and reports it.
bool resumable(const SweepSpec& spec, const Case& c, const std::string& dir, bool accept_other_build,
               std::string& note) {
  const std::string path = restart::checkpoint_path(dir);
  if (!fs::exists(path)) return false;
  Scenario s;
  try {
    s = load_scenario(spec.base_scenario, c.overrides());
  } catch (const std::exception&) {
    return true;
  }
  try {
    note = restart::check_compatible(restart::read_checkpoint_header(path), path, DRUMROLL_VERSION, s.state_keys,
                                     accept_other_build);
    return true;
  } catch (const restart::CheckpointError& e) {
    std::string why = e.what();
    if (!why.empty() && why.back() == '.') why.pop_back();
    note = why + "; set aside as " + set_aside(path) + ", and the case starts again";
    return false;
  }
}
}  // namespace

CaseJob start_case(const std::string& exe, const SweepSpec& spec, const Case& c, int threads,
                   bool accept_other_build) {
  CaseJob job{c, spec.out_dir + "/" + c.name};
  fs::create_directories(job.dir);
  fs::remove(job.dir + "/result.json");
  const bool resume = resumable(spec, c, job.dir, accept_other_build, job.note);
  nlohmann::json about = {{"case", c.index}, {"sweep", spec.file}, {"base", spec.base_scenario},
                          {"overrides", overrides_json(c.overrides())}};
  if (!job.note.empty()) about[resume ? "checkpoint_of_other_build" : "checkpoint_set_aside"] = job.note;
  write_json_atomically(job.dir + "/case.json", about);
  std::vector<std::string> args = {exe, "run", spec.base_scenario, resume ? "--resume" : "--out", job.dir, "--quiet",
                                   "--threads", std::to_string(threads)};
  for (const Override& o : c.overrides()) args.insert(args.end(), {"--set", o.key + "=" + o.value});
  if (resume && accept_other_build) args.push_back("--accept-other-build");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  const std::string log = job.dir + "/log.txt";
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | (resume ? O_APPEND : O_TRUNC), 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  const int rc = posix_spawn(&job.pid, exe.c_str(), &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (rc != 0) throw std::runtime_error("cannot start " + exe + " for " + c.name + ": " + std::strerror(rc));
  job.started = omp_get_wtime();
  return job;
}

nlohmann::json finish_case(const CaseJob& job, int wait_status) {
  nlohmann::json r;
  r["case"] = job.c.index;
  r["name"] = job.c.name;
  r["overrides"] = overrides_json(job.c.overrides());
  nlohmann::json params = nlohmann::json::object();
  for (const Override& o : job.c.parameters) params[o.key] = o.value;
  r["parameters"] = params;
  r["wall_time_s"] = omp_get_wtime() - job.started;
  const int code = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;
  r["exit_code"] = code;
  const nlohmann::json s = read_json(job.dir + "/summary.json");
  if (WIFSIGNALED(wait_status)) {
    // Killed from outside (the sweep was stopped) or crashed: only SIGINT/SIGTERM mean "redo".
    const int sig = WTERMSIG(wait_status);
    r["status"] = (sig == SIGINT || sig == SIGTERM || sig == SIGKILL) ? "interrupted" : "failed";
    r["message"] = "terminated by signal " + std::to_string(sig);
  } else if (code == 130) {
    // The run caught the signal and stopped itself (while settling it leaves no summary): redo.
    r["status"] = "interrupted";
    r["message"] = last_line(job.dir + "/log.txt");
  } else if (code == 2 || s.is_null()) {
    r["status"] = "failed";
    r["message"] = last_error_line(job.dir + "/log.txt");
  } else {
    r["status"] = s.value("status", "failed");
    r["message"] = s.value("message", "");
  }
  if (!s.is_null()) {
    r["stopping_distance_m"] = s.value("stopping_distance_m", nlohmann::json());
    r["stop_time_s"] = s.value("stop_time_s", nlohmann::json());
    r["rocking_amplitude_m"] = s.value("rocking_amplitude_m", nlohmann::json());
    r["t_end"] = s.value("t_end", nlohmann::json());
    r["particles"] = s.value("particles", nlohmann::json());
    const nlohmann::json e = s.value("energy", nlohmann::json::object());
    for (const char* k : {"dissipated_normal", "dissipated_tangential", "dissipated_total", "tangential_share",
                          "dissipated_rigid", "balance_error", "system_balance_error"})
      r[k] = e.value(k, nlohmann::json());
    r["run_wall_time_s"] = s.value("total_wall_time_s", nlohmann::json());
    // Where the container is at the end: the stopping distance of a run that ends rocking.
    const nlohmann::json c = s.value("container", nlohmann::json::object());
    r["final_x_m"] = c.value("final_x", nlohmann::json());
    r["final_speed"] = c.value("final_speed", nlohmann::json());
  }
  write_json_atomically(job.dir + "/result.json", r);
  return r;
}

}  // namespace drumroll::sweep
