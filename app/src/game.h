// The window's game: the game both front ends play (sandfall/game.h), with what the window adds
// to it: the files it opens and saves, the materials file it reloads, the recording it writes.
#pragma once

#include <memory>
#include <string>

#include "sandfall/app.h"
#include "sandfall/engine.h"
#include "sandfall/game.h"

namespace sandfall::app {

using namespace sandfall::game;  // the window's code speaks of the game's tools and figures

struct Game : game::Game {
  explicit Game(const PlayOptions& options, std::unique_ptr<World> start = nullptr);

  PlayOptions play;  // as the command line gave them
  /// Opens a scene PNG (or a world file) in the world's place, as an undo step: the world
  /// stays as it was on an error.
  bool Open(const std::string& path);
  bool Save(const std::string& path);
  /// Writes the world as a creation to share (a PNG of it as drawn, with the whole world
  /// inside) into `folder`, named by the time and never over another file; says where.
  /// Returns its path, or "" on an error (said too).
  std::string Share(const std::string& folder);
  /// Re-reads the materials file (F5) and carries the world over to it by material name.
  void ReloadMaterials();
  void SaveRecording() const;

 private:
  struct Opening;
  /// What the command line names to start with: its files read, or `start` as it is.
  static Opening Read(const PlayOptions& options, std::unique_ptr<World> start);
  Game(const PlayOptions& options, Opening opening);
  std::string materials_text_;  // the materials file a creation opened at the start carried
};

}  // namespace sandfall::app
