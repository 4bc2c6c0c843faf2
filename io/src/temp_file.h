// A temporary file beside an output, renamed over it when complete: removed if anything fails,
// if the process is stopped by SIGINT, SIGTERM or SIGHUP, or (left by a process killed outright)
// by the next write into the same folder.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace sandfall::io::detail {

class TempFile {
 public:
  /// Creates `.NAME.tmp.XXXXXX` beside `target`, first removing stale ones of ours from that
  /// folder; throws Error.
  explicit TempFile(const std::string& target);
  /// Removes the temporary unless it was put in place.
  ~TempFile();
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  /// Writes all of `bytes` at the end; throws Error.
  void Write(std::span<const uint8_t> bytes);
  /// Bytes written so far.
  uint64_t Size() const { return written_; }
  /// Flushes the file to disk, closes it and renames it over the target; throws Error.
  void Commit();

 private:
  [[noreturn]] void Fail(const std::string& what);
  void Remove();

  std::string target_, path_;
  int fd_ = -1;
  int slot_ = -1;  // where a signal handler finds the path
  uint64_t written_ = 0;
};

}  // namespace sandfall::io::detail
