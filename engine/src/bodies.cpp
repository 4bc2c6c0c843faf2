// The rigid bodies' system (bodies.h), before the cells' step: the cells the bodies lost given
// up, bodies rebuilt, painted and let loose, and the outline of what they collide with read; its
// construction, saving and restoring.
#include "bodies.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "bodies/pieces.h"
#include "bodies/trig.h"
#include "flight.h"
#include "thread_pool.h"

namespace sandfall {
namespace detail {
namespace {

using bodies::Point;

constexpr bodies::PieceLimits kLimits{};
/// Steps between two refreshes of the static outline around sleeping bodies (below): Box2D does
/// not look at it until the body wakes, and 8 steps (about an eighth of a second) is as late as
/// a sleeper may see its ground go.
constexpr uint64_t kSleeperRefresh = 8;
/// Steps between two refreshes of the outline where only powder came to rest or went (below):
/// a body lying on a pile that is washed away follows it down at most this late, a quarter of
/// a second, too little to see; and piles that shuffle without end (sand under a stream) are
/// traced again and remade in Box2D four times a second, not at every step.
constexpr uint64_t kLooseRefresh = 16;
/// Cells: powder come to rest or gone in a tile (`unread_`) new to the bodies' reach that makes
/// its chunk due at once: a pile that settled while no body was near is traced before the body
/// coming to it lands on it (it would else fall through it). An eighth of a tile's 256 cells is
/// a pile come or gone; fewer are grains settling at a pile's edge, which a body landing there
/// does not feel. What powder does in a tile that stays within reach (grains sliding on a pile
/// a body pushes into) waits for the refresh.
constexpr int kLooseMany = 32;
/// A floating body put to sleep wakes when the liquid it displaces changes by more than this
/// share of it (the liquid drained, a wave), as well as when touched: a tenth, so that the
/// liquid's cells shuffling round it, a cell or two of a row at a time, do not wake it.
constexpr double kDisplacedChange = 0.1;
/// Marked cells to be read in a step from which the reading is shared out among the threads: a
/// few instructions a cell, 8192 of them take about as long as waking another thread does.
constexpr int64_t kReadApart = 8192;

/// In `solid_` beside kSolid: the cell is powder (below).
constexpr uint8_t kLoose = 1 << 3;
/// `stale_`: what changed in a chunk's cells since its outline was traced. A static cell come or
/// gone (a support burnt through) is seen at the next step a body is near it; a grain of powder
/// come to rest or gone at the next step of every kLooseRefresh, or at the next step if
/// kLooseMany did in a tile new to the bodies' reach.
constexpr uint8_t kStaleNow = 1 << 0;
constexpr uint8_t kStaleLoose = 1 << 1;
/// `reached_`: a tile no body's reach has met yet.
constexpr uint64_t kNotReached = UINT64_MAX;
/// `unread_`'s tiles: a chunk's side is four.
constexpr int kTile = kChunkSize / 4;
int Tiles(int cells) {
  return (cells + kTile - 1) / kTile;
}

/// The velocity of a body made where nothing moved: none.
void Motionless(float, float, float& vx, float& vy, float& spin) {
  vx = vy = spin = 0;
}

/// What ReadSolid saw change over the rows it read.
struct SolidChanges {
  bool hard = false, taken = false;
  int soft = 0;
};

/// ReadSolid's row of `n` cells from (x0, y). Unrolled for a tile's whole row (N, the most
/// common by far; 0: any `n`), the loop has no end to mispredict.
template <int N>
void ReadSolidRow(const Tables& t, const Grid& grid, const uint32_t* owner, uint8_t* solid, int x0,
                  int y, int n, SolidChanges& out) {
  const Cell* cell = &grid.At(x0, y);
  // Under the bottom row lie the edge's cells, static: the floor holds a pile up.
  const Cell* below = cell + grid.stride;
  if constexpr (N != 0) n = N;
#pragma GCC unroll 16
  for (int i = 0; i < n; ++i) {
    const uint8_t role = t.body_read[cell[i].material];
    const uint8_t was = solid[i];
    if ((role | was) == 0) continue;  // liquid, gas or air, as it was: most cells of a busy world
    uint8_t bit = 0;
    if (role == Tables::kBodyStatic) {
      bit = owner[i] == 0 ? bodies::kSolid : uint8_t{0};
    } else if (role == Tables::kBodyPowder && cell[i].Speed() == 0 && !Flying(cell[i]) &&
               t.body_read[below[i].material] != Tables::kBodyNever && owner[i] == 0) {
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

}  // namespace

// [SECTION] Construction

BodySystem::BodySystem(std::unique_ptr<BodyHost> host, std::vector<uint32_t> owner)
    : host_(std::move(host)), grid_(host_->grid()), tables_(host_->tables()), pool_(host_->pool()) {
  owner_ = owner.empty() ? std::vector<uint32_t>(OwnerSize(grid_), 0) : std::move(owner);
  solid_ = bodies::Mask(grid_.w, grid_.h);
  const size_t chunks = static_cast<size_t>(grid_.cw) * grid_.ch;
  stale_.assign(chunks, 0);
  tiles_across_ = Tiles(grid_.w);
  unread_.assign(static_cast<size_t>(tiles_across_) * Tiles(grid_.h), Rect{});
  reached_.assign(unread_.size(), kNotReached);
  physics_ = std::make_unique<bodies::Physics>(bodies::PhysicsDef{}, grid_.w, grid_.h);
  // The static outline, traced from every cell.
  ReadSolid(Rect{0, 0, grid_.w - 1, grid_.h - 1});
  std::vector<uint8_t> all(chunks, 1);
  physics_->UpdateStatic(solid_.View(), all);
}

BodySystem::~BodySystem() = default;

/// A body of the cells at grid indices `at`, which sit at `local` in a frame at `pose`, moving
/// as `velocity` says at a point of the grid (its cells' centroid, where its centre of mass is).
/// Its own origin is its cells' top-left corner.
template <typename Velocity>
Body BodySystem::MakeBody(std::vector<Point> local, std::vector<std::ptrdiff_t> at,
                          const bodies::Pose& pose, Velocity velocity) {
  int x0 = local[0].x, y0 = local[0].y, x1 = x0, y1 = y0;
  for (const Point& q : local)
    x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
  bodies::Mask mask(x1 - x0 + 1, y1 - y0 + 1);
  double density = 0.0;
  for (size_t k = 0; k < local.size(); ++k) {
    local[k].x -= x0, local[k].y -= y0;
    mask.At(local[k].x, local[k].y) = bodies::kRigid;
    density += tables_.props[grid_.cells.origin[at[k]].material].density;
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
  velocity(origin.x + (c * mx - s * my), origin.y + (s * mx + c * my), vx, vy, spin);
  Body b;
  b.key = next_key_++;
  b.physics = physics_->AddBody(bodies::Decompose(mask.View()),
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
    const Point p = CellOf(i);
    owner_[static_cast<size_t>(i)] = b.key;
    b.bounds.Add(p.x, p.y, p.x, p.y);
  }
  return b;
}

// [SECTION] Before: bodies given up, rebuilt and made

bool BodySystem::Before(std::span<const std::ptrdiff_t> gone,
                        std::span<const std::ptrdiff_t> painted, int& refused) {
  const uint64_t salt = Mix64(host_->step() ^ 0xb0d1e5ULL);
  const std::vector<std::ptrdiff_t> freed = GiveUp(gone);
  std::vector<Body> made;
  RebuildDamaged(salt, made);
  refused = MakePainted(painted, made);
  LetLoose(freed, salt, made);
  for (Body& b : made) list_.push_back(std::move(b));
  GatherMarks();
  if (list_.empty()) return false;
  ListAwake();
  ReadTiles(ListTilesToRead());
  ChooseRetrace();
  return true;
}

/// Cells the bodies lost: the body gives them up (it is rebuilt below); cells of the static world
/// that went may have held a piece up. Returns the rigid cells of the static world beside those.
std::vector<std::ptrdiff_t> BodySystem::GiveUp(std::span<const std::ptrdiff_t> gone) {
  std::vector<std::ptrdiff_t> freed;
  for (const std::ptrdiff_t i : gone) {
    const Point p = CellOf(i);
    if (uint32_t& o = owner_[static_cast<size_t>(i)]; o != 0) {
      // Still rigid (a rule turned it into another rigid material): it stays the body's.
      if (Rigid(i)) continue;
      for (Body& b : list_) b.damaged = b.damaged || b.key == o;
      o = 0;
      continue;
    }
    for (const auto& d : kNeighbours) {
      const int nx = p.x + d[0], ny = p.y + d[1];
      if (nx < 0 || ny < 0 || nx >= grid_.w || ny >= grid_.h) continue;
      const std::ptrdiff_t n = grid_.Index(nx, ny);
      if (Rigid(n) && owner_[static_cast<size_t>(n)] == 0) freed.push_back(n);
    }
  }
  return freed;
}

/// A piece too small to be a body crumbles into its powder, if all of its materials have one,
/// and else stays where it is, a static piece of the world: a cloud of tiny splinters left by a
/// fire would be as many bodies as splinters, each costing Box2D as much as a plank, for nothing
/// a player could see turn. Returns whether the piece was too small.
bool BodySystem::CrumbleIfTooSmall(std::span<const std::ptrdiff_t> cells, uint64_t salt) {
  if (static_cast<int>(cells.size()) >= kLimits.min_cells) return false;
  for (const std::ptrdiff_t i : cells)
    if (tables_.props[grid_.cells.origin[i].material].crumbles_into == 0) return true;
  for (const std::ptrdiff_t i : cells) {
    owner_[static_cast<size_t>(i)] = 0;
    host_->Crumble(CellOf(i), salt ^ static_cast<uint64_t>(i));
  }
  return true;
}

void BodySystem::RebuildDamaged(uint64_t salt, std::vector<Body>& made) {
  for (Body& b : list_)
    if (b.damaged) Rebuild(b, salt, made);
  std::erase_if(list_, [](const Body& b) { return b.physics < 0; });
}

/// A damaged body is rebuilt from the cells it kept: each 4-connected part of them is a body of
/// its own, moving as the old one did at its origin, and a broken body comes apart along its
/// cracks too. The old body leaves the Physics world first.
void BodySystem::Rebuild(Body& b, uint64_t salt, std::vector<Body>& made) {
  std::vector<Point> local;
  std::vector<std::ptrdiff_t> at;
  std::vector<int32_t> crack;
  for (size_t k = 0; k < b.at.size(); ++k)
    if (owner_[static_cast<size_t>(b.at[k])] == b.key) {
      local.push_back(b.local[k]), at.push_back(b.at[k]);
      if (!b.crack.empty()) crack.push_back(b.crack[k]);
    }
  const bodies::BodyState st = physics_->State(b.physics);
  physics_->RemoveBody(b.physics);
  b.physics = -1;
  for (const std::ptrdiff_t i : at) owner_[static_cast<size_t>(i)] = 0;
  if (local.empty()) return;
  for (const std::vector<size_t>& part : bodies::ConnectedParts(local, crack)) {
    std::vector<Point> pl;
    std::vector<std::ptrdiff_t> pa;
    for (const size_t k : part) pl.push_back(local[k]), pa.push_back(at[k]);
    if (CrumbleIfTooSmall(pa, salt)) continue;
    float sx = 0, sy = 0;  // a shard flies off from the impact
    if (!crack.empty()) {
      std::vector<Point> cells;
      for (const std::ptrdiff_t i : pa) cells.push_back(CellOf(i));
      bodies::Spread(cells, b.impact, salt, sx, sy);
    }
    made.push_back(MakeBody(std::move(pl), std::move(pa), st.pose,
                            [&](float px, float py, float& vx, float& vy, float& spin) {
                              vx = st.vx - st.spin * (py - st.cy) + sx;
                              vy = st.vy + st.spin * (px - st.cx) + sy;
                              spin = st.spin;
                            }));
    // Its cells sit where the old body's were last written, not quite at its pose now.
    made.back().placed.reset();
  }
}

/// What the body brush painted: each 4-connected part of it still rigid and of no body is one,
/// if it is no bigger than a loose piece may be and there is room; else it stays where it was
/// painted, static, as such a loose piece does. Returns the parts left static.
int BodySystem::MakePainted(std::span<const std::ptrdiff_t> painted, std::vector<Body>& made) {
  std::vector<Point> cells;
  std::vector<std::ptrdiff_t> at;
  for (const std::ptrdiff_t i : painted)
    if (Rigid(i) && owner_[static_cast<size_t>(i)] == 0)
      cells.push_back(CellOf(i)), at.push_back(i);
  int refused = 0;
  for (const std::vector<size_t>& part : bodies::SparseParts(at, grid_.stride)) {
    Rect box;
    for (const size_t k : part) box.Add(cells[k].x, cells[k].y, cells[k].x, cells[k].y);
    if (static_cast<int>(part.size()) > kLimits.max_cells ||
        box.x1 - box.x0 + 1 > kLimits.max_side || box.y1 - box.y0 + 1 > kLimits.max_side ||
        list_.size() + made.size() >= size_t{kMaxBodies}) {
      ++refused;
      continue;
    }
    std::vector<Point> pl;
    std::vector<std::ptrdiff_t> pa;
    for (const size_t k : part) pl.push_back(cells[k]), pa.push_back(at[k]);
    made.push_back(MakeBody(std::move(pl), std::move(pa), bodies::Pose{}, Motionless));
  }
  return refused;
}

/// Pieces of the static world that nothing holds up any more: each is flooded from a rigid cell
/// beside a lost one (`freed`), at most once a step. A piece is one piece: once a flood finds its
/// piece held or too big, every cell it reached is `stuck`, and a flood from another seed that
/// meets one of them stops there too, rather than tearing off the part it reached first.
void BodySystem::LetLoose(std::span<const std::ptrdiff_t> freed, uint64_t salt,
                          std::vector<Body>& made) {
  seen_.Clear(), stuck_.Clear();
  for (const std::ptrdiff_t seed : freed) {
    if (seen_.Contains(seed) || stuck_.Contains(seed) || owner_[static_cast<size_t>(seed)] != 0)
      continue;
    std::vector<std::ptrdiff_t> piece = LoosePiece(seed, stuck_, flooded_);
    if (piece.empty()) continue;
    seen_.InsertAll(piece);
    if (CrumbleIfTooSmall(piece, salt)) continue;
    // Past the most bodies there may be, a loose piece stays where it is, as one too big does,
    // until it or a cell beside it goes once there is room.
    if (list_.size() + made.size() >= size_t{kMaxBodies}) continue;
    std::vector<Point> local;
    for (const std::ptrdiff_t i : piece) local.push_back(CellOf(i));
    made.push_back(MakeBody(std::move(local), std::move(piece), bodies::Pose{}, Motionless));
  }
}

/// The piece of rigid cells of no body flooded from `seed`, in row order; none if it is held (by
/// an anchored material beside it or the world's edge), too big to move, or meets a cell of
/// `stuck`, which the flood gives up at as soon as it finds, adding every cell it reached to
/// `stuck`.
std::vector<std::ptrdiff_t> BodySystem::LoosePiece(std::ptrdiff_t seed, bodies::CellSet& stuck,
                                                   bodies::CellSet& reached) const {
  const auto& props = tables_.props;
  std::vector<std::ptrdiff_t> piece{seed};
  reached.Clear();
  reached.Insert(seed);
  auto give_up = [&] {
    stuck.InsertAll(piece);
    return std::vector<std::ptrdiff_t>{};
  };
  Point lo = CellOf(seed), hi = lo;
  for (size_t k = 0; k < piece.size(); ++k) {
    const Point p = CellOf(piece[k]);
    lo.x = std::min(lo.x, p.x), lo.y = std::min(lo.y, p.y);
    hi.x = std::max(hi.x, p.x), hi.y = std::max(hi.y, p.y);
    if (p.x == 0 || p.y == 0 || p.x == grid_.w - 1 || p.y == grid_.h - 1 ||
        static_cast<int>(piece.size()) > kLimits.max_cells || hi.x - lo.x + 1 > kLimits.max_side ||
        hi.y - lo.y + 1 > kLimits.max_side)
      return give_up();
    for (const auto& d : kNeighbours) {
      const std::ptrdiff_t n = grid_.Index(p.x + d[0], p.y + d[1]);
      const uint8_t m = grid_.cells.origin[n].material;
      if (props[m].anchored) return give_up();
      if (!props[m].rigid || owner_[static_cast<size_t>(n)] != 0) continue;
      if (stuck.Contains(n)) return give_up();
      if (reached.Insert(n)) piece.push_back(n);
    }
  }
  std::sort(piece.begin(), piece.end());  // row order: the body's cells in a fixed order
  return piece;
}

// [SECTION] Before: the outline

/// `unread_` is, by tile, where a cell may have changed what bodies collide with since the tile
/// was last read into `solid_`: what the steps since marked for their next update (a cell that
/// changed is marked, with its neighbours) and the awake bodies' cells (a body just made out of
/// the static world no longer counts in its outline). A tile is read only when a body may need
/// its outline (below), so far from the bodies the marks of many steps pile up, and are read
/// once: most of a busy world's marks are of liquid and air that no body comes near.
void BodySystem::GatherMarks() {
  const int here = static_cast<int>(host_->step() & 1);
  for (const Chunk& k : grid_.chunks)
    for (const Rect& m : k.pending[here])  // a chunk's marks, in it
      MarkUnread(std::max(m.x0, k.x0), std::max(m.y0, k.y0), std::min(m.x1, k.x1),
                 std::min(m.y1, k.y1));
  // Where the bodies were written back at the end of the last step is marked for the cells' step
  // only now, after `unread_` has its marks: what is read there is what an awake body's cells
  // cover (below) and what the cells' step does round them, not the whole box each body left,
  // pushed aside and came to, widened by the rules' reach.
  for (const Rect& r : moved_) host_->MarkCells(r);
  moved_.clear();
}

/// Adds a box of cells (in the grid, maybe empty) to `unread_`, split by tile.
void BodySystem::MarkUnread(int x0, int y0, int x1, int y1) {
  for (int ty = y0 / kTile * kTile; ty <= y1; ty += kTile)
    for (int tx = x0 / kTile * kTile; tx <= x1; tx += kTile)
      unread_[TileOf(tx, ty)].Add(std::max(x0, tx), std::max(y0, ty), std::min(x1, tx + kTile - 1),
                                  std::min(y1, ty + kTile - 1));
}

size_t BodySystem::TileOf(int x, int y) const {
  return static_cast<size_t>((y / kTile) * tiles_across_ + x / kTile);
}

/// The bodies awake at the step's start. A body in a liquid is pushed up by the liquid it
/// displaces: measured at the end of the last step (After) if it was awake and whole then, and
/// else now. A floating body put to sleep has its liquid looked at as its outline is, and wakes
/// if that changed (put to sleep, it lost the buoyancy it had been given).
void BodySystem::ListAwake() {
  const uint64_t step = host_->step();
  awake_.clear();
  for (Body& b : list_) {
    bool set = std::exchange(b.buoyancy_set, false);
    if (!physics_->State(b.physics).awake) {
      if (b.displaced_asleep <= 0 || step % kSleeperRefresh != 0) continue;
      if (std::abs(Buoyancy(b, false) - b.displaced_asleep) <=
          kDisplacedChange * b.displaced_asleep)
        continue;
      physics_->SetAwake(b.physics, true);
      set = false;
    }
    awake_.push_back(&b);
    b.displaced_asleep = 0;
    if (!set) b.displaced = Buoyancy(b);
    MarkUnread(b.bounds.x0, b.bounds.y0, b.bounds.x1, b.bounds.y1);
  }
}

/// The static world's outline is read again where what bodies collide with may have changed (a
/// chunk's marked cells are read again, and only a chunk where that changed is traced again:
/// tracing costs far more than reading, and is done beside the cells' step, in Physics). Only
/// where a body is, or may be by the end of the step, does Box2D need the outline: a pile of
/// sand growing far from any body is traced once a body comes near it. Around a sleeping body
/// the outline is brought up to date only every kSleeperRefresh steps: Box2D does not look at it
/// until the body wakes (or its ground goes, which takes a refresh to see), and a body asleep
/// near sand that never settles would else have its chunks traced again at every step.
/// Lists the tiles to read (`reads_`) and the chunks near a body (`near_`, the chunks whose
/// outline is brought up to date in this step); returns the cells to read. Elsewhere the changes
/// are seen once they are read, and one that came and went marks nothing: its outline would have
/// been traced again the same.
int64_t BodySystem::ListTilesToRead() {
  reads_.clear();
  int64_t marked = 0;
  near_.assign(static_cast<size_t>(grid_.cw) * grid_.ch, 0);
  const bool refresh_sleepers = host_->step() % kSleeperRefresh == 0;
  for (const Body& b : list_) {
    const bodies::BodyState st = physics_->State(b.physics);
    if (!st.awake && !refresh_sleepers) continue;
    // Its reach: the box of its cells, widened by twice its move in a step and by 4 cells. Its
    // cells may lag it by 2.2 cells at most (a third of a cell kept while it is awake, a quarter
    // turned while moved by whole cells, the half cell that move rounds by, and placement's
    // sqrt(5)/2), and Box2D's broad phase looks a cell beyond its shapes.
    const int margin = 4 + static_cast<int>(2.0f * (std::abs(st.vx) + std::abs(st.vy)));
    const Rect& at = b.bounds;
    const Rect reach{std::max(at.x0 - margin, 0), std::max(at.y0 - margin, 0),
                     std::min(at.x1 + margin, grid_.w - 1), std::min(at.y1 + margin, grid_.h - 1)};
    for (int cy = reach.y0 / kChunkSize; cy <= reach.y1 / kChunkSize; ++cy)
      for (int cx = reach.x0 / kChunkSize; cx <= reach.x1 / kChunkSize; ++cx)
        near_[static_cast<size_t>(cy * grid_.cw + cx)] = 1;
    ListTiles(reach, marked);
  }
  return marked;
}

/// Lists the tiles with marks that meet `reach` (in the grid), each once a step, adding their
/// cells to `marked`.
void BodySystem::ListTiles(const Rect& reach, int64_t& marked) {
  const uint64_t step = host_->step();
  for (int ty = reach.y0 / kTile; ty <= reach.y1 / kTile; ++ty)
    for (int tx = reach.x0 / kTile; tx <= reach.x1 / kTile; ++tx) {
      const size_t t = TileOf(tx * kTile, ty * kTile);
      if (reached_[t] == step) continue;  // listed for another body
      // In no body's reach at the step before.
      const bool fresh = reached_[t] == kNotReached || reached_[t] + 1 < step;
      reached_[t] = step;
      const Rect& r = unread_[t];
      if (r.Empty()) continue;
      const size_t chunk =
          static_cast<size_t>((ty * kTile / kChunkSize) * grid_.cw + tx * kTile / kChunkSize);
      reads_.push_back({t, chunk, fresh, 0});
      marked += static_cast<int64_t>(r.x1 - r.x0 + 1) * (r.y1 - r.y0 + 1);
    }
}

/// Reads the listed tiles into `solid_`. Each tile's read writes the cells of its own tile in
/// `solid_` alone: they are spread over the threads once there are enough of them to be worth
/// waking one.
void BodySystem::ReadTiles(int64_t marked) {
  auto read_tile = [this](int q) {
    TileRead& tr = reads_[static_cast<size_t>(q)];
    tr.stale = ReadSolid(unread_[tr.tile], tr.fresh);
    unread_[tr.tile] = Rect{};
  };
  const int tiles_read = static_cast<int>(reads_.size());
  if (marked >= kReadApart) {
    pool_.Run(tiles_read, read_tile);
  } else {
    for (int q = 0; q < tiles_read; ++q) read_tile(q);
  }
  for (const TileRead& tr : reads_) stale_[tr.chunk] |= tr.stale;
}

/// The chunks near a body whose outline changed in a way that is due now are to be traced again.
/// One where only powder came to rest or went (kStaleLoose), but fewer than kLooseMany grains in
/// a tile, is due only every kLooseRefresh steps, round any body: sand piled under water
/// shuffles without end, grains swapping with the water round them, and its chunks would else
/// be traced again and their Box2D shapes remade at every step.
void BodySystem::ChooseRetrace() {
  const uint8_t due_now = host_->step() % kLooseRefresh == 0 ? kStaleNow | kStaleLoose : kStaleNow;
  const size_t chunks = static_cast<size_t>(grid_.cw) * grid_.ch;
  retrace_.assign(chunks, 0);
  for (size_t at = 0; at < chunks; ++at)
    if (near_[at] != 0 && (stale_[at] & due_now) != 0) retrace_[at] = 1, stale_[at] = 0;
}

/// Brings `solid_` up to date over the cells of `r` and says what that changed there: kStaleNow
/// if a static cell came or went (or, `fresh`: the tile is new to the bodies' reach, kLooseMany
/// grains of powder at rest), kStaleLoose if only powder at rest did. A cell is kSolid where it
/// is static and of no body, kSolid | kLoose where it is powder at rest on something that holds
/// it (static cells, other powder, the floor), so that a body lands on a pile rather than sinking
/// through it, and 0 for anything else. A grain sinking through water stops at each swap with
/// it, at rest at one step and not at the next, and is not counted: its chunk's outline would
/// change at every step. Every marked cell within a body's margin (by tile: `unread_`) comes
/// through here at every step: row by row, one byte of the table a cell, and the owner looked at
/// only where a cell could be solid (bodies' cells are static; most cells of a busy world are
/// liquid or air).
uint8_t BodySystem::ReadSolid(const Rect& r, bool fresh) {
  SolidChanges c;
  const int n = r.x1 - r.x0 + 1;
  for (int y = r.y0; y <= r.y1; ++y) {
    const uint32_t* owner = &owner_[static_cast<size_t>(grid_.Index(r.x0, y))];
    uint8_t* solid = &solid_.At(r.x0, y);
    if (n == kTile)
      ReadSolidRow<kTile>(tables_, grid_, owner, solid, r.x0, y, n, c);
    else
      ReadSolidRow<0>(tables_, grid_, owner, solid, r.x0, y, n, c);
  }
  return static_cast<uint8_t>((c.hard || (fresh && c.soft >= kLooseMany) ? kStaleNow : 0) |
                              (c.soft > 0 || c.taken ? kStaleLoose : 0));
}

// [SECTION] Beside the cells' step

void BodySystem::Physics() {
  // The chunks' outlines are traced again from `solid_`, which the cells' step running beside
  // this does not touch. Tracing a chunk again retraces its neighbours too, and their traces
  // look into their own neighbours (Physics::UpdateStatic): chunks that may not have been read
  // in this step. They are not read for it: what a trace takes from a chunk no body is near
  // shapes only outline no body is near either, and once a body comes near, the chunk's marks,
  // kept till then, are read, and it and its neighbours are traced again if they changed it.
  physics_->UpdateStatic(solid_.View(), retrace_);
  before_.clear();
  for (const Body& b : list_) before_.push_back(physics_->State(b.physics));
  physics_->Step();
}

// [SECTION] Saving and restoring

std::vector<BodyInfo> BodySystem::List() const {
  std::vector<BodyInfo> out;
  for (const Body& b : list_) {
    const bodies::BodyState st = physics_->State(b.physics);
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
      if (!Rigid(b.at[k])) continue;
      const Point p = CellOf(b.at[k]);
      info.cells.push_back({b.local[k].x, b.local[k].y, p.x, p.y});
    }
    if (info.cells.empty()) continue;
    out.push_back(std::move(info));
  }
  return out;
}

void BodySystem::Restore(std::span<const BodyInfo> list) {
  for (const BodyInfo& info : list) {
    std::vector<Point> local;
    std::vector<std::ptrdiff_t> at;
    for (const BodyCell& c : info.cells)
      local.push_back({c.local_x, c.local_y}), at.push_back(grid_.Index(c.x, c.y));
    Body b = MakeBody(std::move(local), std::move(at), bodies::Pose{info.x, info.y, info.angle},
                      [&](float, float, float& vx, float& vy, float& spin) {
                        vx = info.vx, vy = info.vy, spin = info.spin;
                      });
    physics_->SetAwake(b.physics, info.awake);
    // Floating asleep, it wakes if the liquid it displaces changes.
    if (!info.awake) b.displaced_asleep = Buoyancy(b, false);
    b.placed.reset();  // written at some pose near this one, which the save does not hold
    b.given = info;
    b.given->cells.clear();
    list_.push_back(std::move(b));
  }
}

}  // namespace detail

}  // namespace sandfall
