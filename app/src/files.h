// The file list of the open dialog: the scenes and saves of a folder, newest first, each with
// its world's size read from the file's header. No SDL.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sandfall::app {

struct WorldFile {
  std::string name;           // in the folder
  std::string path;           // folder + "/" + name
  int width = 0, height = 0;  // of the world; 0 if the header cannot be read
  int64_t modified = 0;       // seconds since 1970
};

/// The size of the world a scene PNG or a .sand save holds, from its first bytes; false if the
/// file is neither.
bool PeekWorldSize(const std::string& path, int& width, int& height);
/// The .png and .sand files of `folder` (not hidden ones), newest first (then by name); at most
/// `limit` of them.
std::vector<WorldFile> ListWorlds(const std::string& folder, size_t limit = 500);
/// Whether `path` is a folder.
bool IsFolder(const std::string& path);
/// The folder part of a path ("." for a bare name).
std::string FolderOf(const std::string& path);

}  // namespace sandfall::app
