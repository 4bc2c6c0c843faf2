// Replays of what the player did, shared by the window and the command line, so that a replay
// of the player's input gives the same world in either.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sandfall/engine.h"
#include "sandfall/history.h"

namespace sandfall::io {

/// One thing the player did to the world, at a step.
struct ReplayEvent {
  /// kBegin starts an undoable stroke of kLine (or kBlow, kSpark, kBody) events; kRect, kFill
  /// and kClear are undoable on their own. kBlow blows a wind into the air along a stroke (the
  /// wind brush), kSpark sparks the conductors under the brush along one (the spark brush); kBody
  /// paints as kLine does with Brush::body (the body brush: what the kBody events of one step
  /// paint is one loose rigid piece).
  enum class Type { kBegin, kLine, kRect, kFill, kClear, kUndo, kRedo, kBlow, kSpark, kBody };
  uint64_t step = 0;  ///< done after this many steps, before the next
  Type type = Type::kLine;
  int material = 0;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< cells: a stroke's ends, a rectangle's corners
  Brush brush;  ///< a kLine's or kBody's, kRect's (density, only_over, direction), kSpark's
                ///< (radius, square), kBlow's radius
  float wind_x = 0, wind_y = 0;  ///< a kBlow's wind: cells per step, rightward and downward
  int line = 0;  ///< where it stands in its replay file, for messages (not compared)
  bool operator==(const ReplayEvent&) const;
};

/// A recorded session: how its world began, and what was done to it when.
struct Replay {
  std::string scene;   ///< the scene file it began from, or "" for an empty world
  int scene_line = 0;  ///< the line of the file that names the scene
  int width = 600, height = 600;
  uint64_t seed = 1;
  int seed_line = 0;  ///< the line that names the seed; 0 if none does (then a saved scene's own)
  /// Whether its world has rigid bodies (WorldDef::bodies), if the file says (`bodies on|off`);
  /// unsaid, the world is made as the caller's WorldDef says.
  std::optional<bool> bodies;
  uint64_t end = 0;  ///< the step count at the end of the recording
  std::vector<ReplayEvent> events;
};

inline constexpr size_t kMaxReplayBytes = 64u << 20;
/// The most steps a run may take, and the latest step a replay's events and end may name.
inline constexpr uint64_t kMaxSteps = 100000000;
/// The most work a replay may ask for: cells painted, filled, cleared, kept or put back by undo,
/// and made into rigid bodies (each as dear as 16 painted), summed over its events (about a
/// minute of work; 128 undo steps of an 8192x8192 world).
inline constexpr uint64_t kMaxReplayWork = uint64_t{1} << 33;
/// The furthest from the world's corner a replay's coordinates go, cells either way, and the
/// largest brush it names: the C API's edits keep to them too.
inline constexpr int kMaxReplayCoordinate = 100000;
inline constexpr int kMaxReplayRadius = 1024;
/// The strongest wind a `blow` event may name, cells per step each way (the air holds no more).
inline constexpr float kMaxReplayWind = 16.0f;

/// The ways a fan blows (Brush::direction 0..7, eighths of a turn clockwise from up), as replays,
/// the window and the page name them.
inline constexpr const char* kDirectionNames[8] = {"up",   "up-right",  "right", "down-right",
                                                   "down", "down-left", "left",  "up-left"};

/// Parses a replay; errors name `name`, the line and what is wrong.
Replay ParseReplay(std::string_view text, const std::string& name, const MaterialTable& table);
/// The text form of a replay (see docs/replay-format.md).
std::string FormatReplay(const Replay& replay, const MaterialTable& table);
Replay LoadReplay(const std::string& path, const MaterialTable& table);
void SaveReplay(const std::string& path, const Replay& replay, const MaterialTable& table);

/// Does one event to the world, keeping the history for undo and redo.
void Apply(World& world, History& history, const ReplayEvent& event);

/// Plays a replay's events into a world as its step count reaches theirs.
class ReplayPlayer {
 public:
  explicit ReplayPlayer(Replay replay) : replay_(std::move(replay)) {}
  /// Does every event due at the world's step count; call before each step, and once at the
  /// end.
  void ApplyDue(World& world, History& history);
  /// Steps the world to the replay's end, doing each event at its step (and those due at the
  /// end).
  void PlayToEnd(World& world, History& history);
  /// Whether the world has reached the replay's end.
  bool Done(const World& world) const { return world.StepCount() >= replay_.end; }
  const Replay& replay() const { return replay_; }

 private:
  Replay replay_;
  size_t next_ = 0;
};

/// The work one event asks of a world of this size, in cells (see kMaxReplayWork).
uint64_t ReplayWork(const ReplayEvent& event, int width, int height);
/// Throws an Error naming `name` and the line by which a replay in a world of this size asks
/// for more than kMaxReplayWork.
void CheckReplayWork(const Replay& replay, int width, int height, const std::string& name);

/// Throws an Error naming `name` and the seed's line if the replay names a seed that its scene's
/// world, made from a PNG with the replay's seed or loaded from a save with its own, does not
/// have: a replay of a save goes on with the save's seed, so it may name only that one.
void CheckReplaySeed(const Replay& replay, const World& scene, const std::string& name);

/// The world a replay begins from: its scene (a PNG or a .sand save; a path relative to the
/// replay's folder if it is not found as given) or an empty world of its size, with its seed
/// (and its `bodies`, if it says).
/// Errors name the replay's file and line; a replay that asks for too much work in that world is
/// refused.
World ReplayWorld(const Replay& replay, const std::string& replay_path, WorldDef def);

}  // namespace sandfall::io
