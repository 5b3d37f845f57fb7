#pragma once
// Fault injection for the output tests: a file size limit (RLIMIT_FSIZE) on this process or on a
// child drumroll, whose writes past it then fail with EFBIG ("File too large") as on a full disk;
// SIGXFSZ is ignored so that the write fails instead of the process being killed.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace drumroll::test {

// Limits the size of every file this process writes while it lives.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    old_handler_ = signal(SIGXFSZ, SIG_IGN);
    rlimit r = saved_;
    r.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &r);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    signal(SIGXFSZ, old_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit saved_{};
  sighandler_t old_handler_ = SIG_DFL;
};

struct ChildResult {
  int exit_code = -1;  // -1 if it did not exit normally
  int signal = 0;      // the signal that ended it, if one did
  std::string output;  // stdout and stderr together
};

// Runs DRUMROLL_BINARY with `args`, its file sizes limited to `fsize_limit` bytes if given; its
// output goes to `output_file` (outside any folder it fills) and is returned.
inline ChildResult run_drumroll(const std::vector<std::string>& args, const std::string& output_file,
                                std::optional<rlim_t> fsize_limit = std::nullopt) {
  std::vector<std::string> all = {DRUMROLL_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {  // only async-signal-safe calls until exec
    const int fd = open(output_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) dup2(fd, STDOUT_FILENO), dup2(fd, STDERR_FILENO);
    if (fsize_limit) {
      signal(SIGXFSZ, SIG_IGN);  // stays ignored across exec
      rlimit r{*fsize_limit, *fsize_limit};
      setrlimit(RLIMIT_FSIZE, &r);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  ChildResult r;
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  std::ifstream in(output_file);
  std::stringstream s;
  s << in.rdbuf();
  r.output = s.str();
  return r;
}

inline int count_lines(const std::string& text, const std::string& containing = "") {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line))
    if (line.find(containing) != std::string::npos) ++n;
  return n;
}

}  // namespace drumroll::test
