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

}  // namespace sandfall::cli
