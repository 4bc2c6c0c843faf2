// sandfall app: the game window. SDL2 and Dear ImGui live below this header and nowhere else.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "sandfall/engine.h"

namespace sandfall::app {

struct PlayOptions {
  std::string scene;  ///< a scene PNG to open, or "" for an empty world
  int width = 600;    ///< size of an empty world, cells
  int height = 600;
  uint64_t seed = 1;
  int threads = 0;           ///< 0 = one per core
  std::string materials;     ///< materials file, or "" for the built-in one
  std::string replay;        ///< play this recording's input into its world
  std::string record;        ///< write a recording of the input here on exit
  bool stats = false;        ///< print the world's figures as JSON on stdout when done
  bool quit_at_end = false;  ///< close the window when the replay ends
  int rate = -1;  ///< steps per second, 1..240; 0 = as fast as it goes; -1 = the setting (60)
  int measure_frames = 0;  ///< time this many frames, print their parts as JSON, and close
  bool mute = false;       ///< no sound this time (the setting stays as it was)
  /// Rigid bodies in the worlds it makes and opens (WorldDef::bodies; a replay says its own).
  bool bodies = DefaultWorldDef().bodies;
  /// Read the player's settings (window size, brush, rate, folder, sound) from the XDG config
  /// folder, and write them back on closing.
  bool settings = false;
};

/// Opens the window and runs the game until it is closed. Returns the exit code; throws
/// sandfall::io::Error for bad input files and std::runtime_error if no window can be opened.
int Play(const PlayOptions& options);
/// The same, on a world made by the caller (benchmarks).
int Play(const PlayOptions& options, std::unique_ptr<World> world);

}  // namespace sandfall::app
