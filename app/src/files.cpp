// Folder listing: readdir and stat, the headers of PNG (IHDR) and .sand files, each file
// opened as a world to know it is one, and its thumbnail.
#include "files.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "sandfall/render.h"
#include "sandfall/save.h"

namespace sandfall::app {
namespace {

bool EndsWith(const std::string& s, const char* tail) {
  const size_t n = std::strlen(tail);
  return s.size() >= n && s.compare(s.size() - n, n, tail) == 0;
}

uint32_t Be32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}
uint32_t Le32(const uint8_t* p) {
  return (uint32_t{p[3]} << 24) | (uint32_t{p[2]} << 16) | (uint32_t{p[1]} << 8) | p[0];
}

}  // namespace

bool PeekWorldSize(const std::string& path, int& width, int& height) {
  // Only regular files: a named pipe would block the dialog.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return false;
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return false;
  uint8_t b[24];
  const ssize_t n = ::read(fd, b, sizeof b);
  ::close(fd);
  if (n < 24) return false;
  static const uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  uint32_t w = 0, h = 0;
  if (std::memcmp(b, kPng, 8) == 0 && std::memcmp(b + 12, "IHDR", 4) == 0) {
    w = Be32(b + 16), h = Be32(b + 20);  // the first chunk is IHDR: width, height
  } else if (std::memcmp(b, io::kSaveMagic, 8) == 0) {
    w = Le32(b + 12), h = Le32(b + 16);  // after the magic and the version
  } else {
    return false;
  }
  if (w == 0 || h == 0 || w > 65536 || h > 65536) return false;
  width = static_cast<int>(w), height = static_cast<int>(h);
  return true;
}

io::Image Thumbnail(const World& world) {
  const int w = world.Width(), h = world.Height();
  if (static_cast<int64_t>(w) * h > int64_t{4096} * 4096) return {};
  std::vector<uint8_t> full(static_cast<size_t>(w) * h * 4);
  render::Render(world, full);
  const int k = std::max(1, (std::max(w, h) + kThumbnailSide - 1) / kThumbnailSide);
  io::Image t((w + k - 1) / k, (h + k - 1) / k);
  for (int ty = 0; ty < t.height; ++ty)
    for (int tx = 0; tx < t.width; ++tx) {
      int sum[3] = {0, 0, 0}, n = 0;
      for (int y = ty * k; y < std::min(h, ty * k + k); ++y)
        for (int x = tx * k; x < std::min(w, tx * k + k); ++x, ++n)
          for (int c = 0; c < 3; ++c) sum[c] += full[(static_cast<size_t>(y) * w + x) * 4 + c];
      uint8_t* o = &t.rgba[(static_cast<size_t>(ty) * t.width + tx) * 4];
      for (int c = 0; c < 3; ++c) o[c] = static_cast<uint8_t>(sum[c] / n);
      o[3] = 255;
    }
  return t;
}

namespace {

/// The .png and .sand files of `dir`, not hidden ones, with their times.
std::vector<WorldFile> Candidates(const std::string& dir) {
  std::vector<WorldFile> files;
  DIR* d = ::opendir(dir.c_str());
  if (!d) return files;
  while (const dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    if (name.empty() || name[0] == '.') continue;
    if (!EndsWith(name, ".png") && !EndsWith(name, ".sand")) continue;
    WorldFile f;
    f.name = name;
    f.path = dir == "." ? name : (EndsWith(dir, "/") ? dir + name : dir + "/" + name);
    struct stat st {};
    if (::stat(f.path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
    f.modified = static_cast<int64_t>(st.st_mtime);
    files.push_back(std::move(f));
  }
  ::closedir(d);
  return files;
}

}  // namespace

std::vector<WorldFile> ListWorlds(const std::string& folder,
                                  std::shared_ptr<const MaterialTable> table, size_t limit) {
  std::vector<WorldFile> files = Candidates(folder.empty() ? "." : folder);
  std::sort(files.begin(), files.end(), [](const WorldFile& a, const WorldFile& b) {
    return a.modified != b.modified ? a.modified > b.modified : a.name < b.name;
  });
  if (files.size() > limit) files.resize(limit);
  WorldDef def = DefaultWorldDef();
  def.materials = std::move(table);
  def.bodies = false;  // a thumbnail needs no rigid bodies
  std::vector<WorldFile> worlds;
  for (WorldFile& f : files) {
    int w = 0, h = 0;
    if (!PeekWorldSize(f.path, w, h)) continue;
    try {
      const World world = io::LoadAny(f.path, def);
      f.width = world.Width(), f.height = world.Height();
      f.thumbnail = Thumbnail(world);
    } catch (const std::exception&) {
      continue;  // a picture that is no world: a screenshot, a GIF's frame, a damaged file
    }
    worlds.push_back(std::move(f));
  }
  return worlds;
}

bool IsFolder(const std::string& path) {
  struct stat st {};
  return !path.empty() && ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::string FolderOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace sandfall::app

namespace sandfall::app {

std::string ShotsFolder(const std::string& folder) {
  const std::string shots = (folder.empty() ? std::string(".") : folder) + "/shots";
  if (::mkdir(shots.c_str(), 0777) != 0 && errno != EEXIST) return folder.empty() ? "." : folder;
  return shots;
}

}  // namespace sandfall::app
