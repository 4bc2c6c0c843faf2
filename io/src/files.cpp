// Whole-file reads with a size limit, and atomic writes through a temporary file and rename:
// temporaries removed on failure, on SIGINT, SIGTERM and SIGHUP, and when found stale.
#include <dirent.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "sandfall/io.h"
#include "temp_file.h"

namespace sandfall::io {
namespace {

std::string Reason() {
  return std::strerror(errno);
}

// [SECTION] Temporaries a signal handler removes
//
// A handler may not allocate or lock, so the paths of the temporaries being written sit in
// fixed buffers. A slot is free (0), being filled (1), or holds a path to remove (2).

constexpr int kSlots = 8;
struct Slot {
  std::atomic<int> state{0};
  char path[PATH_MAX];
};
Slot g_slots[kSlots];

int Arm(const std::string& path) {
  if (path.size() >= PATH_MAX) return -1;  // too long to be opened anyway
  for (int i = 0; i < kSlots; ++i) {
    int free = 0;
    if (!g_slots[i].state.compare_exchange_strong(free, 1)) continue;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].state.store(2);
    return i;
  }
  return -1;  // more temporaries at once than slots: these are left to the stale sweep
}

void Disarm(int slot) {
  if (slot >= 0) g_slots[slot].state.store(0);
}

void RemoveTemporariesAndEnd(int sig) {
  const int saved = errno;
  for (Slot& s : g_slots)
    if (s.state.load() == 2) ::unlink(s.path);
  errno = saved;
  // Then the signal's own default action: the process ends as it would have without us.
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

// [SECTION] Stale temporaries
//
// SIGKILL (or a power cut) cannot be caught, so a temporary can be left behind. The next write
// into the same folder removes those that are surely ours and surely abandoned: named
// `.NAME.tmp.XXXXXX`, a regular file of this user, last changed before this process started,
// empty or beginning as a file of ours does, and not locked (a writer holds a lock on its
// temporary until it is renamed, and the lock goes with the process).

const timespec kRunStart = [] {
  timespec t{};
  ::clock_gettime(CLOCK_REALTIME, &t);
  return t;
}();

bool NamedLikeOurs(std::string_view name) {
  constexpr std::string_view kTmp = ".tmp.";
  if (name.size() < 1 + 1 + kTmp.size() + 6 || name[0] != '.') return false;
  const std::string_view suffix = name.substr(name.size() - 6);
  if (name.substr(name.size() - 6 - kTmp.size(), kTmp.size()) != kTmp) return false;
  return std::all_of(suffix.begin(), suffix.end(), [](char c) {
    return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
  });
}

bool BeginsLikeOurs(int fd, off_t size) {
  if (size == 0) return true;
  char head[16] = {};
  const ssize_t n = ::pread(fd, head, sizeof head, 0);
  if (n <= 0) return false;
  const std::string_view h(head, static_cast<size_t>(n));
  for (std::string_view magic : {std::string_view("\x89PNG"), std::string_view("SANDFALL"),
                                 std::string_view("GIF89a"), std::string_view("sandfall-replay")})
    if (h.substr(0, magic.size()) == magic.substr(0, std::min(magic.size(), h.size()))) return true;
  return false;
}

bool Before(const timespec& a, const timespec& b) {
  return a.tv_sec < b.tv_sec || (a.tv_sec == b.tv_sec && a.tv_nsec < b.tv_nsec);
}

void RemoveStaleTemporaries(const std::string& dir) {
  DIR* d = ::opendir(dir.c_str());
  if (!d) return;
  const int dfd = ::dirfd(d);
  while (const dirent* e = ::readdir(d)) {
    if (!NamedLikeOurs(e->d_name)) continue;
    const int fd =
        ::openat(dfd, e->d_name, O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) continue;
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_uid == ::geteuid() &&
        Before(st.st_mtim, kRunStart) && BeginsLikeOurs(fd, st.st_size) &&
        ::flock(fd, LOCK_EX | LOCK_NB) == 0)
      ::unlinkat(dfd, e->d_name, 0);
    ::close(fd);
  }
  ::closedir(d);
}

// For the tests only: SANDFALL_TEST_CRASH_AFTER=N ends the process once N bytes of a file are
// written, as a power cut would; SANDFALL_TEST_STOP_AFTER=N stops it there (SIGSTOP) once, so
// that a test can send it a signal in the middle of a write.
long long TestHook(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::atoll(v) : -1LL;
}

}  // namespace

void RemoveTemporariesOnSignals(std::initializer_list<int> signals) {
  for (int sig : signals) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;
    struct sigaction act {};
    act.sa_handler = RemoveTemporariesAndEnd;
    ::sigemptyset(&act.sa_mask);
    ::sigaction(sig, &act, nullptr);
  }
}

namespace detail {

TempFile::TempFile(const std::string& target) : target_(target) {
  const size_t slash = target.find_last_of('/');
  const std::string dir =
      slash == std::string::npos ? "." : (slash == 0 ? "/" : target.substr(0, slash));
  const std::string base = slash == std::string::npos ? target : target.substr(slash + 1);
  if (base.empty()) throw Error(Error::Kind::kInput, target + ": not a file name");
  RemoveStaleTemporaries(dir);
  std::string name = dir + "/." + base + ".tmp.XXXXXX";
  fd_ = ::mkostemp(name.data(), O_CLOEXEC);
  if (fd_ < 0) throw Error(Error::Kind::kSystem, target + ": cannot write: " + Reason());
  path_ = name;
  slot_ = Arm(path_);
  ::flock(fd_, LOCK_EX | LOCK_NB);  // ours alone: tells the stale sweep it is in use
}

TempFile::~TempFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!path_.empty()) Remove();
}

void TempFile::Remove() {
  ::unlink(path_.c_str());
  Disarm(slot_);
  slot_ = -1;
  path_.clear();
}

void TempFile::Fail(const std::string& what) {
  const std::string reason = Reason();
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  Remove();
  throw Error(Error::Kind::kSystem, target_ + ": " + what + ": " + reason);
}

void TempFile::Write(std::span<const uint8_t> bytes) {
  static const long long crash_after = TestHook("SANDFALL_TEST_CRASH_AFTER");
  static long long stop_after = TestHook("SANDFALL_TEST_STOP_AFTER");
  size_t done = 0;
  while (done < bytes.size()) {
    const long long at = static_cast<long long>(written_);
    size_t chunk = std::min<size_t>(bytes.size() - done, 1 << 16);
    if (crash_after >= 0 && at + static_cast<long long>(chunk) > crash_after)
      chunk = static_cast<size_t>(std::max(0LL, crash_after - at));
    const ssize_t n = chunk ? ::write(fd_, bytes.data() + done, chunk) : 0;
    if (crash_after >= 0 && at + n >= crash_after) ::_exit(86);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) Fail("write failed");
    done += static_cast<size_t>(n);
    written_ += static_cast<uint64_t>(n);
    if (stop_after >= 0 && static_cast<long long>(written_) >= stop_after) {
      stop_after = -1;
      ::raise(SIGSTOP);
    }
  }
}

void TempFile::Commit() {
  ::fchmod(fd_, 0644);
  if (::fsync(fd_) != 0) Fail("flush failed");
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) Fail("close failed");
  if (::rename(path_.c_str(), target_.c_str()) != 0) Fail("cannot replace");
  Disarm(slot_);
  slot_ = -1;
  path_.clear();
}

}  // namespace detail

std::vector<uint8_t> ReadFile(const std::string& path, size_t limit) {
  // Without blocking: opening a named pipe for reading would wait for a writer forever. Only
  // a regular file is read.
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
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
  detail::TempFile tmp(path);
  tmp.Write(bytes);
  tmp.Commit();
}

}  // namespace sandfall::io
