// Outputs under faults: a run that cannot write (a file size limit, a full disk) stops with one
// message naming the file and the reason and exit code 4, and leaves its last checkpoint and
// run.h5 readable; files are replaced whole or not at all; RunOutput's destructor never throws;
// a run killed with SIGKILL keeps its series up to a few seconds before the kill.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>

#include "io/durable_file.hpp"
#include "io/hdf5_file.hpp"
#include "io/run_output.hpp"
#include "restart/checkpoint_file.hpp"
#include "run/run.hpp"
#include "scenario/scenario.hpp"
#include "support/faults.hpp"

extern char** environ;

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using namespace drumroll;

namespace {

std::string fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("drumroll_wfault_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kStopScene = DRUMROLL_SOURCE_DIR "/scenarios/stop_regression.toml";
// 600 grains with a snapshot every 10 ms (about 0.1 MB each; run.h5 grows by 1.5 MB per 0.1 s)
// and a checkpoint (0.7 MB at first) every 50 ms: a 3 MB limit or disk is reached after the first
// checkpoint.
const std::vector<Override> kSets = {{"particles.count", "600"},          {"container.start_distance", "0.03"},
                                     {"container.rolling_resistance", "1e-3"}, {"stop.end_run", "false"},
                                     {"simulation.t_end", "0.3"},          {"output.snapshot_every", "0.01"},
                                     {"output.checkpoint_every", "0.05"}};

std::vector<std::string> run_args(const std::string& out, const std::vector<Override>& sets) {
  std::vector<std::string> args = {"run", kStopScene, "--out", out, "--quiet", "--threads", "2"};
  for (const Override& o : sets) args.insert(args.end(), {"--set", o.key + "=" + o.value});
  return args;
}

// run.h5 opens, every series column has the same length, and every snapshot reads.
std::size_t check_readable(const std::string& dir) {
  io::H5Handle f = io::open_file(dir + "/run.h5", false);
  io::H5Handle series = io::open_group(f.get(), "series");
  std::size_t rows = 0, cols = 0, n = 0;
  for (const std::string& c : io::member_names(series.get())) {
    INFO(c);
    io::read_doubles(series.get(), c, rows, cols);
    if (c == "t") n = rows;
  }
  for (const std::string& c : io::member_names(series.get())) {
    io::read_doubles(series.get(), c, rows, cols);
    CHECK(rows == n);
  }
  io::H5Handle snaps = io::open_group(f.get(), "snapshots");
  for (const std::string& s : io::member_names(snaps.get())) {
    io::H5Handle g = io::open_group(snaps.get(), s);
    io::read_doubles(g.get(), "position", rows, cols);
  }
  return n;
}

std::vector<double> series_t(const std::string& dir) {
  io::H5Handle f = io::open_file(dir + "/run.h5", false);
  std::size_t rows = 0, cols = 0;
  return io::read_doubles(f.get(), "/series/t", rows, cols);
}

// The error a stopped run reports: one line, naming the file and the reason; nothing from HDF5.
void check_one_message(const std::string& output, const std::string& reason) {
  INFO(output);
  CHECK(test::count_lines(output, "drumroll: error:") == 1);
  CHECK(test::count_lines(output) == 1);
  CHECK_THAT(output, Contains(reason) && Contains("the run stopped at t = "));
  CHECK_THAT(output, !Contains("HDF5-DIAG") && !Contains("infinite loop"));
}

void check_resumes(const std::string& dir) {
  RunOptions o;
  o.quiet = true, o.threads = 2, o.resume_dir = dir;
  REQUIRE(run_scenario(load_scenario(kStopScene, kSets), o).status == RunStatus::Completed);
  // The series goes on from the checkpoint without a gap or a repeated row.
  const std::vector<double> t = series_t(dir);
  REQUIRE(t.size() > 250);
  CHECK(t.back() == Approx(0.3).margin(1e-4));
  for (std::size_t i = 1; i < t.size(); ++i) REQUIRE(t[i] - t[i - 1] == Approx(1e-3).margin(1e-4));
}

// A tmpfs mounted for the test and unmounted after it, where the system allows it (root with
// CAP_SYS_ADMIN, as on the CI machines); elsewhere mounted() is false and the test says so.
class SmallDisk {
 public:
  SmallDisk(const std::string& dir, const std::string& size) : dir_(dir) {
    if (geteuid() != 0) return;
    mounted_ = std::system(("mount -t tmpfs -o size=" + size + " drumroll_test " + dir + " 2>/dev/null").c_str()) == 0;
  }
  ~SmallDisk() {
    // Lazily if a file on it is still open (a failed test), so that it never outlives the test.
    if (mounted_) (void)std::system(("umount " + dir_ + " 2>/dev/null || umount -l " + dir_).c_str());
  }
  bool mounted() const { return mounted_; }
  bool grow(const std::string& size) {
    return std::system(("mount -o remount,size=" + size + " " + dir_).c_str()) == 0;
  }

 private:
  std::string dir_;
  bool mounted_ = false;
};

}  // namespace

TEST_CASE("a run that hits a file size limit stops with one message and exit 4, its checkpoint and run.h5 readable", "[io]") {
  const std::string dir = fresh_dir("fsize");
  const std::string out = dir + "/run";
  const test::ChildResult r = test::run_drumroll(run_args(out, kSets), dir + "/log.txt", 3000000);
  CHECK(r.signal == 0);
  CHECK(r.exit_code == 4);
  check_one_message(r.output, "File too large");
  const restart::Checkpoint c = restart::read_checkpoint(restart::checkpoint_path(out));  // checksums verified
  CHECK(c.header.time >= 0.05 - 1e-4);
  CHECK_THAT(r.output, Contains(out + "/run.h5") &&
                           Contains(restart::checkpoint_path(out) + " (t = " + std::to_string(c.header.time) + " s) resumes it"));
  CHECK(check_readable(out) > 50);
  for (const auto& e : fs::directory_iterator(out)) CHECK(e.path().extension() != ".tmp");
  check_resumes(out);
}

TEST_CASE("a run on a full disk (a small tmpfs) says so, stops with exit 4 and resumes once there is room", "[io]") {
  const fs::path d = fs::temp_directory_path() / "drumroll_wfault_tmpfs";
  (void)std::system(("umount -l " + d.string() + " 2>/dev/null").c_str());  // left by a crashed run
  const std::string dir = fresh_dir("tmpfs");
  SmallDisk disk(dir, "3m");
  if (!disk.mounted()) {
    WARN("no tmpfs could be mounted (needs root with CAP_SYS_ADMIN): the full-disk run is not tested here; "
         "the file size limit test covers the same paths");
    return;
  }
  const std::string out = dir + "/run";
  const test::ChildResult r = test::run_drumroll(run_args(out, kSets), fresh_dir("tmpfs_log") + "/log.txt");
  CHECK(r.exit_code == 4);
  check_one_message(r.output, "No space left on device");
  CHECK(check_readable(out) > 50);
  CHECK(restart::read_checkpoint(restart::checkpoint_path(out)).header.time >= 0.05 - 1e-4);
  REQUIRE(disk.grow("64m"));
  check_resumes(out);
}

TEST_CASE("files are replaced whole or not at all; a failed write names the file and the reason", "[io]") {
  const std::string dir = fresh_dir("atomic");
  const std::string path = dir + "/summary.json";
  io::write_file_atomically(path, "old\n");
  const std::string big(100000, 'x');
  std::string message;
  {
    test::FileSizeLimit limit(4096);
    try {
      io::write_file_atomically(path, big);
    } catch (const io::WriteError& e) {
      message = e.what();
    }
  }
  CHECK_THAT(message, Contains(path) && Contains("File too large"));
  CHECK(slurp(path) == "old\n");
  CHECK_FALSE(fs::exists(path + ".tmp"));
  REQUIRE_THROWS_WITH(io::write_file_atomically(dir + "/no/such/folder/x.csv", "t\n"),
                      Contains(dir + "/no/such/folder/x.csv") && Contains("No such file or directory"));
  io::write_file_atomically(path, big);
  CHECK(slurp(path) == big);
}

TEST_CASE("RunOutput reports a failed write naming run.h5 and its destructor never throws", "[io]") {
  const std::string dir = fresh_dir("destructor");
  const std::vector<std::string> columns = {"t", "e"};
  std::vector<double> row = {0.0, 1.0};
  SECTION("a flush that fails throws WriteError; the destructor after it is quiet") {
    auto out = std::make_unique<io::RunOutput>(dir, columns, std::map<std::string, std::string>{});
    for (int i = 0; i < 20000; ++i) out->append_series(row);
    test::FileSizeLimit limit(fs::file_size(dir + "/run.h5"));
    REQUIRE_THROWS_AS(out->flush(), io::WriteError);
    REQUIRE_THROWS_WITH(out->flush(), Contains(dir + "/run.h5"));
    CHECK_NOTHROW(out.reset());
  }
  SECTION("a destructor whose own close fails is quiet, and run.h5 keeps what its last flush wrote") {
    {
      auto out = std::make_unique<io::RunOutput>(dir, columns, std::map<std::string, std::string>{});
      for (int i = 0; i < 20000; ++i) out->append_series(row);
      test::FileSizeLimit limit(fs::file_size(dir + "/run.h5"));
      CHECK_NOTHROW(out.reset());
    }
    io::H5Handle f = io::open_file(dir + "/run.h5", false);
    CHECK(io::exists(f.get(), "/series/t"));
  }
}

TEST_CASE("a run killed with SIGKILL keeps its series up to a few seconds before the kill", "[io]") {
  const std::string dir = fresh_dir("sigkill"), out = dir + "/run", scene = dir + "/bed.toml";
  // A resting bed that does not end, with no container (whose log fills a buffer, and so
  // flushes, every 4096 steps), no snapshots and no checkpoints: in the few hundred series rows
  // of a few seconds only the wall-clock flush writes run.h5.
  std::ofstream(scene) << R"([simulation]
t_end = 1000
[particles]
count = 200
radius = 0.6e-3
region_min = [-0.003, 0.0, -0.003]
region_max = [0.003, 0.015, 0.003]
settle_time = 0.0
[[wall]]
type = "plane"
normal = [0, 1, 0]
[output]
series_every = 1e-3
progress_every = 0.2
)";
  // One thread: on a loaded machine two threads can crawl at each barrier, the progress lines then far apart.
  std::vector<std::string> args = {DRUMROLL_BINARY, "run", scene, "--out", out, "--threads", "1"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int fds[2];
  REQUIRE(pipe(fds) == 0);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_adddup2(&files, fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&files, fds[0]);
  pid_t pid = 0;
  REQUIRE(posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), environ) == 0);
  posix_spawn_file_actions_destroy(&files);
  close(fds[1]);

  // The progress lines ("  t = 0.1234 / 30 s ...") with the wall time each arrived at.
  using Clock = std::chrono::steady_clock;
  std::vector<std::pair<Clock::time_point, double>> progress;
  const std::regex line_re(R"(^  t = ([0-9.eE+-]+) / )");
  std::string buffer, text;
  std::optional<Clock::time_point> first;
  const Clock::time_point give_up = Clock::now() + std::chrono::seconds(120);
  const double kInterval = 5.0;  // RunOptions::flush_seconds
  // Until the run has been in its time loop for well over a flush interval, with enough progress lines to tell.
  const auto long_enough = [&] {
    return first && Clock::now() - *first > std::chrono::duration<double>(kInterval + 3.5) && progress.size() > 10;
  };
  while (Clock::now() < give_up && !long_enough()) {
    pollfd p{fds[0], POLLIN, 0};
    if (poll(&p, 1, 50) <= 0) continue;
    char chunk[4096];
    const ssize_t n = read(fds[0], chunk, sizeof chunk);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) break;
    buffer.append(chunk, static_cast<std::size_t>(n));
    text.append(chunk, static_cast<std::size_t>(n));
    for (std::size_t nl; (nl = buffer.find('\n')) != std::string::npos; buffer.erase(0, nl + 1)) {
      std::smatch m;
      const std::string line = buffer.substr(0, nl);
      if (std::regex_search(line, m, line_re)) {
        progress.emplace_back(Clock::now(), std::stod(m[1]));
        if (!first) first = Clock::now();
      }
    }
  }
  kill(pid, SIGKILL);
  const Clock::time_point killed = Clock::now();
  int status = 0;
  waitpid(pid, &status, 0);
  close(fds[0]);
  INFO(text);
  REQUIRE(WIFSIGNALED(status));
  REQUIRE(progress.size() > 10);

  // What the run had computed a flush interval (and a second of slack) before the kill is in run.h5.
  const auto before = killed - std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kInterval + 1.0));
  double t_due = -1;
  for (const auto& [at, t] : progress)
    if (at <= before) t_due = t;
  INFO("progress lines: " << progress.size() << ", t " << progress.front().second << " .. " << progress.back().second
                          << " s; computed " << kInterval + 1.0 << " s before the kill: t = " << t_due << " s");
  REQUIRE(t_due > 0);
  const std::size_t rows = check_readable(out);
  const std::vector<double> t = series_t(out);
  REQUIRE(rows == t.size());
  REQUIRE(!t.empty());
  REQUIRE(t.size() < 4096);  // no buffer filled up: the flushes were the clock's
  INFO("run.h5 holds the series to t = " << t.back() << " s");
  CHECK(t.back() >= t_due);
}
