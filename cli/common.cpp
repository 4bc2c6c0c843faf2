// Helpers shared by the subcommands.
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "commands.h"
#include "sandfall/io.h"

namespace sandfall::cli {

void CheckReadable(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw io::Error(io::Error::Kind::kInput, path + ": cannot open: " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw io::Error(io::Error::Kind::kInput, path + ": not a regular file");
  if (::access(path.c_str(), R_OK) != 0)
    throw io::Error(io::Error::Kind::kInput, path + ": cannot open: " + std::strerror(errno));
}

CLI::Validator Decimal(uint64_t lo, uint64_t hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        uint64_t v = 0;
        if (!io::ParseDecimal(text, hi, v) || v < lo)
          return "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                 " in decimal digits, not \"" + text + "\"";
        text = std::to_string(v);
        return std::string();
      },
      "INT in [" + std::to_string(lo) + " - " + std::to_string(hi) + "]");
}

void CheckWritable(const std::string& path) {
  if (path.empty()) throw UsageError("an output file name is empty");
  size_t slash = path.find_last_of('/');
  std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  if (slash != std::string::npos && slash + 1 == path.size())
    throw UsageError(path + ": is a folder, not a file name");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw UsageError(path + ": is a folder, not a file name");
  if (::access(dir.c_str(), W_OK) != 0)
    throw UsageError(path + ": cannot write into folder " + dir);
}

bool BodiesFlag(const char* command, bool bodies, bool no_bodies, bool otherwise) {
  if (bodies && no_bodies)
    throw UsageError(std::string(command) +
                     ": --bodies and --no-bodies say opposite things: give one");
  return bodies || (otherwise && !no_bodies);
}

void ParseSize(const std::string& text, int& width, int& height) {
  const size_t x = text.find('x');
  auto number = [&](const std::string& s) {
    if (s.empty() || s.size() > 5 || s.find_first_not_of("0123456789") != std::string::npos)
      throw UsageError("--size " + text + ": expected WxH, e.g. 600x600");
    return std::stoi(s);
  };
  if (x == std::string::npos) throw UsageError("--size " + text + ": expected WxH, e.g. 600x600");
  width = number(text.substr(0, x));
  height = number(text.substr(x + 1));
  if (width < 1 || height < 1 || width > 8192 || height > 8192)
    throw UsageError("--size " + text + ": each side must be 1 to 8192 cells");
}

}  // namespace sandfall::cli
