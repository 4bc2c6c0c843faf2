// The game's state, shared by the frame loop (app.cpp) and the panels (panels.cpp). Nothing
// here knows SDL: the loop turns SDL events into calls on Game.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "sandfall/app.h"
#include "sandfall/engine.h"
#include "sandfall/replay.h"

namespace sandfall::app {

enum class Tool { kBrush, kLine, kRect, kFill };

/// What painting may paint over.
enum class Over { kAnything, kEmpty, kMaterial };

struct Game {
  explicit Game(const PlayOptions& options, std::unique_ptr<World> start = nullptr);

  // [SECTION] World
  PlayOptions options;
  std::shared_ptr<const MaterialTable> table;
  std::unique_ptr<World> world;
  io::History history;
  io::Replay recording;                      // what the player did, for --record
  std::unique_ptr<io::ReplayPlayer> player;  // --replay
  bool replay_reported = false;

  // [SECTION] Brush
  int material = 0;  // selected
  Tool tool = Tool::kBrush;
  Brush brush;           // radius, shape; density and filter are set per stroke
  float density = 0.6f;  // for powders, liquids and gases; solids are painted whole
  Over over = Over::kAnything;
  int over_material = 0;
  Brush StrokeBrush(int painted) const;

  // [SECTION] Simulation
  bool paused = false;
  int rate = 60;         // steps per second; 0 = as fast as it goes
  double owed = 0.0;     // steps owed to the clock
  int single_steps = 0;  // '.' presses waiting

  // [SECTION] Figures for the HUD
  double fps = 0, steps_per_s = 0, step_ms = 0, render_ms = 0;
  int64_t particles = 0;

  // [SECTION] Messages
  std::string message;  // shown for a few seconds: errors and confirmations
  std::chrono::steady_clock::time_point message_until{};
  void Say(const std::string& text, double seconds = 4.0);

  // [SECTION] Actions: each edit is one undo step and one recorded event
  void Record(io::ReplayEvent e);
  /// Records and does one event of the selected material (or empty, erasing).
  void Edit(io::ReplayEvent::Type type, bool erase = false, int x0 = 0, int y0 = 0, int x1 = 0,
            int y1 = 0);
  void BeginStroke();
  void StrokeTo(int x0, int y0, int x1, int y1, bool erase);
  void Rect(int x0, int y0, int x1, int y1, bool erase);
  void FloodFill(int x, int y, bool erase);
  void Clear();
  void Undo();
  void Redo();
  void Step();  // one simulation step, with any replay events due
  /// Opens a scene PNG (or a world file): the world stays as it was on an error.
  void Open(const std::string& path);
  void Save(const std::string& path);
  /// Re-reads the materials file (F5) and carries the world over to it by material name.
  void ReloadMaterials();
  void SaveRecording() const;
  std::string StatsJson() const;
};

}  // namespace sandfall::app
