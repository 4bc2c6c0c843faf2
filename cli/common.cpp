// Helpers shared by the subcommands.
#include <sys/stat.h>
#include <unistd.h>

#include "commands.h"

namespace sandfall::cli {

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
