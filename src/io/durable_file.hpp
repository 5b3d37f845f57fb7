#pragma once
// Files that are either all there or not replaced: written to PATH.tmp with every write checked,
// flushed to disk (fsync), renamed over PATH and the folder flushed, so a crash or a full disk
// never leaves a half-written file under the real name.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace drumroll::io {

// An output file could not be written (full disk, quota, file size limit, I/O error): the
// message names the file and the operating system's reason.
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "No space left on device" and the like, for errno `err`.
std::string os_error_text(int err);

// Replaces `path` with `content` atomically; throws WriteError naming `path` (the temporary file
// is removed again).
void write_file_atomically(const std::string& path, const std::string& content);

// fsync of a file, and of a folder (which makes a rename inside it durable); throw WriteError.
void sync_file(const std::string& path);
void sync_directory(const std::string& dir);

// Renames `from` over `to` and flushes the folder of `to`; throws WriteError.
void durable_rename(const std::string& from, const std::string& to);

// Makes sure the file at `path` can grow to `end` bytes before anything is written there: its
// disk blocks are allocated ahead without changing its size (fallocate, KEEP_SIZE; skipped
// where the file system cannot) and the process's file size limit is checked. Throws
// WriteError ("No space left on device", "Disk quota exceeded", "File too large") when it
// cannot, so a writer can stop between two complete writes instead of failing halfway.
void reserve_space(const std::string& path, std::uint64_t end);
// Frees blocks reserved past the end of the file (best effort, never throws).
void release_reserved_space(const std::string& path) noexcept;

}  // namespace drumroll::io
