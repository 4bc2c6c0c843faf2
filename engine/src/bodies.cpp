// The rigid bodies in the step (issue 17), in three parts (World::Impl::BodiesBefore,
// BodiesPhysics, BodiesAfter): before the cells' step pieces of rigid cells that came loose
// become bodies and what they collide with is read; beside it the static outline is retraced and
// Box2D steps; after it each body's lift is read, and the awake bodies are lifted out of the grid
// and their cells written back at the new pose.
//
// A body's cells are ordinary cells of the grid between two steps: heat, fire and reactions act
// on them as on any static cell. They are static, so no rule moves them; a rule that turns one
// into something else (burning out, melting) goes through StepContext::Replace, which notes the
// place, and the body gives the cell up at the end of the step or the start of the next. So the
// world's table of bodies keeps, for each body, where each of its cells is, and a per-cell owner
// beside the grid (not a plane: nothing the rules do ever moves it).
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <optional>
#include <unordered_set>
#include <utility>

#include "bodies/physics.h"
#include "bodies/pieces.h"
#include "bodies/placement.h"
#include "bodies/shapes.h"
#include "bodies/shatter.h"
#include "bodies/trig.h"
#include "world_impl.h"

namespace sandfall {
namespace detail {

using bodies::Point;

/// A cell out of the grid with every plane of it, while its body moves.
struct LiftedCell {
  Cell cell;
#define SANDFALL_PLANE_VALUE(Plane, member) Plane::Value member;
  SANDFALL_PLANES(SANDFALL_PLANE_VALUE)
#undef SANDFALL_PLANE_VALUE
};

struct Body {
  uint32_t key = 0;                // its mark in BodyWorld::owner, never reused
  int physics = -1;                // its id in the Physics world
  std::vector<Point> local;        // each cell's place in the body, relative to its origin
  std::vector<std::ptrdiff_t> at;  // each cell's grid index now
  Rect bounds;                     // the box of the grid cells at `at`
  std::vector<LiftedCell> lifted;  // during the write-back: its cells, out of the grid
  bool damaged = false;            // lost a cell since it was last rebuilt
  std::vector<int32_t> crack;      // if it broke at an impact: each cell's shard (shatter.h)
  bodies::Impact impact;           // ... and the impact
  // The pose its cells were last written at (none: to be written at the next step it is awake),
  // and how far from its origin its furthest cell centre is, cells.
  std::optional<bodies::Pose> placed;
  float reach = 0.0f;
  // Where PlaceCells last put its cells, and for which pose (none yet: empty).
  std::vector<Point> in_full;
  bodies::Pose in_full_at;
  // Restored from a save or an undo step, and not moved since: its state as it was given, which
  // Box2D's units (metres, seconds) would not give back to the last bit.
  std::optional<BodyInfo> given;
  // Floating: the liquid it displaced at its last step awake (World::Impl::Float), where it has
  // bobbed about since which step, and, put to sleep there, the liquid it displaced then.
  double lift = 0;
  std::optional<bodies::Pose> calm_at;
  uint64_t calm_since = 0;
  double rest_lift = 0;
  bool floated = false;  // its lift for the next step is set (BodiesAfter)
};

/// A tile of BodyWorld::look to be read in this step: its chunk, whether it is new to the bodies'
/// reach, and what reading it changed (ReadSolid).
struct TileRead {
  size_t tile = 0, chunk = 0;
  bool fresh = false;
  uint8_t stale = 0;
};

struct BodyWorld {
  std::unique_ptr<bodies::Physics> physics;
  std::vector<Body> list;         // in the order they were made: the order of every pass
  std::vector<uint32_t> owner;    // per world cell (by grid index): the key of its body, or 0
  bodies::Mask solid;             // per world cell: kSolid where bodies collide with the world
  std::vector<uint8_t> stale;     // per chunk: its cells in `solid` changed since it was traced
  std::vector<Rect> look;         // per kTile x kTile tile: cells to read into `solid`
  std::vector<uint64_t> reached;  // per tile: the last step it met a body's reach, or kNever
  std::vector<uint8_t> near;      // per chunk, in BodiesBefore: near a body
  std::vector<uint8_t> changed;   // per chunk, from BodiesBefore to BodiesPhysics: to retrace
  std::vector<TileRead> reads;    // in BodiesBefore: the tiles to read
  // From BodiesBefore to BodiesAfter: the bodies awake at the step's start, and every body's
  // state then (to see the impacts Box2D's step gave).
  std::vector<Body*> awake;
  std::vector<bodies::BodyState> before;
  // From BodiesAfter to the next BodiesBefore: the boxes the bodies written back moved or pushed
  // cells in, to be marked for the cells' step.
  std::vector<Rect> written;
  uint32_t next_key = 1;
};

}  // namespace detail

void World::Impl::BodiesDeleter::operator()(detail::BodyWorld* b) const {
  delete b;
}

namespace {

using bodies::Point;
using detail::Body;
using detail::BodyWorld;
using detail::Grid;
using detail::LiftedCell;
using detail::Props;

constexpr bodies::PieceLimits kLimits{};
/// Share of its speed a body wholly in a liquid loses per step (and its spin): water is thick.
constexpr float kLiquidDrag = 0.05f;
/// Steps between two refreshes of the static outline around sleeping bodies (below).
constexpr uint64_t kSleeperRefresh = 8;
/// Steps between two refreshes of the outline where only powder came to rest or went (below):
/// a body lying on a pile that is washed away follows it down at most this late, a quarter of
/// a second. At every 8 steps, bodies_busy's fifty blocks in the streams spent a quarter of
/// their instructions tracing the piles round them again and remaking them in Box2D.
constexpr uint64_t kLooseRefresh = 16;
/// Cells: powder come to rest or gone in a tile (BodyWorld::look) new to the bodies' reach that
/// makes its chunk due at once: a pile that settled while no body was near is traced before the
/// body coming to it lands on it (it would else fall through it). What powder does in a tile
/// that stays within reach, grains sliding on a pile a body pushes into, waits for the refresh:
/// made due at once wherever a tile had this many, bodies_busy's blocks, which push into the
/// streams' piles at every step, cost more than the refresh every 8 steps had.
constexpr int kLooseMany = 32;
/// A floating body never comes to rest by Box2D's measure: the liquid it displaces is counted in
/// whole cells, so its lift changes in steps as it rises and sinks, and it bobs by about a cell
/// for ever (a block of wood in a still tank, measured: up and down 1.2 cells, at up to a sixth
/// of a cell a step, after 4000 steps). One that has stayed within kCalmBand cells of where it
/// was for kCalmSteps steps is put to sleep; it wakes when the liquid it displaces changes by
/// more than kLiftChange of it (the liquid drained, a wave), as well as when touched.
constexpr float kCalmBand = 1.5f;
constexpr uint64_t kCalmSteps = 120;
constexpr double kLiftChange = 0.1;
/// Columns out from a floating body over which the surface of the liquid on each side is
/// averaged, past the kSurfaceSkip nearest it (World::Impl::Float).
constexpr int kSurfaceColumns = 6;
constexpr int kSurfaceSkip = 2;
/// Cells: a body none of whose cells has moved this far since they were written is left where
/// it is (a body settling, or rocking on the water, would else be written back at every step
/// to the same cells, pushing what is round it aside and waking its chunks for nothing). While
/// it is awake its cells may lag it by up to kStillAwake, a third of a cell, which no one sees
/// (a cell's place is rounded by half a cell anyway); once it sleeps they are at most kStill
/// from where it lies. A floating body's cells keep up within kStill: the liquid they displace
/// lifts it, and a lift that lags the body makes it bob for ever.
constexpr float kStill = 1.0f / 20.0f;
constexpr float kStillAwake = 1.0f / 3.0f;
/// Cells: an awake body that does not float, and has turned by less than this at its furthest
/// cell since PlaceCells last placed it, is written at those cells moved by whole cells (a
/// falling block keeps its look, rather than its cells' rounding changing as it goes).
constexpr float kTurnKept = 0.25f;
/// Marked cells to be read in a step from which the reading is shared out among the threads:
/// below, the few microseconds of waking another thread would be more than it saves (chosen, not
/// measured; bodies_busy reads about 60,000 a step, `bodies` fewer).
constexpr int64_t kReadApart = 8192;
/// Floating bodies, and cells of awake bodies, from which their lift, and their calm, places and
/// lifting out, are worked out on all the threads (BodiesAfter).
constexpr size_t kFloatApart = 8;
constexpr size_t kPlaceApart = 2048;
/// Cells: how far beyond where a body's cells were and go its writing back looks for an empty
/// cell (BodiesAfter). The cells it left are empty, and nearer than this to where its cells go
/// unless it moved further in a step.
constexpr int kWriteReach = 6;

Point CellOf(const Grid& g, std::ptrdiff_t i) {
  return {static_cast<int32_t>(i % g.stride), static_cast<int32_t>(i / g.stride)};
}
/// BodyWorld::owner is laid out as the grid's rows are (the world's cells at the same indices,
/// without the border): a cell's index is its owner's, with no division to find its row.
size_t OwnerSize(const Grid& g) {
  return static_cast<size_t>(g.h) * static_cast<size_t>(g.stride);
}
size_t OwnerIndex(const Grid& g, int x, int y) {
  return static_cast<size_t>(g.Index(x, y));
}
size_t OwnerIndex(const Grid&, std::ptrdiff_t i) {
  return static_cast<size_t>(i);
}

/// In BodyWorld::solid beside kSolid: the cell is powder (below).
constexpr uint8_t kLoose = 1 << 3;
/// BodyWorld::stale: what changed in a chunk's cells since its outline was traced. A static
/// cell come or gone (a support burnt through) is seen at the next step a body is near it; a
/// grain of powder come to rest or gone at the next step of every kLooseRefresh, or at the next
/// step if kLooseMany did in a tile new to the bodies' reach.
constexpr uint8_t kStaleNow = 1 << 0;
constexpr uint8_t kStaleLoose = 1 << 1;
/// BodyWorld::reached: a tile no body's reach has met yet.
constexpr uint64_t kNever = UINT64_MAX;
/// BodyWorld::look's tiles: a chunk's side is four.
constexpr int kTile = kChunkSize / 4;
int Tiles(int cells) {
  return (cells + kTile - 1) / kTile;
}

/// What ReadSolid saw change over the rows it read.
struct SolidChanges {
  bool hard = false, taken = false;
  int soft = 0;
};

/// ReadSolid's row of `n` cells from (x0, y). Unrolled for a tile's whole row (N, the most
/// common by far; 0: any `n`), the loop has no end to mispredict: once a row of sixteen, it was
/// two fifths of the mispredicted branches here.
template <int N>
void ReadSolidRow(const detail::Tables& t, const Grid& grid, BodyWorld& bw, int x0, int y, int n,
                  SolidChanges& out) {
  using T = detail::Tables;
  const Cell* cell = &grid.At(x0, y);
  // Under the bottom row lie the edge's cells, static: the floor holds a pile up.
  const Cell* below = cell + grid.stride;
  const uint32_t* owner = &bw.owner[OwnerIndex(grid, x0, y)];
  uint8_t* solid = &bw.solid.At(x0, y);
  if constexpr (N != 0) n = N;
#pragma GCC unroll 16
  for (int i = 0; i < n; ++i) {
    const uint8_t what = t.body_read[cell[i].material];
    const uint8_t was = solid[i];
    if ((what | was) == 0) continue;  // liquid, gas or air, as it was: most cells of a busy world
    uint8_t bit = 0;
    if (what == T::kBodyStatic) {
      bit = owner[i] == 0 ? bodies::kSolid : uint8_t{0};
    } else if (what == T::kBodyPowder && cell[i].Speed() == 0 && !detail::Flying(cell[i]) &&
               t.body_read[below[i].material] != T::kBodyNever && owner[i] == 0) {
      bit = bodies::kSolid | kLoose;
    }
    if (was == bit) continue;
    solid[i] = bit;
    // Static to powder at rest or back leaves the outline as it was.
    if (((was ^ bit) & bodies::kSolid) == 0) continue;
    if (was == bodies::kSolid || bit == bodies::kSolid)
      out.hard = true;
    else if (owner[i] == 0)
      ++out.soft;
    else
      out.taken = true;  // a body moved into the pile: not a grain come or gone
  }
}

/// Brings BodyWorld::solid up to date over the cells of `r` and says what that changed there:
/// kStaleNow if a static cell came or went (or, `fresh`: the tile is new to the bodies' reach,
/// kLooseMany grains of powder at rest), kStaleLoose if only powder at rest did. A cell is
/// kSolid where it is static and of no body, kSolid | kLoose where it is powder at rest on
/// something that holds it (static cells, other powder, the floor), so that a body lands on a
/// pile rather than sinking through it, and 0 for anything else. A grain sinking through water
/// stops at each swap with it, at rest at one step and not at the next, and is not counted: its
/// chunk's outline would change at every step. Every marked cell within a body's margin (by
/// tile: BodyWorld::look) comes through here at every step: row by row, one byte of the table a
/// cell, and the owner looked at only where a cell could be solid (bodies' cells are static; most
/// cells of a busy world are liquid or air).
uint8_t ReadSolid(const detail::Tables& t, const Grid& grid, BodyWorld& bw, const detail::Rect& r,
                  bool fresh = false) {
  SolidChanges c;
  const int n = r.x1 - r.x0 + 1;
  for (int y = r.y0; y <= r.y1; ++y) {
    if (n == kTile)
      ReadSolidRow<kTile>(t, grid, bw, r.x0, y, n, c);
    else
      ReadSolidRow<0>(t, grid, bw, r.x0, y, n, c);
  }
  return static_cast<uint8_t>((c.hard || (fresh && c.soft >= kLooseMany) ? kStaleNow : 0) |
                              (c.soft > 0 || c.taken ? kStaleLoose : 0));
}

/// A body of the cells at grid indices `at`, which sit at `local` in a frame at `pose`, moving
/// as `vel` says at a point of the grid (its cells' centroid, where its centre of mass is). Its
/// own origin is its cells' top-left corner.
template <typename Vel>
Body MakeBody(BodyWorld& bw, const Grid& grid, std::span<const Props> props,
              std::vector<Point> local, std::vector<std::ptrdiff_t> at, const bodies::Pose& pose,
              Vel vel) {
  int x0 = local[0].x, y0 = local[0].y, x1 = x0, y1 = y0;
  for (const Point& q : local)
    x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
  bodies::Mask mask(x1 - x0 + 1, y1 - y0 + 1);
  double density = 0.0;
  for (size_t k = 0; k < local.size(); ++k) {
    local[k].x -= x0, local[k].y -= y0;
    mask.At(local[k].x, local[k].y) = bodies::kRigid;
    density += props[grid.cells.origin[at[k]].material].density;
  }
  const float c = trig::Cos(pose.angle), s = trig::Sin(pose.angle);
  const bodies::Pose origin{pose.x + c * static_cast<float>(x0) - s * static_cast<float>(y0),
                            pose.y + s * static_cast<float>(x0) + c * static_cast<float>(y0),
                            pose.angle};
  double sum_x = 0.0, sum_y = 0.0;  // of its cells' centres, in its own frame
  for (const Point& q : local) sum_x += q.x + 0.5, sum_y += q.y + 0.5;
  const auto n = static_cast<double>(local.size());
  const auto mx = static_cast<float>(sum_x / n), my = static_cast<float>(sum_y / n);
  float vx = 0, vy = 0, spin = 0;
  vel(origin.x + (c * mx - s * my), origin.y + (s * mx + c * my), vx, vy, spin);
  Body b;
  b.key = bw.next_key++;
  b.physics = bw.physics->AddBody(bodies::Decompose(mask.View()),
                                  static_cast<float>(density / static_cast<double>(local.size())),
                                  origin, vx, vy, spin);
  float reach2 = 0.0f;
  for (const Point& q : local) {
    const float x = static_cast<float>(q.x) + 0.5f, y = static_cast<float>(q.y) + 0.5f;
    reach2 = std::max(reach2, x * x + y * y);
  }
  b.reach = std::sqrt(reach2);
  b.placed = origin;  // its cells sit at `local` in the frame at `pose`
  b.local = std::move(local);
  b.at = std::move(at);
  for (const std::ptrdiff_t i : b.at) {
    const Point p = CellOf(grid, i);
    bw.owner[OwnerIndex(grid, p.x, p.y)] = b.key;
    b.bounds.Add(p.x, p.y, p.x, p.y);
  }
  return b;
}

/// The 4-connected parts of a set of cells, each in row order, the parts in the order of their
/// first cells; with `label`s (one a cell), cells of two labels are never in one part.
std::vector<std::vector<size_t>> Parts(std::span<const Point> cells,
                                       std::span<const int32_t> label = {}) {
  if (!label.empty()) {
    std::vector<int32_t> labels(label.begin(), label.end());
    std::sort(labels.begin(), labels.end());
    labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
    std::vector<std::vector<size_t>> parts;
    for (const int32_t l : labels) {
      std::vector<Point> some;
      std::vector<size_t> of;
      for (size_t k = 0; k < cells.size(); ++k)
        if (label[k] == l) some.push_back(cells[k]), of.push_back(k);
      for (std::vector<size_t>& part : Parts(some)) {
        for (size_t& k : part) k = of[k];
        parts.push_back(std::move(part));
      }
    }
    return parts;
  }
  int x0 = cells[0].x, y0 = cells[0].y, x1 = x0, y1 = y0;
  for (const Point& q : cells)
    x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
  bodies::Mask mask(x1 - x0 + 1, y1 - y0 + 1);
  std::vector<size_t> of(mask.flags.size());
  for (size_t k = 0; k < cells.size(); ++k) {
    mask.At(cells[k].x - x0, cells[k].y - y0) = bodies::kRigid;
    of[static_cast<size_t>(cells[k].y - y0) * mask.width + (cells[k].x - x0)] = k;
  }
  bodies::PieceLimits whole;
  whole.min_cells = 1, whole.max_cells = 1 << 30, whole.max_side = 1 << 30;
  whole.edges_anchor = false;
  std::vector<std::vector<size_t>> parts;
  for (const bodies::Piece& piece : bodies::FindPieces(mask.View(), whole).pieces) {
    parts.emplace_back();
    for (const Point& q : piece.cells)
      parts.back().push_back(of[static_cast<size_t>(q.y) * mask.width + q.x]);
  }
  return parts;
}

}  // namespace

bool World::Impl::BodiesBefore() {
  if (!def.bodies) return false;
  std::vector<std::ptrdiff_t> gone;
  for (auto& l : lost) {
    gone.insert(gone.end(), l.begin(), l.end());
    l.clear();
  }
  gone.insert(gone.end(), lost_outside.begin(), lost_outside.end());
  lost_outside.clear();
  // Stripes run on any thread in any order: sorted, the list is the same whatever ran where.
  std::sort(gone.begin(), gone.end());
  gone.erase(std::unique(gone.begin(), gone.end()), gone.end());
  std::vector<std::ptrdiff_t> painted = std::move(painted_bodies);
  const bool too_big = painted_too_big;
  ForgetPaintedBodies();
  bodies_refused = too_big ? 1 : 0;
  std::sort(painted.begin(), painted.end());
  painted.erase(std::unique(painted.begin(), painted.end()), painted.end());
  if (!bodies && gone.empty() && painted.empty()) return false;
  const auto& props = tables().props;
  auto rigid = [&](std::ptrdiff_t i) { return props[grid.cells.origin[i].material].rigid; };

  if (!bodies) MakeBodyWorld(), TraceBodyWorld();
  BodyWorld& bw = *bodies;

  auto inside = [&](int x, int y) { return x >= 0 && y >= 0 && x < grid.w && y < grid.h; };
  auto owner = [&](std::ptrdiff_t i) -> uint32_t& { return bw.owner[OwnerIndex(grid, i)]; };

  // Cells the bodies lost: the body gives them up (it is rebuilt below); cells of the static
  // world that went may have held a piece up.
  std::vector<std::ptrdiff_t> freed;  // rigid cells beside a lost one, in the static world
  for (const std::ptrdiff_t i : gone) {
    const Point p = CellOf(grid, i);
    if (uint32_t& o = owner(i); o != 0) {
      // Still rigid (a rule turned it into another rigid material): it stays the body's.
      if (rigid(i)) continue;
      for (Body& b : bw.list) b.damaged = b.damaged || b.key == o;
      o = 0;
      continue;
    }
    for (const auto& d : detail::kNeighbours) {
      const int nx = p.x + d[0], ny = p.y + d[1];
      if (!inside(nx, ny)) continue;
      const std::ptrdiff_t n = grid.Index(nx, ny);
      if (rigid(n) && owner(n) == 0) freed.push_back(n);
    }
  }

  // A piece too small to be a body crumbles into its powder, if all of its materials have one,
  // and else stays where it is, a static piece of the world: a cloud of tiny splinters left by a
  // fire would be as many bodies as splinters, each costing Box2D as much as a plank, for
  // nothing a player could see turn. Returns whether the piece was too small.
  const uint64_t salt = detail::Mix64(step ^ 0xb0d1e5ULL);
  auto crumble = [&](std::span<const std::ptrdiff_t> cells) {
    if (static_cast<int>(cells.size()) >= kLimits.min_cells) return false;
    for (const std::ptrdiff_t i : cells)
      if (props[grid.cells.origin[i].material].crumbles_into == 0) return true;
    for (const std::ptrdiff_t i : cells) {
      owner(i) = 0;
      Crumble(CellOf(grid, i), salt ^ static_cast<uint64_t>(i));
    }
    return true;
  };

  std::vector<Body> made;
  // A damaged body is rebuilt from the cells it kept: each 4-connected part of them is a body of
  // its own, moving as the old one did at its origin.
  for (Body& b : bw.list) {
    if (!b.damaged) continue;
    std::vector<Point> local;
    std::vector<std::ptrdiff_t> at;
    std::vector<int32_t> crack;  // a broken body comes apart along its cracks too
    for (size_t k = 0; k < b.at.size(); ++k)
      if (owner(b.at[k]) == b.key) {
        local.push_back(b.local[k]), at.push_back(b.at[k]);
        if (!b.crack.empty()) crack.push_back(b.crack[k]);
      }
    const bodies::BodyState st = bw.physics->State(b.physics);
    bw.physics->RemoveBody(b.physics);
    b.physics = -1;
    for (const std::ptrdiff_t i : at) owner(i) = 0;
    if (local.empty()) continue;
    for (const std::vector<size_t>& part : Parts(local, crack)) {
      std::vector<Point> pl;
      std::vector<std::ptrdiff_t> pa;
      for (const size_t k : part) pl.push_back(local[k]), pa.push_back(at[k]);
      if (crumble(pa)) continue;
      float sx = 0, sy = 0;  // a shard flies off from the impact
      if (!crack.empty()) {
        std::vector<Point> cells;
        for (const std::ptrdiff_t i : pa) cells.push_back(CellOf(grid, i));
        bodies::Spread(cells, b.impact, salt, sx, sy);
      }
      made.push_back(MakeBody(bw, grid, props, std::move(pl), std::move(pa), st.pose,
                              [&](float px, float py, float& vx, float& vy, float& spin) {
                                vx = st.vx - st.spin * (py - st.cy) + sx;
                                vy = st.vy + st.spin * (px - st.cx) + sy;
                                spin = st.spin;
                              }));
      // Its cells sit where the old body's were last written, not quite at its pose now.
      made.back().placed.reset();
    }
  }
  std::erase_if(bw.list, [](const Body& b) { return b.physics < 0; });
  auto still = [](float, float, float& vx, float& vy, float& spin) { vx = vy = spin = 0; };

  // What the body brush painted: each 4-connected part of it still rigid and of no body is one,
  // if it is no bigger than a loose piece may be and there is room; else it stays where it was
  // painted, static, as such a loose piece does.
  {
    std::vector<Point> cells;
    std::vector<std::ptrdiff_t> at;
    for (const std::ptrdiff_t i : painted)
      if (rigid(i) && owner(i) == 0) cells.push_back(CellOf(grid, i)), at.push_back(i);
    for (const std::vector<size_t>& part : bodies::SparseParts(at, grid.stride)) {
      detail::Rect box;
      for (const size_t k : part) box.Add(cells[k].x, cells[k].y, cells[k].x, cells[k].y);
      if (static_cast<int>(part.size()) > kLimits.max_cells ||
          box.x1 - box.x0 + 1 > kLimits.max_side || box.y1 - box.y0 + 1 > kLimits.max_side ||
          bw.list.size() + made.size() >= size_t{kMaxBodies}) {
        ++bodies_refused;
        continue;
      }
      std::vector<Point> pl;
      std::vector<std::ptrdiff_t> pa;
      for (const size_t k : part) pl.push_back(cells[k]), pa.push_back(at[k]);
      made.push_back(
          MakeBody(bw, grid, props, std::move(pl), std::move(pa), bodies::Pose{}, still));
    }
  }

  // Pieces of the static world that nothing holds up any more: each is flooded from a rigid cell
  // beside a lost one, at most once a step, and given up as soon as it is held (by an anchored
  // material beside it or the world's edge) or too big to move.
  std::unordered_set<std::ptrdiff_t> seen;
  for (const std::ptrdiff_t seed : freed) {
    if (!seen.insert(seed).second || owner(seed) != 0) continue;
    std::vector<std::ptrdiff_t> piece{seed};
    bool held = false;
    Point lo = CellOf(grid, seed), hi = lo;
    for (size_t k = 0; k < piece.size() && !held; ++k) {
      const Point p = CellOf(grid, piece[k]);
      lo.x = std::min(lo.x, p.x), lo.y = std::min(lo.y, p.y);
      hi.x = std::max(hi.x, p.x), hi.y = std::max(hi.y, p.y);
      if (p.x == 0 || p.y == 0 || p.x == grid.w - 1 || p.y == grid.h - 1 ||
          static_cast<int>(piece.size()) > kLimits.max_cells ||
          hi.x - lo.x + 1 > kLimits.max_side || hi.y - lo.y + 1 > kLimits.max_side) {
        held = true;
        break;
      }
      for (const auto& d : detail::kNeighbours) {
        const std::ptrdiff_t n = grid.Index(p.x + d[0], p.y + d[1]);
        const uint8_t m = grid.cells.origin[n].material;
        if (props[m].anchored) held = true;
        if (props[m].rigid && owner(n) == 0 && seen.insert(n).second) piece.push_back(n);
      }
    }
    if (held) continue;
    std::sort(piece.begin(), piece.end());  // row order: the body's cells in a fixed order
    if (crumble(piece)) continue;
    // Past the most bodies there may be, a loose piece stays where it is, as one too big does,
    // until it or a cell beside it goes once there is room.
    if (bw.list.size() + made.size() >= size_t{kMaxBodies}) continue;
    std::vector<Point> local;
    for (const std::ptrdiff_t i : piece) local.push_back(CellOf(grid, i));
    made.push_back(
        MakeBody(bw, grid, props, std::move(local), std::move(piece), bodies::Pose{}, still));
  }
  for (Body& b : made) bw.list.push_back(std::move(b));

  // `look` is, by tile, where a cell may have changed what bodies collide with since the tile
  // was last read into `solid`: what the steps since marked for their next update (a cell that
  // changed is marked, with its neighbours) and the awake bodies' cells (a body just made out of
  // the static world no longer counts in its outline). A tile is read only when a body may need
  // its outline (below), so far from the bodies the marks of many steps pile up, and are read
  // once: most of a busy world's marks are of liquid and air that no body comes near.
  std::vector<detail::Rect>& look = bw.look;
  const size_t chunks = static_cast<size_t>(grid.cw) * grid.ch;
  const int tiles_w = Tiles(grid.w);
  auto tile = [&](int x, int y) { return static_cast<size_t>((y / kTile) * tiles_w + x / kTile); };
  // Adds a box of cells (in the grid, maybe empty) to `look`, split by tile.
  auto touch = [&](int x0, int y0, int x1, int y1) {
    for (int ty = y0 / kTile * kTile; ty <= y1; ty += kTile)
      for (int tx = x0 / kTile * kTile; tx <= x1; tx += kTile)
        look[tile(tx, ty)].Add(std::max(x0, tx), std::max(y0, ty), std::min(x1, tx + kTile - 1),
                               std::min(y1, ty + kTile - 1));
  };
  const int here = static_cast<int>(step & 1);
  for (const detail::Chunk& k : grid.chunks)
    for (const detail::Rect& m : k.pending[here])  // a chunk's marks, in it
      touch(std::max(m.x0, k.x0), std::max(m.y0, k.y0), std::min(m.x1, k.x1), std::min(m.y1, k.y1));
  // Where the bodies were written back at the end of the last step is marked for the cells' step
  // only now, after `look` has its marks: what is read there is what an awake body's cells cover
  // (below) and what the cells' step does round them. Marked with the rest, the box each body
  // left, pushed aside and came to, widened by the rules' reach, was read at every step: a
  // twentieth more instructions for the fifty blocks of `bodies` tumbling down their slopes.
  for (const detail::Rect& r : bw.written) MarkCells(r.x0, r.y0, r.x1, r.y1, /*and_next=*/false);
  bw.written.clear();
  if (bw.list.empty()) return false;

  // A body in a liquid is pushed up by the liquid it displaces: measured at the end of the last
  // step (BodiesAfter) if it was awake and whole then, and else now.
  std::vector<Body*>& awake = bw.awake;
  awake.clear();
  for (Body& b : bw.list) {
    bool floated = std::exchange(b.floated, false);
    if (!bw.physics->State(b.physics).awake) {
      // A floating body put to sleep: its liquid is looked at as its outline is. (Put to sleep,
      // it lost the lift it had been given.)
      if (b.rest_lift <= 0 || step % kSleeperRefresh != 0) continue;
      if (std::abs(Float(b, false) - b.rest_lift) <= kLiftChange * b.rest_lift) continue;
      bw.physics->SetAwake(b.physics, true);
      floated = false;
    }
    awake.push_back(&b);
    b.rest_lift = 0;
    if (!floated) b.lift = Float(b);
    touch(b.bounds.x0, b.bounds.y0, b.bounds.x1, b.bounds.y1);
  }

  // The static world's outline where what bodies collide with changed (a chunk's marked cells
  // are read again, and only a chunk where that changed is traced again: tracing costs far more
  // than reading, and is done beside the cells' step, in BodiesPhysics), then Box2D's step.
  // Only where a body is, or may be by the end of the step, does Box2D need the outline: a pile
  // of sand growing far from any body is traced once a body comes near it.
  // Around a sleeping body the outline is brought up to date only every kSleeperRefresh steps:
  // Box2D does not look at it until the body wakes (or its ground goes, which takes a refresh to
  // see), and a body asleep near sand that never settles would else have its chunks traced
  // again at every step. A chunk where only powder came to rest or went (kStaleLoose), but fewer
  // than kLooseMany grains in a tile, is traced again only every kLooseRefresh steps, round any
  // body: sand piled under water shuffles without end, grains swapping with the water round
  // them, and a soak of wood in water over such piles spent most of its time tracing their
  // chunks and remaking their Box2D shapes at every step.
  // Lists the tiles with marks that meet `reach` (in the grid), each once a step; they are read
  // below.
  std::vector<detail::TileRead>& reads = bw.reads;
  reads.clear();
  int64_t marked = 0;  // cells to read
  auto read = [&](const detail::Rect& reach) {
    for (int ty = reach.y0 / kTile; ty <= reach.y1 / kTile; ++ty)
      for (int tx = reach.x0 / kTile; tx <= reach.x1 / kTile; ++tx) {
        const size_t t = tile(tx * kTile, ty * kTile);
        if (bw.reached[t] == step) continue;  // listed for another body
        // In no body's reach at the step before.
        const bool fresh = bw.reached[t] == kNever || bw.reached[t] + 1 < step;
        bw.reached[t] = step;
        const detail::Rect& r = look[t];
        if (r.Empty()) continue;
        const size_t at =
            static_cast<size_t>((ty * kTile / kChunkSize) * grid.cw + tx * kTile / kChunkSize);
        reads.push_back({t, at, fresh, 0});
        marked += static_cast<int64_t>(r.x1 - r.x0 + 1) * (r.y1 - r.y0 + 1);
      }
  };
  // `near`: the chunks within the margin of a body whose outline is brought up to date in this
  // step; only the marks within a margin are read. Elsewhere the changes are seen once they are
  // read, and one that came and went marks nothing: its outline would have been traced again the
  // same.
  std::vector<uint8_t>& near = bw.near;
  near.assign(chunks, 0);
  const bool refresh_sleepers = step % kSleeperRefresh == 0;
  for (const Body& b : bw.list) {
    const bodies::BodyState st = bw.physics->State(b.physics);
    if (!st.awake && !refresh_sleepers) continue;
    // Its reach: the box of its cells, widened by twice its move in a step and by 4 cells. Its
    // cells may lag it by 2.2 cells at most (a third of a cell kept while it is awake, a quarter
    // turned while moved by whole cells, the half cell that move rounds by, and placement's
    // sqrt(5)/2), and Box2D's broad phase looks a cell beyond its shapes.
    const int margin = 4 + static_cast<int>(2.0f * (std::abs(st.vx) + std::abs(st.vy)));
    const detail::Rect& at = b.bounds;
    const detail::Rect reach{std::max(at.x0 - margin, 0), std::max(at.y0 - margin, 0),
                             std::min(at.x1 + margin, grid.w - 1),
                             std::min(at.y1 + margin, grid.h - 1)};
    for (int cy = reach.y0 / kChunkSize; cy <= reach.y1 / kChunkSize; ++cy)
      for (int cx = reach.x0 / kChunkSize; cx <= reach.x1 / kChunkSize; ++cx)
        near[static_cast<size_t>(cy * grid.cw + cx)] = 1;
    read(reach);
  }
  // Each tile's read writes the cells of its own tile in `solid` alone: they are spread over the
  // threads once there are enough of them to be worth waking one.
  auto read_tile = [&](int q) {
    detail::TileRead& tr = reads[static_cast<size_t>(q)];
    tr.stale = ReadSolid(tables(), grid, bw, look[tr.tile], tr.fresh);
    look[tr.tile] = detail::Rect{};
  };
  const int tiles_read = static_cast<int>(reads.size());
  if (marked >= kReadApart) {
    pool->Run(tiles_read, read_tile);
  } else {
    for (int q = 0; q < tiles_read; ++q) read_tile(q);
  }
  for (const detail::TileRead& tr : reads) bw.stale[tr.chunk] |= tr.stale;
  const uint8_t due = step % kLooseRefresh == 0 ? kStaleNow | kStaleLoose : kStaleNow;
  std::vector<uint8_t>& changed = bw.changed;
  changed.assign(chunks, 0);
  for (size_t at = 0; at < chunks; ++at)
    if (near[at] != 0 && (bw.stale[at] & due) != 0) changed[at] = 1, bw.stale[at] = 0;
  return true;
}

void World::Impl::BodiesPhysics() {
  BodyWorld& bw = *bodies;
  // The chunks' outlines are traced again from `solid`, which the cells' step running beside
  // this does not touch. Tracing a chunk again retraces its neighbours too, and their traces
  // look into their own neighbours (Physics::UpdateStatic): chunks that may not have been read
  // in this step. They are not read for it: what a trace takes from a chunk no body is near
  // shapes only outline no body is near either, and once a body comes near, the chunk's marks,
  // kept till then, are read, and it and its neighbours are traced again if they changed it.
  bw.physics->UpdateStatic(bw.solid.View(), bw.changed);
  bw.before.clear();
  for (const Body& b : bw.list) bw.before.push_back(bw.physics->State(b.physics));
  bw.physics->Step();
}

void World::Impl::BodiesAfter() {
  BodyWorld& bw = *bodies;
  const auto& props = tables().props;
  auto owner = [&](std::ptrdiff_t i) -> uint32_t& { return bw.owner[OwnerIndex(grid, i)]; };
  // A body that lost a cell in the cells' step, which ran beside Box2D's, stays where it is: the
  // cell may have gone from its place (ice melted to water that flowed away), so its cells are no
  // longer all its own. The next step rebuilds it from what it kept, at its pose.
  for (const auto& l : lost)
    for (const std::ptrdiff_t i : l)
      if (const uint32_t o = owner(i); o != 0 && !props[grid.cells.origin[i].material].rigid)
        for (Body& b : bw.list) b.damaged = b.damaged || b.key == o;

  // The lift for the next step, from the liquid as the cells' step left it round the bodies'
  // cells, before any moves: just after they are written back, the liquid they pushed aside has
  // not yet flowed back (read then, a floating block of ice tilted with the water piled on one
  // side of it). Their shapes are at their pose now, which is where the next step starts.
  // Each body's is its own (what it reads of the grid, what it sets in Box2D): they are spread
  // over the threads once there are enough of them to be worth waking one.
  std::vector<Body*> floating;
  for (Body* b : bw.awake)
    if (!b->damaged && bw.physics->State(b->physics).awake) floating.push_back(b);
  auto float_body = [&](int n) {
    Body& b = *floating[static_cast<size_t>(n)];
    b.lift = Float(b), b.floated = true;
  };
  if (floating.size() >= kFloatApart) {
    pool->Run(static_cast<int>(floating.size()), float_body);
  } else {
    for (size_t n = 0; n < floating.size(); ++n) float_body(static_cast<int>(n));
  }
  // Where each awake body's cells land. A body that was awake but none of whose cells moved by
  // kStillAwake (kStill if it floats or sleeps now) since they were written keeps them where they
  // are (its cells were always its own: the outline read above did not count them), as does one
  // whose cells would land where they are. What each body does here is its own (its calm, where
  // its cells land): the bodies are spread over the threads once they have enough cells to be
  // worth waking one.
  std::vector<Body*> settling;
  size_t settling_cells = 0;
  for (Body* b : bw.awake)
    if (!b->damaged) settling.push_back(b), settling_cells += b->at.size();
  std::vector<std::vector<Point>> places(settling.size());
  std::vector<detail::Rect> reach(settling.size());  // what writing it back may touch (below)
  std::vector<uint8_t> moves(settling.size(), 0);
  auto settle = [&](int n) {
    Body* b = settling[static_cast<size_t>(n)];
    b->given.reset();
    const bodies::BodyState st = bw.physics->State(b->physics);
    bool sleeps = !st.awake;
    if (b->lift <= 0) {
      b->calm_at.reset();
    } else if (!b->calm_at || std::hypot(st.pose.x - b->calm_at->x, st.pose.y - b->calm_at->y) +
                                      std::abs(st.pose.angle - b->calm_at->angle) * b->reach >
                                  kCalmBand) {
      b->calm_at = st.pose, b->calm_since = step;
    } else if (step - b->calm_since >= kCalmSteps) {
      // Asleep where it is (its cells are written there below if they are not yet). The calm is
      // kept: a raft of floating bodies touching each other wakes each one put to sleep while
      // another is still awake, and would sleep only if all went to sleep in the same step.
      bw.physics->SetAwake(b->physics, false);
      b->rest_lift = b->lift;
      sleeps = true;
    }
    const bool close = sleeps || b->lift > 0;  // its cells are to keep close to it
    if (b->placed) {
      const float dx = st.pose.x - b->placed->x, dy = st.pose.y - b->placed->y;
      const float turn = std::abs(st.pose.angle - b->placed->angle) * b->reach;
      if (std::sqrt(dx * dx + dy * dy) + turn < (close ? kStill : kStillAwake)) return;
    }
    // Where its cells land is geometry: moved by whole cells from its last full placement, if it
    // has one, has barely turned and does not keep close, and else placed in full.
    std::vector<Point>& to = places[static_cast<size_t>(n)];
    if (!close && !b->in_full.empty() &&
        std::abs(st.pose.angle - b->in_full_at.angle) * b->reach < kTurnKept) {
      const auto dx = static_cast<int32_t>(std::lround(st.pose.x - b->in_full_at.x));
      const auto dy = static_cast<int32_t>(std::lround(st.pose.y - b->in_full_at.y));
      to = b->in_full;
      for (Point& p : to) p.x += dx, p.y += dy;
    } else {
      to = bodies::PlaceCells(b->local, st.pose);
      b->in_full_at = st.pose;
      b->in_full = to;
    }
    // Its cells would land where they are (a block sliding slowly, moved by whole cells, is most
    // steps where it was): lifted and written back, it would be put back as it was, and the box
    // round it marked for the cells' step for nothing.
    bool same = to.size() == b->at.size();
    for (size_t k = 0; same && k < to.size(); ++k) {
      const Point p = CellOf(grid, b->at[k]);
      same = p.x == to[k].x && p.y == to[k].y;
    }
    if (same) {
      b->placed = st.pose;
      return;
    }
    moves[static_cast<size_t>(n)] = 1;
    detail::Rect r = b->bounds;
    for (const Point& p : to) r.Add(p.x, p.y, p.x, p.y);
    reach[static_cast<size_t>(n)] = {
        std::max(r.x0 - kWriteReach, 0), std::max(r.y0 - kWriteReach, 0),
        std::min(r.x1 + kWriteReach, grid.w - 1), std::min(r.y1 + kWriteReach, grid.h - 1)};
  };
  if (settling_cells >= kPlaceApart) {
    pool->Run(static_cast<int>(settling.size()), settle);
  } else {
    for (size_t n = 0; n < settling.size(); ++n) settle(static_cast<int>(n));
  }
  std::vector<Body*> moving;
  size_t kept = 0;
  for (size_t n = 0; n < settling.size(); ++n) {
    if (moves[n] == 0) continue;
    moving.push_back(settling[n]);
    if (kept != n) places[kept] = std::move(places[n]), reach[kept] = reach[n];
    ++kept;
  }
  places.resize(kept);
  reach.resize(kept);

  // The grid's arrays, held here: a store to a cell (its bytes) could be to anything else in
  // memory for all the compiler knows, and it would load each array's place again after each.
  Cell* const cells = grid.cells.origin;
#define SANDFALL_PLANE_ARRAY(Plane, member) auto* const member##_of = grid.member.origin;
  SANDFALL_PLANES(SANDFALL_PLANE_ARRAY)
#undef SANDFALL_PLANE_ARRAY
#define SANDFALL_PLANE_EMPTY(Plane, member) \
  const Plane::Value member##_empty = Plane::Fresh(tables(), 0);
  SANDFALL_PLANES(SANDFALL_PLANE_EMPTY)
#undef SANDFALL_PLANE_EMPTY
  uint32_t* const owners = &bw.owner[OwnerIndex(grid, 0)];
  const std::ptrdiff_t stride = grid.stride;
  const int gw = grid.w, gh = grid.h;
  // What the write-back asks of a material, a byte each (the props lie far apart).
  using T = detail::Tables;
  const std::array<uint8_t, 256>& solid_of = tables().body_read;
  const std::array<uint8_t, 256>& what = tables().body_write;
  // Write the moving bodies back where Box2D put them. A cell lands on the grid cell
  // PlaceCells gives it; what was there, powder, liquid or gas, is pushed to the nearest empty
  // cell; if that grid cell is taken by something solid (the world, or a body) the body's cell
  // takes the nearest empty cell itself. Every cell ends up somewhere, one cell each.
  // Ring by ring, row by row, left to right; of each ring's rows in between, its two ends. Only
  // the cells in `in` are looked at: -1 if none of them is empty.
  auto nearest_empty = [&](int x, int y, const detail::Rect& in) -> std::ptrdiff_t {
    auto free = [&](std::ptrdiff_t n) { return cells[n].material == 0 && owners[n] == 0; };
    const int most = std::max({x - in.x0, in.x1 - x, y - in.y0, in.y1 - y});
    for (int r = 1; r <= most; ++r) {
      const int left = std::max(x - r, in.x0), right = std::min(x + r, in.x1);
      for (int ny = std::max(y - r, in.y0); ny <= std::min(y + r, in.y1); ++ny) {
        const std::ptrdiff_t row = ny * stride;
        if (ny == y - r || ny == y + r) {
          for (int nx = left; nx <= right; ++nx)
            if (free(row + nx)) return row + nx;
        } else {
          if (x - r >= in.x0 && free(row + x - r)) return row + x - r;
          if (x + r <= in.x1 && free(row + x + r)) return row + x + r;
        }
      }
    }
    return -1;
  };
  const detail::Rect everywhere{0, 0, gw - 1, gh - 1};
  // What writing a body back did: the box of its cells now, and of where it was, what it pushed
  // aside and where it is now; whether a cell it moved drives the air, holds or makes charge.
  // (A local of the loop while it is written, kept in registers.)
  struct Doing {
    detail::Rect bounds, box;
    uint8_t what = 0;     // Tables::body_write of its cells' materials, or'd
    bool charge = false;  // a cell it moved holds charge or makes it
  };
  struct Written {
    Doing done;
    std::vector<size_t> late;  // its cells that found no empty cell in its reach (below)
  };
  std::vector<Written> written(moving.size());
  // Claims place p for the body `key` if nothing solid is there: its grid index, or -1.
  auto claim = [&](Point p, uint32_t key) -> std::ptrdiff_t {
    // Outside the grid (a negative place is a big unsigned one).
    if (static_cast<unsigned>(p.x) >= static_cast<unsigned>(gw) ||
        static_cast<unsigned>(p.y) >= static_cast<unsigned>(gh))
      return -1;
    const std::ptrdiff_t i = p.y * stride + p.x;
    if (owners[i] != 0 || solid_of[cells[i].material] == T::kBodyStatic) return -1;
    owners[i] = key;
    return i;
  };
  // Puts lifted cell `l` of the body `key` at its place p, grid cell `target` (claimed; -1:
  // none), pushing aside what is there, with the empty cell it or that takes looked for in `in`.
  // Returns the grid cell it went to, or -1 if there is no empty cell in `in` (and the place is
  // not taken).
  auto put = [&](const LiftedCell& l, Point p, std::ptrdiff_t target, uint32_t key,
                 const detail::Rect& in, Doing& out) -> std::ptrdiff_t {
    std::ptrdiff_t i = target;
    if (i < 0) {
      i = nearest_empty(std::clamp(p.x, 0, gw - 1), std::clamp(p.y, 0, gh - 1), in);
      if (i < 0) return -1;
      owners[i] = key;
      p = CellOf(grid, i);
    } else if (cells[i].material != 0) {
      // What is there goes to the nearest empty cell; its own is written over just below.
      const std::ptrdiff_t free = nearest_empty(p.x, p.y, in);
      if (free < 0) return -1;
      out.charge =
          out.charge || charge_of[i] != 0 || (what[cells[i].material] & T::kBodyCharges) != 0;
      cells[free] = cells[i];
#define SANDFALL_PLANE_MOVE(Plane, member) member##_of[free] = member##_of[i];
      SANDFALL_PLANES(SANDFALL_PLANE_MOVE)
#undef SANDFALL_PLANE_MOVE
      const Point f = CellOf(grid, free);
      out.box.Add(f.x, f.y, f.x, f.y);
    }
    cells[i] = l.cell;
#define SANDFALL_PLANE_PUT(Plane, member) member##_of[i] = l.member;
    SANDFALL_PLANES(SANDFALL_PLANE_PUT)
#undef SANDFALL_PLANE_PUT
    out.bounds.Add(p.x, p.y, p.x, p.y);
    out.what |= what[l.cell.material];
    out.charge = out.charge || l.charge != 0;
    return i;
  };
  // The bodies are lifted out and written back in groups, side by side on all the threads. A
  // body reads and writes only cells in its reach: the box of where its cells were and go,
  // widened by kWriteReach. Its group is every body whose reach meets its own or another's of
  // the group, so no two groups read or write a cell in common. In a group every body is lifted
  // out of the grid, every plane of its cells with it, before any is written back, so that bodies
  // moving together do not stand in each other's way; then one is written after another in the
  // list's order, which alone decides who gets a cell two want. A cell that finds no empty cell
  // in its body's reach (a block sunk in a full tank, pushing water where the cells it left are
  // not near enough) is put afterwards, one body after another in the list's order, with the
  // whole world to look in.
  // The groups, by union-find over the reaches that meet, found left to right: each group's
  // root is its first body in the list.
  std::vector<size_t> up(moving.size()), by_x(moving.size());
  std::iota(up.begin(), up.end(), size_t{0});
  std::iota(by_x.begin(), by_x.end(), size_t{0});
  std::sort(by_x.begin(), by_x.end(), [&](size_t a, size_t b) {
    return reach[a].x0 != reach[b].x0 ? reach[a].x0 < reach[b].x0 : a < b;
  });
  auto root = [&](size_t a) {
    while (up[a] != a) a = up[a] = up[up[a]];
    return a;
  };
  for (size_t i = 0; i < by_x.size(); ++i) {
    const detail::Rect& a = reach[by_x[i]];
    for (size_t j = i + 1; j < by_x.size() && reach[by_x[j]].x0 <= a.x1; ++j) {
      const detail::Rect& b = reach[by_x[j]];
      if (a.y0 > b.y1 || b.y0 > a.y1) continue;
      const size_t ra = root(by_x[i]), rb = root(by_x[j]);
      up[std::max(ra, rb)] = std::min(ra, rb);
    }
  }
  std::vector<std::vector<size_t>> groups;  // each in the list's order
  std::vector<size_t> group_of(moving.size()), group_cells;
  for (size_t n = 0; n < moving.size(); ++n) {
    const size_t r = root(n);
    if (r == n) group_of[n] = groups.size(), groups.emplace_back(), group_cells.push_back(0);
    group_of[n] = group_of[r];
    groups[group_of[n]].push_back(n);
    group_cells[group_of[n]] += places[n].size();
  }
  auto write_group = [&](const std::vector<size_t>& group) {
    for (const size_t n : group) {
      Body* b = moving[n];
      b->lifted.resize(b->at.size());
      LiftedCell* const lifted = b->lifted.data();
      const std::ptrdiff_t* const at = b->at.data();
      for (size_t k = 0, count = b->at.size(); k < count; ++k) {
        const std::ptrdiff_t i = at[k];
        LiftedCell& l = lifted[k];
        l.cell = cells[i];
        cells[i] = Cell{};
#define SANDFALL_PLANE_LIFT(Plane, member) \
  l.member = member##_of[i];               \
  member##_of[i] = member##_empty;
        SANDFALL_PLANES(SANDFALL_PLANE_LIFT)
#undef SANDFALL_PLANE_LIFT
        owners[i] = 0;
      }
    }
    std::vector<std::ptrdiff_t> target;
    for (const size_t n : group) {
      Body* b = moving[n];
      const uint32_t key = b->key;
      const Point* const to = places[n].data();
      const size_t count = places[n].size();
      // The places are claimed first, so that nothing pushed aside lands on one still to come.
      target.resize(count);
      for (size_t k = 0; k < count; ++k) target[k] = claim(to[k], key);
      Doing doing;
      doing.box = b->bounds;
      const LiftedCell* const lifted = b->lifted.data();
      std::ptrdiff_t* const at = b->at.data();
      const detail::Rect in = reach[n];
      for (size_t k = 0; k < count; ++k) {
        const std::ptrdiff_t i = put(lifted[k], to[k], target[k], key, in, doing);
        if (i >= 0) {
          at[k] = i;
          continue;
        }
        if (target[k] >= 0) owners[target[k]] = 0;  // claimed again afterwards
        written[n].late.push_back(k);
      }
      b->bounds = doing.bounds;
      written[n].done = doing;
    }
  };
  // The biggest groups first, so that no thread is left with a big one at the end.
  std::vector<size_t> order(groups.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return group_cells[a] != group_cells[b] ? group_cells[a] > group_cells[b] : a < b;
  });
  if (groups.size() > 1 && settling_cells >= kPlaceApart) {
    pool->Run(static_cast<int>(groups.size()),
              [&](int q) { write_group(groups[order[static_cast<size_t>(q)]]); });
  } else {
    for (const std::vector<size_t>& group : groups) write_group(group);
  }
  for (size_t n = 0; n < moving.size(); ++n) {
    Body* b = moving[n];
    Doing& w = written[n].done;
    for (const size_t k : written[n].late)
      b->at[k] =
          put(b->lifted[k], places[n][k], claim(places[n][k], b->key), b->key, everywhere, w);
    b->bounds = w.bounds;
    w.box.Add(b->bounds);
    b->lifted.clear();
    b->placed = bw.physics->State(b->physics).pose;
    // The air reads again what blocks it where a body moved; while all of it is still, nothing
    // it reads can matter until it stirs, so the chunks are only marked for it to read once air
    // moves near them, as where liquid moved (unless the body holds a fan, which drives it).
    // The step looks for charge only while a cell holds some or makes it (Grid::charged): it
    // looks again if the body or what it pushed aside does.
    if (air.Active() || (w.what & T::kBodyFan) != 0)
      DirtyAir(w.box.x0, w.box.y0, w.box.x1, w.box.y1);
    else
      StaleAir(w.box.x0, w.box.y0, w.box.x1, w.box.y1);
    if (w.charge || (w.what & T::kBodyCharges) != 0) grid.charged = true;
    bw.written.push_back(w.box);
  }
  for (size_t n = 0; n < bw.list.size(); ++n) {
    if (bw.list[n].damaged) continue;  // it hit something as it burnt: rebuilt, it breaks no more
    BreakStruck(bw.list[n], bw.before[n]);
    Shatter(bw.list[n], bw.before[n]);
  }
}

void World::Impl::MakeBodyWorld() {
  bodies.reset(new detail::BodyWorld);
  bodies->owner.assign(OwnerSize(grid), 0);
  bodies->solid = bodies::Mask(grid.w, grid.h);
  bodies->stale.assign(static_cast<size_t>(grid.cw) * grid.ch, 0);
  bodies->look.assign(static_cast<size_t>(Tiles(grid.w)) * Tiles(grid.h), detail::Rect{});
  bodies->reached.assign(bodies->look.size(), kNever);
  bodies->physics = std::make_unique<bodies::Physics>(bodies::PhysicsDef{}, grid.w, grid.h);
}

void World::Impl::TraceBodyWorld() {
  BodyWorld& bw = *bodies;
  ReadSolid(tables(), grid, bw, detail::Rect{0, 0, grid.w - 1, grid.h - 1});
  std::vector<uint8_t> all(static_cast<size_t>(grid.cw) * grid.ch, 1);
  bw.physics->UpdateStatic(bw.solid.View(), all);
}

double World::Impl::Float(detail::Body& b, bool push) {
  // The liquid a body displaces. Its cells in a row run between two liquid cells are below that
  // liquid's surface (a body in a pool has liquid on both sides of each row under the surface,
  // air beside the rows above it); that count, weighted by the liquid's density, is what is
  // returned, to see the liquid change round a body at rest. Liquid at one end and air or gas at
  // the other means the surface is higher on one side than the other (water pushed aside that
  // has not yet flowed back under the body): the row counts half. Liquid at one end and a solid
  // at the other (a wall, another body) says nothing of the far side's surface: the row counts
  // whole.
  //
  // What pushes it up is the liquid under the surface round it, as Archimedes has it: the part of
  // its shapes below the surface, at the pose Box2D has it in now (Physics::Float), not its
  // cells. Its cells lag it and move by whole cells: counted, they made the lift jump a cell's
  // worth at a time, and lag the body's turn.
  const auto& props = tables().props;
  double cells = 0, density = 0;
  struct Side {
    int x = 0, y = -1;  // its topmost liquid cell beside the body's outer run, y < 0 if none
    int open = -1;      // the lowest row with air or gas beside the outer run, -1 if none
  };
  Side side[2];
  auto at = [&](int x, int y) -> const Props& { return props[grid.At(x, y).material]; };
  // The body's runs of cells, row by row: its cells are those of its box it owns.
  const detail::Rect& r = b.bounds;
  for (int y = r.y0; y <= r.y1; ++y) {
    const uint32_t* owner = &bodies->owner[OwnerIndex(grid, 0, y)];
    int outer[2] = {-1, -1};  // the cells beside the row's first and last runs
    for (int x = r.x0; x <= r.x1;) {
      if (owner[x] != b.key) {
        ++x;
        continue;
      }
      int e = x + 1;
      while (e <= r.x1 && owner[e] == b.key) ++e;
      if (outer[0] < 0) outer[0] = x - 1;
      outer[1] = e;
      const Props& left = at(x - 1, y);
      const Props& right = at(e, y);
      const Props* liquid = left.kind == Kind::kLiquid    ? &left
                            : right.kind == Kind::kLiquid ? &right
                                                          : nullptr;
      if (liquid != nullptr) {
        const bool open = (liquid == &left ? right : left).airy;
        const double n = (open ? 0.5 : 1.0) * static_cast<double>(e - x);
        cells += n;
        density += n * liquid->density;
      }
      x = e;
    }
    for (int s = 0; s < 2; ++s) {
      if (outer[s] < 0) continue;
      const Props& beside = at(outer[s], y);
      if (beside.kind == Kind::kLiquid && side[s].y < 0) side[s].x = outer[s], side[s].y = y;
      if (beside.airy) side[s].open = y;
    }
  }
  if (!push) return density;
  if (cells == 0 || (side[0].y < 0 && side[1].y < 0)) {
    bodies->physics->Dry(b.physics);
    return density;
  }
  // The surface on a side: the mean over kSurfaceColumns columns out from the body of the top of
  // the liquid in each (up its column from the row of the side's topmost liquid beside the body
  // while it is liquid, or down from it through air and gas), at most the body's height above
  // that row (higher, the body is wholly under on that side). The kSurfaceSkip columns nearest
  // the body are left out if there are more: water pushed aside as a body's cells are written
  // back piles up against its sides for a step or two, and the column beside it alone had a
  // block of ice floating a row higher than the water round it.
  float level[2] = {0, 0};
  const int height = r.y1 - r.y0 + 1;
  for (int s = 0; s < 2; ++s) {
    if (side[s].y < 0) continue;
    int tops[kSurfaceSkip + kSurfaceColumns];
    int columns = 0;
    for (int k = 0; k < kSurfaceSkip + kSurfaceColumns; ++k) {
      const int x = side[s].x + (s == 0 ? -k : k);
      if (x < 0 || x >= grid.w) break;
      int y = side[s].y;
      if (at(x, y).kind == Kind::kLiquid) {
        const int top = std::max(0, side[s].y - height);
        while (y > top && at(x, y - 1).kind == Kind::kLiquid) --y;
      } else {
        while (y < std::min(grid.h - 1, side[s].y + height) && at(x, y).airy) ++y;
        if (at(x, y).kind != Kind::kLiquid) break;  // a wall, or the pool's floor: no surface
      }
      tops[columns++] = y;  // the top edge of that cell
    }
    const int from = columns > kSurfaceSkip ? kSurfaceSkip : 0;
    double sum = 0;
    for (int k = from; k < columns; ++k) sum += tops[k];
    level[s] = static_cast<float>(sum / (columns - from));
  }
  // Level, at the mean of the two sides: the surface round a body is uneven by a row or so from
  // step to step as the liquid's cells shuffle, and a line from one side's to the other's tilted
  // with it, rocking floating bodies that way (of sixteen blocks of wood cut loose in a tank, a
  // tenth to a third of a radian for as long as it was watched, and three never fell asleep).
  // A side with no liquid is open (air or gas beside the body below the other side's surface:
  // its level is the body's bottom, so half the rows under count, as counted above) or closed (a
  // solid: the other side's level alone).
  for (int s = 0; s < 2; ++s) {
    if (side[s].y >= 0) continue;
    const int other = s ^ 1;
    const bool open = side[s].open >= side[other].y;
    level[s] = open ? static_cast<float>(r.y1 + 1) : level[other];
  }
  bodies->physics->Float(b.physics, 0.5f * (level[0] + level[1]),
                         static_cast<float>(density / cells), kLiquidDrag);
  return density;
}

void World::Impl::Crumble(Point p, uint64_t salt) {
  const std::ptrdiff_t i = grid.Index(p.x, p.y);
  grid.cells.origin[i] =
      FreshOutside(p.x, p.y, tables().props[grid.cells.origin[i].material].crumbles_into, salt);
  if (Charged(i)) grid.charged = true;
  DirtyAir(p.x, p.y, p.x, p.y);
  MarkCells(p.x, p.y, p.x, p.y, /*and_next=*/false);
}

namespace {

/// No cell of the body changed speed in the step by more than this (its middle's change, and
/// its spin's at the furthest cell), not counting gravity: no impact FindImpact sees is harder.
float ImpactBound(const Body& b, const bodies::BodyState& before, const bodies::BodyState& after) {
  const float dvx = after.vx - before.vx, dvy = after.vy - before.vy - bodies::PhysicsDef{}.gravity;
  return std::abs(dvx) + std::abs(dvy) +
         std::abs(after.spin - before.spin) * 2.0f * (b.reach + 1.0f);
}

}  // namespace

void World::Impl::Shatter(detail::Body& b, const bodies::BodyState& before) {
  // A hard impact breaks a brittle body (bodies/shatter.h): its cells near the point of impact
  // turn into their powder now, and at the next step it is rebuilt as a damaged body is, each
  // shard between the cracks a body of its own.
  if (b.damaged || static_cast<int>(b.at.size()) < bodies::kMinShatterCells) return;
  const bodies::BodyState after = bodies->physics->State(b.physics);
  if (!after.awake) return;  // asleep: at rest, or put to rest by Box2D (which stops it)
  // A body struck by another while the ground holds it changes speed little: what it takes then
  // is the other's push (a stone dropped on a pane lying on the floor). Too gentle a blow for
  // the most brittle material breaks nothing, whatever the body is made of.
  const bodies::Physics::Struck struck = bodies->physics->StruckBy(b.physics);
  const float bound = ImpactBound(b, before, after);
  if (bound <= tables().least_shatter && struck.speed <= tables().least_shatter) return;
  const auto& props = tables().props;
  float least = 0;  // the lowest shatter_speed of its cells
  for (const std::ptrdiff_t i : b.at) {
    const float s = props[grid.cells.origin[i].material].shatter_speed;
    if (s > 0 && (least == 0 || s < least)) least = s;
  }
  if (least == 0) return;
  if (bound <= least && struck.speed <= least) return;
  std::vector<Point> cells;
  for (const std::ptrdiff_t i : b.at) cells.push_back(CellOf(grid, i));
  bodies::Impact impact = bodies::FindImpact(cells, before, after, bodies::PhysicsDef{}.gravity);
  if (struck.speed > impact.speed)
    impact = bodies::StruckAt(cells, struck.speed, struck.x, struck.y);
  if (impact.speed <= least) return;
  std::vector<uint8_t> flags(b.at.size(), 0);
  for (size_t k = 0; k < b.at.size(); ++k) {
    const Props& p = props[grid.cells.origin[b.at[k]].material];
    if (p.shatter_speed <= 0 || p.shatter_speed >= impact.speed) continue;
    flags[k] = bodies::kBreaks | (p.crumbles_into != 0 ? bodies::kPowders : 0);
  }
  const uint64_t seed = detail::Mix64(def.seed ^ detail::Mix64(step ^ (uint64_t{b.key} << 32)));
  b.crack = bodies::Crack(cells, flags, impact, impact.speed / least, seed);
  b.impact = impact;
  b.damaged = true;
  for (size_t k = 0; k < b.at.size(); ++k) {
    if (b.crack[k] != bodies::kPowder) continue;
    const std::ptrdiff_t i = b.at[k];
    bodies->owner[OwnerIndex(grid, i)] = 0;
    Crumble(cells[k], seed ^ static_cast<uint64_t>(i));
  }
}

void World::Impl::BreakStruck(detail::Body& b, const bodies::BodyState& before) {
  const auto& props = tables().props;
  if (b.at.empty() || tables().least_shatter <= 0) return;
  const bodies::BodyState after = bodies->physics->State(b.physics);
  if (!after.awake) return;
  // Nothing it hit breaks: most bodies stop here.
  if (ImpactBound(b, before, after) <= tables().least_shatter) return;
  const float gravity = bodies::PhysicsDef{}.gravity;
  std::vector<Point> cells;
  for (const std::ptrdiff_t i : b.at) cells.push_back(CellOf(grid, i));
  const bodies::Impact impact = bodies::FindImpact(cells, before, after, gravity);
  if (impact.speed <= tables().least_shatter || (impact.nx == 0 && impact.ny == 0)) return;
  // What it hit lies behind its cells, against the push: a cell or two past each of them, the
  // first there that is not the body's own. Only brittle cells of the static world knocked
  // harder than their shatter_speed break (another body breaks by its own Shatter).
  const float reach = 1.5f + std::min(6.0f, std::abs(before.vx) + std::abs(before.vy));
  std::vector<Point> hits;
  float takes = 0;
  for (const Point& c : cells) {
    for (float t = 1.0f; t <= reach; t += 0.5f) {
      const int x = static_cast<int>(std::floor(c.x + 0.5f - impact.nx * t));
      const int y = static_cast<int>(std::floor(c.y + 0.5f - impact.ny * t));
      if (x < 0 || y < 0 || x >= grid.w || y >= grid.h) break;
      const uint32_t o = bodies->owner[OwnerIndex(grid, x, y)];
      if (o == b.key) break;  // the body's own: this cell is not on the side it was hit
      const Props& p = props[grid.At(x, y).material];
      if (o == 0 && p.kind == Kind::kEmpty) continue;
      if (o == 0 && p.kind == Kind::kStatic && p.shatter_speed > 0 &&
          p.shatter_speed < impact.speed) {
        if (hits.empty() || hits.back().x != x || hits.back().y != y) hits.push_back({x, y});
        takes = std::max(takes, p.shatter_speed);
      }
      break;
    }
  }
  if (hits.empty()) return;
  // The harder the blow, the wider the break round where the body met it: a cell at what the
  // material takes, a cell more for each time over, a ragged rim a cell on.
  const float r = std::min(6.0f, impact.speed / takes);
  const int ri = static_cast<int>(std::ceil(r + 1.0f));
  int x0 = hits[0].x, y0 = hits[0].y, x1 = x0, y1 = y0;
  for (const Point& h : hits)
    x0 = std::min(x0, h.x), y0 = std::min(y0, h.y), x1 = std::max(x1, h.x), y1 = std::max(y1, h.y);
  const uint64_t seed =
      detail::Mix64(def.seed ^ detail::Mix64(step ^ (uint64_t{b.key} << 32) ^ 0x5a11ULL));
  for (int y = std::max(y0 - ri, 0); y <= std::min(y1 + ri, grid.h - 1); ++y) {
    for (int x = std::max(x0 - ri, 0); x <= std::min(x1 + ri, grid.w - 1); ++x) {
      const std::ptrdiff_t i = grid.Index(x, y);
      if (bodies->owner[OwnerIndex(grid, x, y)] != 0) continue;
      const Props& p = props[grid.cells.origin[i].material];
      if (p.kind != Kind::kStatic || p.shatter_speed <= 0 || p.shatter_speed >= impact.speed)
        continue;
      int near = INT32_MAX;
      for (const Point& h : hits)
        near = std::min(near, (x - h.x) * (x - h.x) + (y - h.y) * (y - h.y));
      const float d = std::sqrt(static_cast<float>(near));
      if (d > r + 1.0f) continue;
      if (d > r && (detail::Mix64(seed ^ static_cast<uint64_t>(i)) & 1) == 0) continue;
      NoteLost(x, y, p.crumbles_into);
      Crumble({x, y}, seed ^ static_cast<uint64_t>(i));
    }
  }
  // Breaking through took the blow that the material takes: the body goes on as it came, that
  // much slower along the push, instead of bouncing off what is no longer there.
  bodies->physics->SetVelocity(b.physics, before.vx + impact.nx * takes,
                               before.vy + gravity + impact.ny * takes, before.spin);
}

std::vector<BodyInfo> World::Impl::BodyList() const {
  std::vector<BodyInfo> out;
  if (!bodies) return out;
  for (const Body& b : bodies->list) {
    const bodies::BodyState st = bodies->physics->State(b.physics);
    BodyInfo info;
    info.x = st.pose.x, info.y = st.pose.y, info.angle = st.pose.angle;
    info.vx = st.vx, info.vy = st.vy, info.spin = st.spin, info.awake = st.awake;
    if (b.given) {
      const BodyInfo& g = *b.given;
      info.x = g.x, info.y = g.y, info.angle = g.angle;
      info.vx = g.vx, info.vy = g.vy, info.spin = g.spin, info.awake = g.awake;
    }
    // A cell a rule turned into something not rigid since the last step is given up by the body
    // at the next: it is no longer the body's.
    for (size_t k = 0; k < b.at.size(); ++k) {
      if (!tables().props[grid.cells.origin[b.at[k]].material].rigid) continue;
      const Point p = CellOf(grid, b.at[k]);
      info.cells.push_back({b.local[k].x, b.local[k].y, p.x, p.y});
    }
    if (info.cells.empty()) continue;
    out.push_back(std::move(info));
  }
  return out;
}

void World::Impl::RestoreBodies(std::span<const BodyInfo> list) {
  ForgetBodies();
  if (!def.bodies || list.empty()) return;
  const auto& props = tables().props;
  std::vector<uint32_t> claimed(OwnerSize(grid), 0);
  for (size_t n = 0; n < list.size(); ++n) {
    const std::string which = "body " + std::to_string(n);
    if (list[n].cells.empty()) throw std::invalid_argument(which + " has no cells");
    if (!std::isfinite(list[n].x) || !std::isfinite(list[n].y) || !std::isfinite(list[n].angle) ||
        !std::isfinite(list[n].vx) || !std::isfinite(list[n].vy) || !std::isfinite(list[n].spin))
      throw std::invalid_argument(which + " has a position or velocity that is not a number");
    // Its origin is within reach of its cells (each less than kMaxWorldSide along each axis
    // from it), so within that of the world: far from overflowing where its cells are placed.
    const float reach = 2.0f * kMaxWorldSide;
    if (!(list[n].x >= -reach && list[n].x <= static_cast<float>(grid.w) + reach &&
          list[n].y >= -reach && list[n].y <= static_cast<float>(grid.h) + reach))
      throw std::invalid_argument(which + "'s position (" + std::to_string(list[n].x) + ", " +
                                  std::to_string(list[n].y) + ") is too far outside the world");
    for (const BodyCell& c : list[n].cells) {
      const std::string cell =
          which + "'s cell (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
      if (c.x < 0 || c.y < 0 || c.x >= grid.w || c.y >= grid.h)
        throw std::invalid_argument(cell + " is outside the world");
      if (c.local_x < 0 || c.local_y < 0 || c.local_x >= kMaxWorldSide ||
          c.local_y >= kMaxWorldSide)
        throw std::invalid_argument(cell + " has a place in the body out of range");
      if (!props[grid.At(c.x, c.y).material].rigid)
        throw std::invalid_argument(cell + " is not of a rigid material");
      uint32_t& o = claimed[OwnerIndex(grid, c.x, c.y)];
      if (o != 0) throw std::invalid_argument(cell + " is in a body twice, or in two");
      o = static_cast<uint32_t>(n + 1);
    }
  }
  MakeBodyWorld();
  BodyWorld& bw = *bodies;
  bw.owner = std::move(claimed);  // keys 1..n, as MakeBody gives them below
  TraceBodyWorld();
  for (const BodyInfo& info : list) {
    std::vector<Point> local;
    std::vector<std::ptrdiff_t> at;
    for (const BodyCell& c : info.cells)
      local.push_back({c.local_x, c.local_y}), at.push_back(grid.Index(c.x, c.y));
    Body b = MakeBody(bw, grid, props, std::move(local), std::move(at),
                      bodies::Pose{info.x, info.y, info.angle},
                      [&](float, float, float& vx, float& vy, float& spin) {
                        vx = info.vx, vy = info.vy, spin = info.spin;
                      });
    bw.physics->SetAwake(b.physics, info.awake);
    if (!info.awake) b.rest_lift = Float(b, false);  // floating asleep, it wakes if that changes
    b.placed.reset();  // written at some pose near this one, which the save does not hold
    b.given = info;
    b.given->cells.clear();
    bw.list.push_back(std::move(b));
  }
}

}  // namespace sandfall
