#include "io/durable_file.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace drumroll::io {

namespace fs = std::filesystem;

std::string os_error_text(int err) { return std::strerror(err); }

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what, int err) {
  throw WriteError(path + ": " + what + ": " + os_error_text(err));
}

std::string folder_of(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

}  // namespace

void sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(path, "cannot reopen it to flush it to disk", errno);
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) fail(path, "cannot flush it to disk", err);
}

void sync_directory(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail(dir, "cannot open the folder to flush it to disk", errno);
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  // Some file systems cannot fsync a folder (EINVAL): the rename is then as durable as they allow.
  if (rc != 0 && err != EINVAL) fail(dir, "cannot flush the folder to disk", err);
}

void durable_rename(const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0) fail(to, "cannot move " + from + " into place", errno);
  sync_directory(folder_of(to));
}

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, "cannot create " + tmp, errno);
  const auto give_up = [&](const std::string& what, int err) {
    ::close(fd);
    ::unlink(tmp.c_str());
    fail(path, what, err);
  };
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) give_up("cannot write " + tmp, errno);
    if (n == 0) give_up("cannot write " + tmp, ENOSPC);  // a regular file that takes no bytes is full
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) give_up("cannot flush " + tmp + " to disk", errno);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail(path, "cannot close " + tmp, err);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail(path, "cannot move " + tmp + " into place", err);
  }
  sync_directory(folder_of(path));
}

void reserve_space(const std::string& path, std::uint64_t end) {
  char size[32];
  std::snprintf(size, sizeof size, "%.1f MB", static_cast<double>(end) / 1e6);
  rlimit limit{};
  if (getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY && end > limit.rlim_cur)
    fail(path, std::string("no room to grow to ") + size, EFBIG);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) fail(path, "cannot open it to reserve space", errno);
  struct stat st {};
  int rc = ::fstat(fd, &st), err = errno;
  if (rc == 0 && static_cast<std::uint64_t>(st.st_size) < end) {
    rc = ::fallocate(fd, FALLOC_FL_KEEP_SIZE, st.st_size, static_cast<off_t>(end - static_cast<std::uint64_t>(st.st_size)));
    err = errno;
    if (rc != 0 && (err == EOPNOTSUPP || err == ENOSYS)) rc = 0;  // no reservation here: writes may still fail
  }
  ::close(fd);
  if (rc != 0) fail(path, std::string("no room to grow to ") + size, err);
}

void release_reserved_space(const std::string& path) noexcept {
  // Growing by a byte and shrinking back frees the blocks allocated past the end.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) return;
  struct stat st {};
  rlimit limit{};
  if (::fstat(fd, &st) == 0) {
    const bool may_grow = getrlimit(RLIMIT_FSIZE, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY ||
                          static_cast<rlim_t>(st.st_size) + 1 <= limit.rlim_cur;
    if (may_grow && ::ftruncate(fd, st.st_size + 1) == 0 && ::ftruncate(fd, st.st_size) != 0) {
      // only an I/O error gets here; the extra byte then stays
    }
  }
  ::close(fd);
}

}  // namespace drumroll::io
