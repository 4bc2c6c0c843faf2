// The open dialog's file list: the worlds among a folder's files (saves, creations, scenes
// whose colours all are materials), newest first, each with its size and a thumbnail; and
// where screenshots and clips go. No SDL.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sandfall/engine.h"
#include "sandfall/io.h"

namespace sandfall::app {

/// Largest side of a thumbnail, pixels.
inline constexpr int kThumbnailSide = 48;

struct WorldFile {
  std::string name;           // as listed: in its folder
  std::string path;           // folder + "/" + name
  int width = 0, height = 0;  // of the world
  int64_t modified = 0;       // seconds since 1970
  io::Image thumbnail;        // the world drawn, at most kThumbnailSide a side (empty if huge)
};

/// The size of the world a scene PNG or a .sand save holds, from its first bytes; false if the
/// file is neither.
bool PeekWorldSize(const std::string& path, int& width, int& height);
/// The files of `folder` (not hidden ones, at most `limit` of the newest .png and .sand) that
/// open as worlds under `table`, newest first (then by name), each with a thumbnail.
std::vector<WorldFile> ListWorlds(const std::string& folder,
                                  std::shared_ptr<const MaterialTable> table, size_t limit = 200);
/// `world` drawn and scaled down to fit kThumbnailSide (box-averaged, so small things still
/// show); empty for a world of more than 4096x4096 cells, which would take long to draw.
io::Image Thumbnail(const World& world);
/// Whether `path` is a folder.
bool IsFolder(const std::string& path);
/// The folder part of a path ("." for a bare name).
std::string FolderOf(const std::string& path);
/// The folder screenshots and GIF clips go to: `shots` in `folder`, made if it is not there
/// (so they never mix with the worlds the open dialog lists).
std::string ShotsFolder(const std::string& folder);

}  // namespace sandfall::app
