#include "sweep/sweep.hpp"

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <sys/wait.h>
#include <thread>

#include "scenario/input_error.hpp"
#include "sweep/case_runner.hpp"
#include "sweep/sweep_table.hpp"

namespace drumroll::sweep {
namespace fs = std::filesystem;

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int sig) { g_stop = sig; }

// SIGINT/SIGTERM interrupt waitpid (no SA_RESTART) so the sweep can stop its children cleanly.
struct StopSignals {
  struct sigaction old_int{}, old_term{};
  StopSignals() {
    struct sigaction sa{};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
  }
};

int cores() { return std::max(1u, std::thread::hardware_concurrency()); }

// Cases are independent, so one single-threaded case per core is the most efficient use of a
// machine (no OpenMP overhead, no shared memory bandwidth between threads of one case); only
// when there are fewer cases than cores do the cases get several threads each.
void divide_threads(const SweepSpec& spec, const SweepOptions& o, std::size_t pending, int cores_for_me,
                    int& parallel, int& threads) {
  parallel = spec.parallel > 0 ? spec.parallel : std::max(1, std::min(cores_for_me, static_cast<int>(pending)));
  threads = o.threads_per_case > 0 ? o.threads_per_case
            : spec.threads_per_case > 0 ? spec.threads_per_case
                                        : std::max(1, cores_for_me / parallel);
}

// Runs `todo` with at most `parallel` children at once; returns false if a signal stopped it.
bool run_pool(const SweepSpec& spec, const SweepOptions& o, std::vector<Case> todo, int parallel, int threads,
              std::map<int, nlohmann::json>& rows, std::ostream& log) {
  StopSignals guard;
  std::map<pid_t, CaseJob> running;
  std::size_t next = 0;
  bool stopping = false;
  while (next < todo.size() || !running.empty()) {
    while (!g_stop && next < todo.size() && static_cast<int>(running.size()) < parallel) {
      CaseJob job = start_case(o.exe, spec, todo[next++], threads, o.accept_other_build);
      log << "sweep: started " << job.c.name << " (" << threads << " thread" << (threads > 1 ? "s" : "") << ")";
      for (const Override& p : job.c.parameters) log << " " << p.key << "=" << p.value;
      log << std::endl;
      if (!job.note.empty()) log << "sweep: " << job.c.name << ": " << job.note << std::endl;
      running.emplace(job.pid, job);
    }
    if (running.empty()) break;
    if (g_stop && !stopping) {
      stopping = true;
      for (auto& [child, job] : running) kill(child, SIGTERM);  // they write their state and exit
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) continue;  // EINTR: a stop signal; the children are told above
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const nlohmann::json r = finish_case(it->second, status);
    log << "sweep: " << it->second.c.name << " " << r["status"].get<std::string>();
    if (r.contains("stopping_distance_m") && r["stopping_distance_m"].is_number())
      log << ", stopping distance " << r["stopping_distance_m"].get<double>() << " m";
    log << ", " << r["wall_time_s"].get<double>() << " s" << std::endl;
    rows[it->second.c.index] = r;
    running.erase(it);
  }
  return !g_stop;
}

std::string plot_script() {
#ifdef DRUMROLL_PLOT_SWEEP
  if (fs::exists(DRUMROLL_PLOT_SWEEP)) return DRUMROLL_PLOT_SWEEP;
#endif
  return "";
}

void plot(const SweepSpec& spec, std::ostream& log) {
  const std::string script = plot_script();
  const std::string cmd = "/usr/bin/python3 " + script + " " + spec.out_dir;
  if (script.empty() || !fs::exists("/usr/bin/python3")) {
    log << "sweep: no plot (needs /usr/bin/python3 and validation/plot_sweep.py)\n";
    return;
  }
  if (std::system((cmd + " >/dev/null 2>&1").c_str()) == 0)
    log << "sweep: plot " << spec.out_dir << "/sweep_stopping_distance.png\n";
  else
    log << "sweep: the plot failed; run " << cmd << "\n";
}

}  // namespace

int run_sweep(const SweepSpec& spec, const SweepOptions& o, const Ranks& ranks, std::ostream& log) {
  const std::vector<Case> cases = expand_cases(spec);
  if (o.only_case && (*o.only_case < 0 || *o.only_case >= static_cast<int>(cases.size())))
    throw InputError(spec.file + ": --case " + std::to_string(*o.only_case) + ": the sweep has cases 0.." +
                     std::to_string(cases.size() - 1));
  // This rank's share: case i goes to rank i mod size (a static split every rank computes alike).
  std::map<int, nlohmann::json> rows;
  std::vector<Case> todo;
  for (const Case& c : cases) {
    if (c.index % ranks.size() != ranks.rank()) continue;
    if (o.only_case && c.index != *o.only_case) continue;
    nlohmann::json done = finished_result(c, spec.out_dir + "/" + c.name);
    if (!done.is_null()) rows[c.index] = done;
    else if (!o.table_only) todo.push_back(c);
  }
  if (ranks.rank() == 0)
    log << "sweep " << spec.name << ": " << cases.size() << " cases in " << spec.out_dir << ", " << ranks.size()
        << " rank" << (ranks.size() > 1 ? "s" : "") << std::endl;
  if (!rows.empty()) log << "sweep: rank " << ranks.rank() << " skips " << rows.size() << " finished case(s)" << std::endl;

  int parallel = 1, threads = 1;
  divide_threads(spec, o, todo.size(), std::max(1, cores() / ranks.local_size()), parallel, threads);
  const bool completed = run_pool(spec, o, todo, parallel, threads, rows, log);

  // Rank 0 gathers every rank's rows (over MPI: no shared file system needed) and writes the table.
  nlohmann::json mine = nlohmann::json::array();
  for (const auto& [index, r] : rows) mine.push_back(r);
  const std::vector<std::string> gathered = ranks.gather(mine.dump());
  if (ranks.rank() == 0 && !o.only_case) {
    std::vector<nlohmann::json> table(cases.size());
    for (const std::string& text : gathered)
      for (const nlohmann::json& r : nlohmann::json::parse(text)) table[r["case"].get<std::size_t>()] = r;
    // Cases finished elsewhere (other Slurm tasks) are read from their folders.
    for (const Case& c : cases)
      if (table[static_cast<std::size_t>(c.index)].is_null()) table[static_cast<std::size_t>(c.index)] = finished_result(c, spec.out_dir + "/" + c.name);
    write_table(spec, cases, table);
    log << "sweep: table " << spec.out_dir << "/sweep.csv and sweep.json" << std::endl;
    plot(spec, log);
  }
  return completed ? 0 : 130;
}

void emit_slurm(const SweepSpec& spec, const std::string& exe, std::ostream& log) {
  const std::size_t n = expand_cases(spec).size();
  const int threads = spec.threads_per_case > 0 ? spec.threads_per_case : 2;
  const std::string sweep = fs::absolute(spec.file).string(), out = fs::absolute(spec.out_dir).string();
  fs::create_directories(out);
  std::ofstream a(out + "/sweep.slurm");
  a << "#!/bin/bash\n"
    << "# drumroll sweep " << spec.name << ": one Slurm array task per case (" << n << " cases).\n"
    << "# Submit: jobid=$(sbatch --parsable " << out << "/sweep.slurm)\n"
    << "#         sbatch --dependency=afterany:$jobid " << out << "/sweep_table.slurm\n"
    << "#SBATCH --job-name=drumroll-" << spec.name << "\n"
    << "#SBATCH --array=0-" << n - 1 << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << threads << "\n"
    << "#SBATCH --output=" << out << "/slurm-%A_%a.log\n"
    << "export OMP_NUM_THREADS=$SLURM_CPUS_PER_TASK\n"
    << "cd " << fs::current_path().string() << "\n"
    << exe << " sweep " << sweep << " --case $SLURM_ARRAY_TASK_ID --threads $SLURM_CPUS_PER_TASK\n";
  std::ofstream t(out + "/sweep_table.slurm");
  t << "#!/bin/bash\n"
    << "# Gathers the table of sweep " << spec.name << " once the array has finished.\n"
    << "#SBATCH --job-name=drumroll-" << spec.name << "-table\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --output=" << out << "/slurm-table-%j.log\n"
    << "cd " << fs::current_path().string() << "\n"
    << exe << " sweep " << sweep << " --table\n";
  log << "wrote " << out << "/sweep.slurm (" << n << " array tasks) and " << out << "/sweep_table.slurm\n";
}

}  // namespace drumroll::sweep
