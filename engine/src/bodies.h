// The rigid bodies in the world's step (detail::BodySystem), in three parts: before the cells'
// step pieces of rigid cells that came loose become bodies and what they collide with is read;
// beside it the static outline is retraced and Box2D steps; after it each body's buoyancy is
// read, and the awake bodies are lifted out of the grid and their cells written back at their
// new pose.
//
// A body's cells are ordinary cells of the grid between two steps: heat, fire and reactions act
// on them as on any static cell. They are static, so no rule moves them; a rule that turns one
// into something else (burning out, melting) goes through StepContext::Replace, which notes the
// place, and the body gives the cell up at the end of the step or the start of the next. So the
// system keeps, for each body, where each of its cells is, and a per-cell owner beside the grid
// (not a plane: nothing the rules do ever moves it).
//
// The stages' work is in named methods, by file: bodies.cpp makes bodies and reads the outline
// (Before), bodies_write.cpp writes the moved bodies back (After), bodies_buoyancy.cpp measures
// the liquid round a body, bodies_break.cpp breaks what a hard impact breaks.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "bodies/cell_set.h"
#include "bodies/physics.h"
#include "bodies/placement.h"
#include "bodies/search.h"
#include "bodies/shatter.h"
#include "step.h"

namespace sandfall::detail {

class ThreadPool;

/// A cell out of the grid with every plane of it, while its body moves.
struct LiftedCell {
  Cell cell;
#define SANDFALL_PLANE_VALUE(Plane, member) Plane::Value member;
  SANDFALL_PLANES(SANDFALL_PLANE_VALUE)
#undef SANDFALL_PLANE_VALUE
};

/// A rigid body: its cells, in the grid and in its own frame, and what the step keeps of it.
struct Body {
  uint32_t key = 0;                  // its mark in the owner of each cell, never reused
  int physics = -1;                  // its id in the Physics world
  std::vector<bodies::Point> local;  // each cell's place in the body, relative to its origin
  std::vector<std::ptrdiff_t> at;    // each cell's grid index now
  Rect bounds;                       // the box of the grid cells at `at`
  std::vector<LiftedCell> lifted;    // during the write-back: its cells, out of the grid
  bool damaged = false;              // lost a cell since it was last rebuilt
  std::vector<int32_t> crack;        // if it broke at an impact: each cell's shard (shatter.h)
  bodies::Impact impact;             // ... and the impact
  // The pose its cells were last written at (none: to be written at the next step it is awake),
  // and how far from its origin its furthest cell centre is, cells.
  std::optional<bodies::Pose> placed;
  float reach = 0.0f;
  // Where PlaceCells last put its cells, and for which pose (none yet: empty).
  std::vector<bodies::Point> in_full;
  bodies::Pose in_full_at;
  // Restored from a save or an undo step, and not moved since: its state as it was given, which
  // Box2D's units (metres, seconds) would not give back to the last bit.
  std::optional<BodyInfo> given;
  // Floating: the mass of liquid it displaced at its last step awake (Buoyancy), where it has
  // bobbed about since which step, and, put to sleep there, the liquid it displaced then.
  double displaced = 0;
  std::optional<bodies::Pose> calm_at;
  uint64_t calm_since = 0;
  double displaced_asleep = 0;
  bool buoyancy_set = false;  // its buoyancy for the next step is set (After)
};

/// What the bodies ask of the world they are part of: its grid, tables, step and threads, and
/// the marks that tell the cells' step and the air where the bodies changed cells from outside
/// the step.
class BodyHost {
 public:
  virtual ~BodyHost() = default;
  virtual Grid& grid() = 0;
  virtual const Tables& tables() const = 0;
  virtual ThreadPool& pool() = 0;
  /// The world's step count: the step about to be taken before the cells' step, the next one
  /// after it.
  virtual uint64_t step() const = 0;
  virtual uint64_t seed() const = 0;
  /// The cells of `box` changed from outside the step: the next cells' step updates them.
  virtual void MarkCells(const Rect& box) = 0;
  /// The cells of `box` moved: the air reads what blocks it there again (`drives_air`: they
  /// hold a fan).
  virtual void MarkAir(const Rect& box, bool drives_air) = 0;
  /// Turns the cell at p into its material's crumbles_into, marking it for the step, the air
  /// and charge (a body's cell broken off or crumbled, a pane broken).
  virtual void Crumble(bodies::Point p, uint64_t salt) = 0;
  /// Cell (x, y) is about to become `material` from outside the step: if that ends a rigid or
  /// anchored cell, the next Before looks at what it held up.
  virtual void NoteLost(int x, int y, uint8_t material) = 0;
};

/// The rigid bodies of a world, their Box2D world and their part of each step.
class BodySystem {
 public:
  /// The bodies of the host's world: none yet, the outline of what they collide with traced
  /// from every cell. `owner`, if given, is whose each cell is (by grid index: Restore's keys).
  explicit BodySystem(std::unique_ptr<BodyHost> host, std::vector<uint32_t> owner = {});
  ~BodySystem();
  BodySystem(const BodySystem&) = delete;
  BodySystem& operator=(const BodySystem&) = delete;

  /// The size of the owner of each cell, by grid index: the grid's rows with their borders, so
  /// that a cell's owner is at its own index.
  static size_t OwnerSize(const Grid& g) {
    return static_cast<size_t>(g.h) * static_cast<size_t>(g.stride);
  }

  /// Before the cells' step, on the calling thread (with the reading of what bodies collide with
  /// shared among the threads): the bodies give up the cells in `gone` (where rigid cells
  /// stopped being rigid since the last step, sorted, each once) and pieces that came loose, and
  /// the cells in `painted` (by the body brush, sorted, each once), become bodies; then what the
  /// bodies collide with is read from the grid. Returns whether there are bodies for Box2D;
  /// `refused` is set to the painted parts that stay static (too big for a body, or past
  /// kMaxBodies).
  bool Before(std::span<const std::ptrdiff_t> gone, std::span<const std::ptrdiff_t> painted,
              int& refused);
  /// Beside the cells' step, on one thread: the static outline is traced again from what Before
  /// read where it changed, and Box2D steps. Reads and writes nothing of the grid.
  void Physics();
  /// After the cells' step, on the calling thread (with what is each body's own shared among
  /// the threads): the buoyancy for the next step is read from the liquid round the bodies, and
  /// those that moved are lifted out of the grid and written back where Box2D put them. `lost`:
  /// by stripe, where rigid cells stopped being rigid during the cells' step.
  void After(std::span<const std::vector<std::ptrdiff_t>> lost);

  /// The bodies as World::Bodies gives them.
  std::vector<BodyInfo> List() const;
  /// Adds the bodies of `list` (checked, their cells' owners given to the constructor as keys
  /// 1..n), where they are, each with the state it was given.
  void Restore(std::span<const BodyInfo> list);

 private:
  /// The awake bodies whose cells move in this step's write-back: where their cells land, and
  /// the box each may read and write in (bodies_write.cpp).
  struct Moves {
    std::vector<Body*> bodies;
    std::vector<std::vector<bodies::Point>> places;
    std::vector<bodies::Box> reach;
    size_t settling_cells = 0;  // of every awake body, moving or not: worth the threads?
  };
  /// What writing a body back did: the box of its cells now, and the box of where they were,
  /// what they pushed aside and where they are now; Tables::body_write of its cells, or'd;
  /// whether a cell it moved holds charge or makes it. Kept in registers while it is written.
  struct WriteOutcome {
    Rect cells, touched;
    uint8_t asks = 0;
    bool charge = false;
  };
  /// ... and its cells that found no empty cell in its reach, to be put afterwards.
  struct BodyWrite {
    WriteOutcome outcome;
    std::vector<size_t> late;
  };
  /// A tile of `unread_` to be read in this step: its chunk, whether it is new to the bodies'
  /// reach, and what reading it changed (ReadSolid).
  struct TileRead {
    size_t tile = 0, chunk = 0;
    bool fresh = false;
    uint8_t stale = 0;
  };

  // [SECTION] Before: bodies given up, rebuilt and made (bodies.cpp)
  std::vector<std::ptrdiff_t> GiveUp(std::span<const std::ptrdiff_t> gone);
  void RebuildDamaged(uint64_t salt, std::vector<Body>& made);
  void Rebuild(Body& b, uint64_t salt, std::vector<Body>& made);
  int MakePainted(std::span<const std::ptrdiff_t> painted, std::vector<Body>& made);
  void LetLoose(std::span<const std::ptrdiff_t> freed, uint64_t salt, std::vector<Body>& made);
  std::vector<std::ptrdiff_t> LoosePiece(std::ptrdiff_t seed, bodies::CellSet& stuck,
                                         bodies::CellSet& reached) const;
  bool CrumbleIfTooSmall(std::span<const std::ptrdiff_t> cells, uint64_t salt);
  template <typename Velocity>
  Body MakeBody(std::vector<bodies::Point> local, std::vector<std::ptrdiff_t> at,
                const bodies::Pose& pose, Velocity velocity);
  // [SECTION] Before: the outline (bodies.cpp)
  void GatherMarks();
  void MarkUnread(int x0, int y0, int x1, int y1);
  void ListAwake();
  int64_t ListTilesToRead();
  void ListTiles(const Rect& reach, int64_t& marked);
  void ReadTiles(int64_t marked);
  void ChooseRetrace();
  uint8_t ReadSolid(const Rect& r, bool fresh = false);
  size_t TileOf(int x, int y) const;

  // [SECTION] After: writing back (bodies_write.cpp)
  class CellWriter;  // the grid's arrays, held while a body is lifted out and written back
  void NoteDamaged(std::span<const std::vector<std::ptrdiff_t>> lost);
  void MeasureBuoyancy();
  Moves Settle();
  bool SettleBody(Body& b, std::vector<bodies::Point>& to, bodies::Box& reach);
  bool Calm(Body& b, const bodies::BodyState& st);
  void Land(Body& b, const bodies::BodyState& st, bool close, std::vector<bodies::Point>& to);
  void WriteBack(Moves& moves);
  void WriteGroup(const Moves& moves, std::span<const size_t> group, std::span<BodyWrite> out);
  void FinishWrite(CellWriter& writer, Body& b, std::span<const bodies::Point> places,
                   BodyWrite& w);

  // [SECTION] Buoyancy (bodies_buoyancy.cpp)
  /// Sets the buoyancy and drag on a body from the liquid round its cells for the next Box2D
  /// step (with `push` false, only measures it). Returns the mass of the liquid it displaces
  /// (cells times kg/m^3), 0 out of any liquid.
  double Buoyancy(const Body& b, bool push = true);

  // [SECTION] Breaking (bodies_break.cpp)
  /// Breaks a brittle body that the last Box2D step knocked harder than it takes.
  void Shatter(Body& b, const bodies::BodyState& before);
  /// Breaks what is brittle in the static world where the last Box2D step saw a body hit it
  /// harder than it takes (a glass pane under a falling stone).
  void BreakStruck(Body& b, const bodies::BodyState& before);
  std::vector<bodies::Point> StruckCells(const Body& b, std::span<const bodies::Point> cells,
                                         const bodies::Impact& impact,
                                         const bodies::BodyState& before, float& takes) const;
  bool BreaksAt(int x, int y, float speed) const;
  std::vector<bodies::Point> WayThrough(std::span<const bodies::Point> hits,
                                        const bodies::Impact& impact, float over) const;
  void BreakAround(std::span<const bodies::Point> hits, std::span<const bodies::Point> way,
                   float over, float speed, uint64_t seed, float vx, float vy);

  bodies::Point CellOf(std::ptrdiff_t i) const {
    return {static_cast<int32_t>(i % grid_.stride), static_cast<int32_t>(i / grid_.stride)};
  }
  bool Rigid(std::ptrdiff_t i) const { return tables_.props[grid_.cells.origin[i].material].rigid; }

  std::unique_ptr<BodyHost> host_;
  Grid& grid_;
  const Tables& tables_;
  ThreadPool& pool_;
  std::unique_ptr<bodies::Physics> physics_;
  std::vector<Body> list_;                  // in the order they were made: the order of every pass
  bodies::CellSet seen_, stuck_, flooded_;  // LetLoose's floods, kept to allocate nothing
  std::vector<uint32_t> owner_;    // per world cell (by grid index): the key of its body, or 0
  bodies::Mask solid_;             // per world cell: kSolid where bodies collide with the world
  std::vector<uint8_t> stale_;     // per chunk: its cells in `solid_` changed since it was traced
  std::vector<Rect> unread_;       // per kTile x kTile tile: cells to read into `solid_`
  int tiles_across_ = 0;           // tiles in a row of `unread_`
  std::vector<uint64_t> reached_;  // per tile: the last step it met a body's reach, or kNotReached
  std::vector<uint8_t> near_;      // per chunk, in Before: near a body
  std::vector<uint8_t> retrace_;   // per chunk, from Before to Physics: to trace again
  std::vector<TileRead> reads_;    // in Before: the tiles to read
  // From Before to After: the bodies awake at the step's start, and every body's state then (to
  // see the impacts Box2D's step gave).
  std::vector<Body*> awake_;
  std::vector<bodies::BodyState> before_;
  // From After to the next Before: the boxes the bodies written back moved or pushed cells in,
  // to be marked for the cells' step.
  std::vector<Rect> moved_;
  uint32_t next_key_ = 1;
};

}  // namespace sandfall::detail
