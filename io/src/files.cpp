// Whole-file reads with a size limit, and atomic writes through a temporary file and rename.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "sandfall/io.h"

namespace sandfall::io {
namespace {

std::string Reason() {
  return std::strerror(errno);
}

}  // namespace

std::vector<uint8_t> ReadFile(const std::string& path, size_t limit) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw Error(Error::Kind::kInput, path + ": cannot open: " + Reason());
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw Error(Error::Kind::kInput, path + ": not a regular file");
  }
  if (static_cast<uint64_t>(st.st_size) > limit) {
    ::close(fd);
    throw Error(Error::Kind::kInput, path + ": file is too large (" + std::to_string(st.st_size) +
                                         " bytes, at most " + std::to_string(limit) + ")");
  }
  std::vector<uint8_t> bytes(static_cast<size_t>(st.st_size));
  size_t got = 0;
  while (got < bytes.size()) {
    ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      throw Error(Error::Kind::kInput,
                  path + ": read failed: " + (n < 0 ? Reason() : "file shrank"));
    }
    got += static_cast<size_t>(n);
  }
  ::close(fd);
  return bytes;
}

void WriteFileAtomic(const std::string& path, std::span<const uint8_t> bytes) {
  std::string dir = ".";
  if (size_t slash = path.find_last_of('/'); slash != std::string::npos)
    dir = slash == 0 ? "/" : path.substr(0, slash);
  std::string base =
      path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  if (base.empty()) throw Error(Error::Kind::kInput, path + ": not a file name");
  std::string tmp = dir + "/." + base + ".tmp.XXXXXX";
  std::vector<char> name(tmp.begin(), tmp.end());
  name.push_back('\0');
  int fd = ::mkstemp(name.data());
  if (fd < 0) throw Error(Error::Kind::kSystem, path + ": cannot write: " + Reason());
  auto fail = [&](const std::string& what) {
    std::string reason = Reason();
    ::close(fd);
    ::unlink(name.data());
    throw Error(Error::Kind::kSystem, path + ": " + what + ": " + reason);
  };
  // For the crash test only: SANDFALL_TEST_CRASH_AFTER=N kills the process once N bytes of a
  // file are written, as a power cut would.
  static const long long crash_after = [] {
    const char* v = std::getenv("SANDFALL_TEST_CRASH_AFTER");
    return v ? std::atoll(v) : -1LL;
  }();
  size_t done = 0;
  while (done < bytes.size()) {
    size_t chunk = std::min<size_t>(bytes.size() - done, 1 << 16);
    if (crash_after >= 0 && static_cast<long long>(done + chunk) > crash_after)
      chunk = static_cast<size_t>(std::max(0LL, crash_after - static_cast<long long>(done)));
    ssize_t n = chunk ? ::write(fd, bytes.data() + done, chunk) : 0;
    if (crash_after >= 0 && static_cast<long long>(done) + n >= crash_after) ::_exit(86);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("write failed");
    done += static_cast<size_t>(n);
  }
  ::fchmod(fd, 0644);
  if (::fsync(fd) != 0) fail("flush failed");
  if (::close(fd) != 0) {
    std::string reason = Reason();
    ::unlink(name.data());
    throw Error(Error::Kind::kSystem, path + ": close failed: " + reason);
  }
  if (::rename(name.data(), path.c_str()) != 0) {
    std::string reason = Reason();
    ::unlink(name.data());
    throw Error(Error::Kind::kSystem, path + ": cannot replace: " + reason);
  }
}

}  // namespace sandfall::io
