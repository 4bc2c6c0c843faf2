// The game both front ends play: tools, brush, hotbar, strokes, undo steps, keys and the
// recording, over one world. No SDL, no files: the window (app/) and the page (through the C
// API) turn their input into calls on Game and draw what it holds.
#pragma once

#include <array>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "sandfall/engine.h"
#include "sandfall/history.h"
#include "sandfall/replay.h"

namespace sandfall::game {

enum class Tool { kBrush, kLine, kRect, kFill, kWind, kSpark, kBody };
const char* ToolName(Tool t);
/// The tool a name ("brush", "line", ... as ToolName gives) names; false for none.
bool ToolByName(const std::string& name, Tool& tool);

/// The wind brush blows this many cells per step for each cell a step the mouse is dragged.
inline constexpr float kWindPerDrag = 0.5f;
/// The strongest wind the wind brush blows, cells per step (a fan blows 2).
inline constexpr float kMaxBrushWind = 4.0f;
/// The wind of a drag of (dx, dy) cells in `seconds` of the player's time: its direction, and its
/// speed (at 60 steps a second) times kWindPerDrag, at most kMaxBrushWind.
void WindOfDrag(float dx, float dy, double seconds, float& wind_x, float& wind_y);

/// What a conducting cell's charge is doing, in words for the HUD: "pulse", "resting" or (for a
/// solid conductor) "no charge"; "" for a cell that does not conduct, or conducting water at rest.
std::string ChargeText(const World& world, int x, int y);
/// The air over a cell in words for the HUD: its pressure, and its wind's speed and way
/// ("pressure +3.2, wind 1.40 right and up"), or that a wall there holds none.
std::string AirText(const World& world, int x, int y);

/// What painting may paint over.
enum class Over { kAnything, kEmpty, kMaterial };

/// Cells that move (powders, liquids, gases, fire) and cells that stay (solids), and the rigid
/// bodies.
struct Census {
  int64_t moving = 0, fixed = 0, bodies = 0;
};
Census CountCells(const World& world);

/// A figure averaged over a span of time (the HUD's timings): samples are summed, and the mean
/// is published once the span is over, so the number holds still long enough to be read.
class Average {
 public:
  explicit Average(double span_seconds = 0.5) : span_(span_seconds) {}
  /// Adds a sample taken at `now` (seconds, any origin).
  void Add(double value, double now);
  double value() const { return value_; }

 private:
  double span_, start_ = -1, sum_ = 0, value_ = 0;
  int count_ = 0;
  bool published_ = false;  // until the first span is over, the running mean
};

/// The player's word for how a material behaves: solid, powder, liquid, gas, flame (or empty).
const char* StateName(Kind kind);
/// Materials in palette order: by kind, then as in the file; empty (the eraser) is left out.
std::vector<int> PaletteOrder(const MaterialTable& t);
/// Whether a material's name holds `search` (any case); an empty search matches all.
bool NameMatches(const std::string& name, const std::string& search);

/// How a game is set up: what the worlds it makes have, and whether its input is being written
/// down (then a world put in the place of another begins the recording again, and cannot be
/// undone).
struct GameOptions {
  int threads = 0;  ///< 0 = one per core
  bool bodies = DefaultWorldDef().bodies;
  bool recording = false;
};

/// The pointer's drag on the world, cells.
struct Drag {
  bool down = false, erase = false;
  int last_x = 0, last_y = 0;    // where the stroke has reached
  int start_x = 0, start_y = 0;  // where a line or rectangle began
  int to_x = 0, to_y = 0;        // where the pointer is (the wind brush blows there each frame)
  Tool tool = Tool::kBrush;      // the tool of this drag
  double blown_at = 0;           // when the wind brush last blew, seconds
  bool moved = false;            // moved to another cell since the last step
  bool restroke = false;         // undone or redone mid-drag: the rest is a stroke of its own
};

struct Game {
  Game(std::unique_ptr<World> world, const GameOptions& options);
  virtual ~Game() = default;

  // [SECTION] World
  GameOptions options;
  std::shared_ptr<const MaterialTable> table;
  std::unique_ptr<World> world;
  io::History history;
  io::Replay recording;  // what the player did
  io::Replay replay;     // what is played into the world
  bool replaying = false;
  size_t replay_next = 0;
  bool replay_reported = false;
  uint64_t changes = 0;  // counts every change the player makes to the world (not steps)
  uint64_t worlds = 0;   // counts the worlds put in the place of another (new, opened, undone)
  bool ReplayDone() const { return replaying && world->StepCount() >= replay.end; }
  void ApplyDueReplay();  // the replay's events due at this step
  /// Plays `r` into the world from its event `next` on (the world was made for it; the events
  /// before `next` are done, and `done` is the history they made).
  void PlayReplay(io::Replay r, size_t next = 0, io::History done = io::History());

  // [SECTION] The step counter the player sees: the world's step when each undo snapshot was
  // taken is kept beside it, so that undo and redo take the counter back with the world. The
  // world's own count (which keys the random numbers and times a recording) runs on.
  int64_t step_shift = 0;
  uint64_t ShownStep() const { return world->StepCount() - static_cast<uint64_t>(step_shift); }
  /// A copy of the world at the step the player sees (the world's own step less the undos').
  World Shown() const;

  // [SECTION] Brush
  int material = 0;  // selected; 0 erases
  Tool tool = Tool::kBrush;
  Brush brush;           // radius, shape; density and filter are set per stroke
  float density = 0.6f;  // for powders, liquids and gases; solids are painted whole
  Over over = Over::kAnything;
  int over_material = 0;
  int fan_direction = 0;  // the way a fan painted blows (Brush::direction): t turns it
  /// Whether the selected material is a fan, which blows the way fan_direction says.
  bool PaintsFan() const;
  /// Turns the way fans are painted to blow by `eighths` of a turn clockwise (negative: back).
  void TurnFans(int eighths);
  Brush StrokeBrush(int painted) const;
  /// Keys 1..9: materials used recently. A material not on it takes the place of the one used
  /// longest ago, so the others keep their keys.
  std::array<int, 9> hotbar{};
  std::array<uint64_t, 9> hotbar_used{};
  uint64_t selections = 0;
  /// Selects a material (and puts it on the hotbar); 0 selects erasing, off the hotbar.
  void Select(int id);
  /// Fills keys 1..9 with these materials (names the table lacks are skipped), then the palette's.
  void SetHotbar(const std::vector<std::string>& names);
  std::vector<std::string> HotbarNames() const;
  void SelectSlot(int slot);
  /// The eyedropper: selects the material of the cell (x, y).
  void Pick(int x, int y);
  /// The first material in palette order whose name holds `search`, or 0.
  int Search(const std::string& search) const;

  // [SECTION] Simulation
  bool paused = false;
  int rate = 60;         // steps per second; 0 = as fast as it goes
  double owed = 0.0;     // steps owed to the clock
  int single_steps = 0;  // '.' presses waiting
  bool muted = false;

  // [SECTION] Figures for the HUD
  double fps = 0, steps_per_s = 0;
  Average step_ms, render_ms;
  Census census;

  // [SECTION] Messages
  std::string message;  // shown for a few seconds: errors and confirmations
  std::chrono::steady_clock::time_point message_until{};
  uint64_t messages = 0;  // counts the messages said, for a front end to see a new one
  void Say(const std::string& text, double seconds = 4.0);

  // [SECTION] The pointer: a front end turns its mouse, pen or finger into these, in cells and
  // seconds (any origin). A press starts the tool's drag (erase: the right button, which paints
  // empty with the brush whatever tool is chosen; shift: a straight line); moves extend it;
  // the release ends it (a line, a rectangle or a body is painted then).
  Drag drag;
  int hover_x = -1, hover_y = -1;  // the cell under the pointer (the eyedropper's)
  void PointerDown(int x, int y, bool erase, bool shift, double seconds);
  void PointerMove(int x, int y, double seconds);
  void PointerUp(int x, int y, double seconds);
  /// Once a frame while the pointer is down: the wind brush blows the way the pointer went since
  /// it last blew, as fast as it went (the events of one frame are each too short to time).
  void PointerFrame(double seconds);

  // [SECTION] Keys: does what the keymap (sandfall/keymap.h) binds the key to that is the game's
  // (tools, brush, time, undo, the hotbar, the eyedropper, sound), and returns the action's
  // name for the front end to do the rest (views, zoom, files, help); "" for an unbound key.
  std::string Key(const std::string& key, bool ctrl, bool shift);

  // [SECTION] Actions: each edit is one undo step and one recorded event
  void Record(io::ReplayEvent e);
  /// Records and does one event of the selected material (or empty, erasing).
  void Edit(io::ReplayEvent::Type type, bool erase = false, int x0 = 0, int y0 = 0, int x1 = 0,
            int y1 = 0);
  void BeginStroke();
  void StrokeTo(int x0, int y0, int x1, int y1, bool erase);
  void Rect(int x0, int y0, int x1, int y1, bool erase);
  void FloodFill(int x, int y, bool erase);
  /// The wind brush: blows (wind_x, wind_y) cells per step along the stroke (x0, y0)-(x1, y1),
  /// as far as the brush's radius reaches; part of the stroke BeginStroke started.
  void Blow(int x0, int y0, int x1, int y1, float wind_x, float wind_y);
  /// The spark brush: sparks the conductors under the brush along a stroke, once each.
  void SparkAlong(int x0, int y0, int x1, int y1);
  /// The brush, spark or wind brush held still at (x, y), once for each step the world takes:
  /// the brush pours again at its density (as The Powder Toy's does), the spark brush sparks
  /// again (the conductors ready for a pulse take one), the wind brush blows the stroke's last
  /// wind again. Nothing twice in one step.
  void Hold(Tool held, int x, int y, bool erase = false);
  /// The body brush: adds a part of the stroke (x0, y0)-(x1, y1) to the piece being drawn;
  /// nothing is painted until DropBody, so that a stroke drawn over many steps is one piece.
  void BodyStrokeTo(int x0, int y0, int x1, int y1);
  /// Paints the piece drawn since the last drop, of the selected material, as one loose rigid
  /// body (one undo step; recorded as `body` events of one step); it falls from the next step.
  void DropBody();
  struct Segment {
    int x0, y0, x1, y1;
  };
  std::vector<Segment> body_stroke;  // the piece being drawn, in cells
  void Clear();
  /// Undoes the last edit, or puts back the world a new or opened one took the place of.
  void Undo();
  void Redo();
  int UndoSteps() const;
  int RedoSteps() const;
  /// One simulation step, with any replay events due, and the brush held still acting again.
  void Step();
  /// Puts a world opened by the front end (`name`: its file, for messages and the recording) in
  /// the place of this one, as an undo step.
  void OpenWorld(std::unique_ptr<World> next, const std::string& name);
  /// A new empty world of this size, as an undo step (the recording starts again with it).
  void NewWorld(int width, int height);
  /// Rigid bodies on or off (the tools' "bodies" button): the world goes on as it is, now with
  /// them or without (its undo steps are let go). Refused while recording or replaying, since a
  /// recording's world keeps the bodies it began with.
  void SetBodies(bool on);
  std::string StatsJson() const;
  /// The materials whose loose pieces are rigid bodies (wood, ice, ...), named for messages.
  std::string RigidNames() const;

 protected:
  /// The definition of a world opened or made in place of this one: its threads, materials,
  /// seed and bodies.
  WorldDef NextWorldDef() const;
  /// Puts `next` (opened or made) in place of the world, with its recording begun again; the
  /// old world can be had back with Undo unless a recording is being written.
  void Replace(std::unique_ptr<World> next);
  void ResetHistory();
  void Started();  // a world was made or opened: its recording begins

 private:
  /// Does one event to the world and the history, and keeps the shown steps of the history's
  /// snapshots beside it.
  void Apply(const io::ReplayEvent& e);
  /// A world another took the place of, with its undo steps, to be had back.
  struct Parked {
    std::unique_ptr<World> world;
    io::History history;
    std::vector<uint64_t> undo_steps, redo_steps;
    int64_t step_shift = 0;
    std::string scene;
  };
  Parked ParkWorld();
  /// Takes the last of `from` back into place, and parks the world onto `to`.
  void Unpark(std::vector<Parked>& from, std::vector<Parked>& to);
  /// The drag's stroke goes on: begun anew if an undo or redo took what it had painted.
  void GoOnStroke();
  std::vector<uint64_t> undo_steps_, redo_steps_;  // shown step of each snapshot
  std::vector<Parked> parked_, unparked_;          // worlds to undo back to, and to redo forward to
  uint64_t acted_step_ = UINT64_MAX;               // the world's step when the brush last acted
  float stroke_wind_x_ = 0, stroke_wind_y_ = 0;    // the wind the stroke last blew
};

}  // namespace sandfall::game
