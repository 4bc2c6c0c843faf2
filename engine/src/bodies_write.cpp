// The rigid bodies' system (bodies.h), after the cells' step: each awake body's buoyancy read,
// where its cells land worked out, and the bodies that moved lifted out of the grid and written
// back there, in groups side by side on the threads; then what their impacts break.
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "bodies.h"
#include "thread_pool.h"

namespace sandfall::detail {
namespace {

using bodies::Point;

/// A floating body never quite comes to rest by Box2D's measure: the liquid round it shuffles
/// by a cell from step to step, and its buoyancy with it, so it bobs by about a cell for ever.
/// One that has stayed within kCalmBand cells of where it was (the bob and half as much again)
/// for kCalmSteps steps (two seconds, many bobs) is put to sleep; it wakes when the liquid it
/// displaces changes, as well as when touched.
constexpr float kCalmBand = 1.5f;
constexpr uint64_t kCalmSteps = 120;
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
/// falling block keeps its look, rather than its cells' rounding changing as it goes): a quarter
/// of a cell is less than the half a cell a place is rounded by.
constexpr float kTurnKept = 0.25f;
/// Floating bodies, and cells of awake bodies, from which their buoyancy, and their calm,
/// places and lifting out, are worked out on all the threads: below, waking a thread costs
/// more than the work it takes over.
constexpr size_t kFloatApart = 8;
constexpr size_t kPlaceApart = 2048;
/// Cells: how far beyond where a body's cells were and go its writing back looks for an empty
/// cell. The cells it left are empty, and nearer than this to where its cells go unless it
/// moved further in a step.
constexpr int kWriteReach = 6;

}  // namespace

/// The grid's arrays as the write-back uses them, held in a local object of the one writing: a
/// store to a cell (its bytes) could be to anything else in memory for all the compiler knows,
/// and it would load each array's place again after each.
class BodySystem::CellWriter {
 public:
  CellWriter(Grid& g, const Tables& t, uint32_t* owners)
      : body_read_(t.body_read), body_write_(t.body_write) {
    cells_ = g.cells.origin;
#define SANDFALL_PLANE_HOLD(Plane, member) \
  member##_of_ = g.member.origin;          \
  member##_empty_ = Plane::Fresh(t, 0);
    SANDFALL_PLANES(SANDFALL_PLANE_HOLD)
#undef SANDFALL_PLANE_HOLD
    owners_ = owners;
    stride_ = g.stride, w_ = g.w, h_ = g.h;
  }

  /// The whole grid, to look for an empty cell in.
  bodies::Box Everywhere() const {
    return {0, 0, w_ - 1, h_ - 1};
  }

  /// Takes the body's cells out of the grid into b.lifted, every plane of them with them.
  void Lift(Body& b) {
    b.lifted.resize(b.at.size());
    LiftedCell* const lifted = b.lifted.data();
    const std::ptrdiff_t* const at = b.at.data();
    for (size_t k = 0, count = b.at.size(); k < count; ++k) {
      const std::ptrdiff_t i = at[k];
      LiftedCell& l = lifted[k];
      l.cell = cells_[i];
      cells_[i] = Cell{};
#define SANDFALL_PLANE_LIFT(Plane, member) \
  l.member = member##_of_[i];              \
  member##_of_[i] = member##_empty_;
      SANDFALL_PLANES(SANDFALL_PLANE_LIFT)
#undef SANDFALL_PLANE_LIFT
      owners_[i] = 0;
    }
  }

  /// Claims place p for the body `key` if nothing solid is there: its grid index, or -1.
  std::ptrdiff_t Claim(Point p, uint32_t key) {
    // Outside the grid (a negative place is a big unsigned one).
    if (static_cast<unsigned>(p.x) >= static_cast<unsigned>(w_) ||
        static_cast<unsigned>(p.y) >= static_cast<unsigned>(h_))
      return -1;
    const std::ptrdiff_t i = p.y * stride_ + p.x;
    if (owners_[i] != 0 || body_read_[cells_[i].material] == Tables::kBodyStatic) return -1;
    owners_[i] = key;
    return i;
  }
  void Unclaim(std::ptrdiff_t i) {
    owners_[i] = 0;
  }

  /// Puts lifted cell `l` of the body `key` at its place p, grid cell `target` (claimed; -1:
  /// none), pushing aside what is there, with the empty cell it or that takes looked for in
  /// `in`. Returns the grid cell it went to, or -1 if there is no empty cell in `in` (and the
  /// place is not taken).
  std::ptrdiff_t Put(const LiftedCell& l, Point p, std::ptrdiff_t target, uint32_t key,
                     const bodies::Box& in, WriteOutcome& out) {
    // The cells a pushed cell may go to: empty, and of no body.
    auto empty = [&](std::ptrdiff_t n) { return cells_[n].material == 0 && owners_[n] == 0; };
    std::ptrdiff_t i = target;
    if (i < 0) {
      i = bodies::NearestEmpty(std::clamp(p.x, 0, w_ - 1), std::clamp(p.y, 0, h_ - 1), in, stride_,
                               empty);
      if (i < 0) return -1;
      owners_[i] = key;
      p = CellOf(i);
    } else if (cells_[i].material != 0) {
      // What is there goes to the nearest empty cell; its own is written over just below.
      const std::ptrdiff_t free = bodies::NearestEmpty(p.x, p.y, in, stride_, empty);
      if (free < 0) return -1;
      out.charge = out.charge || charge_of_[i] != 0 ||
                   (body_write_[cells_[i].material] & Tables::kBodyCharges) != 0;
      cells_[free] = cells_[i];
#define SANDFALL_PLANE_MOVE(Plane, member) member##_of_[free] = member##_of_[i];
      SANDFALL_PLANES(SANDFALL_PLANE_MOVE)
#undef SANDFALL_PLANE_MOVE
      const Point f = CellOf(free);
      out.touched.Add(f.x, f.y, f.x, f.y);
    }
    cells_[i] = l.cell;
#define SANDFALL_PLANE_PUT(Plane, member) member##_of_[i] = l.member;
    SANDFALL_PLANES(SANDFALL_PLANE_PUT)
#undef SANDFALL_PLANE_PUT
    out.cells.Add(p.x, p.y, p.x, p.y);
    out.asks |= body_write_[l.cell.material];
    out.charge = out.charge || l.charge != 0;
    return i;
  }

 private:
  Point CellOf(std::ptrdiff_t i) const {
    return {static_cast<int32_t>(i % stride_), static_cast<int32_t>(i / stride_)};
  }

  Cell* cells_;
#define SANDFALL_PLANE_MEMBERS(Plane, member) \
  Plane::Value* member##_of_;                 \
  Plane::Value member##_empty_;
  SANDFALL_PLANES(SANDFALL_PLANE_MEMBERS)
#undef SANDFALL_PLANE_MEMBERS
  uint32_t* owners_;
  std::ptrdiff_t stride_;
  int w_, h_;
  // What the write-back asks of a material, a byte each (the props lie far apart).
  const std::array<uint8_t, 256>& body_read_;
  const std::array<uint8_t, 256>& body_write_;
};

void BodySystem::After(std::span<const std::vector<std::ptrdiff_t>> lost) {
  NoteDamaged(lost);
  MeasureBuoyancy();
  Moves moves = Settle();
  WriteBack(moves);
  for (size_t n = 0; n < list_.size(); ++n) {
    if (list_[n].damaged) continue;  // it hit something as it burnt: rebuilt, it breaks no more
    BreakStruck(list_[n], before_[n]);
    Shatter(list_[n], before_[n]);
  }
}

/// A body that lost a cell in the cells' step, which ran beside Box2D's, stays where it is: the
/// cell may have gone from its place (ice melted to water that flowed away), so its cells are no
/// longer all its own. The next step rebuilds it from what it kept, at its pose.
void BodySystem::NoteDamaged(std::span<const std::vector<std::ptrdiff_t>> lost) {
  for (const auto& l : lost)
    for (const std::ptrdiff_t i : l)
      if (const uint32_t o = owner_[static_cast<size_t>(i)]; o != 0 && !Rigid(i))
        for (Body& b : list_) b.damaged = b.damaged || b.key == o;
}

/// The buoyancy for the next step, from the liquid as the cells' step left it round the bodies'
/// cells, before any moves: just after they are written back, the liquid they pushed aside has
/// not yet flowed back (read then, a floating block of ice tilted with the water piled on one
/// side of it). Their shapes are at their pose now, which is where the next step starts. Each
/// body's is its own (what it reads of the grid, what it sets in Box2D): they are spread over
/// the threads once there are enough of them to be worth waking one.
void BodySystem::MeasureBuoyancy() {
  std::vector<Body*> floating;
  for (Body* b : awake_)
    if (!b->damaged && physics_->State(b->physics).awake) floating.push_back(b);
  auto measure = [&](int n) {
    Body& b = *floating[static_cast<size_t>(n)];
    b.displaced = Buoyancy(b), b.buoyancy_set = true;
  };
  if (floating.size() >= kFloatApart) {
    pool_.Run(static_cast<int>(floating.size()), measure);
  } else {
    for (size_t n = 0; n < floating.size(); ++n) measure(static_cast<int>(n));
  }
}

/// Where each awake body's cells land (SettleBody). What each body does here is its own (its
/// calm, where its cells land): the bodies are spread over the threads once they have enough
/// cells to be worth waking one. Returns the bodies whose cells move, in the list's order.
BodySystem::Moves BodySystem::Settle() {
  std::vector<Body*> settling;
  size_t settling_cells = 0;
  for (Body* b : awake_)
    if (!b->damaged) settling.push_back(b), settling_cells += b->at.size();
  std::vector<std::vector<Point>> places(settling.size());
  std::vector<bodies::Box> reach(settling.size());
  std::vector<uint8_t> moves(settling.size(), 0);
  auto settle = [&](int n) {
    const auto k = static_cast<size_t>(n);
    moves[k] = SettleBody(*settling[k], places[k], reach[k]) ? 1 : 0;
  };
  if (settling_cells >= kPlaceApart) {
    pool_.Run(static_cast<int>(settling.size()), settle);
  } else {
    for (size_t n = 0; n < settling.size(); ++n) settle(static_cast<int>(n));
  }
  Moves out;
  out.settling_cells = settling_cells;
  for (size_t n = 0; n < settling.size(); ++n) {
    if (moves[n] == 0) continue;
    out.bodies.push_back(settling[n]);
    out.places.push_back(std::move(places[n]));
    out.reach.push_back(reach[n]);
  }
  return out;
}

/// Where an awake body's cells land (`to`), and the box writing it back may touch (`reach`: where
/// its cells were and go, widened by kWriteReach); false if they stay where they are. A body
/// none of whose cells moved by kStillAwake (kStill if it floats or sleeps now) since they were
/// written keeps them where they are (its cells were always its own: the outline read before
/// the step did not count them), as does one whose cells would land where they are.
bool BodySystem::SettleBody(Body& b, std::vector<Point>& to, bodies::Box& reach) {
  b.given.reset();
  const bodies::BodyState st = physics_->State(b.physics);
  const bool close = Calm(b, st) || b.displaced > 0;  // its cells are to keep close to it
  if (b.placed) {
    const float dx = st.pose.x - b.placed->x, dy = st.pose.y - b.placed->y;
    const float turn = std::abs(st.pose.angle - b.placed->angle) * b.reach;
    if (std::sqrt(dx * dx + dy * dy) + turn < (close ? kStill : kStillAwake)) return false;
  }
  Land(b, st, close, to);
  // Its cells would land where they are (a block sliding slowly, moved by whole cells, is most
  // steps where it was): lifted and written back, it would be put back as it was, and the box
  // round it marked for the cells' step for nothing.
  bool same = to.size() == b.at.size();
  for (size_t k = 0; same && k < to.size(); ++k) {
    const Point p = CellOf(b.at[k]);
    same = p.x == to[k].x && p.y == to[k].y;
  }
  if (same) {
    b.placed = st.pose;
    return false;
  }
  Rect r = b.bounds;
  for (const Point& p : to) r.Add(p.x, p.y, p.x, p.y);
  reach = {std::max(r.x0 - kWriteReach, 0), std::max(r.y0 - kWriteReach, 0),
           std::min(r.x1 + kWriteReach, grid_.w - 1), std::min(r.y1 + kWriteReach, grid_.h - 1)};
  return true;
}

/// A floating body's calm (kCalmBand): kept while it stays within the band, begun again where it
/// is when it leaves it; past kCalmSteps in it, the body is put to sleep where it is (its cells
/// are written there if they are not yet). Returns whether the body is asleep. The calm is kept
/// when it sleeps: a raft of floating bodies touching each other wakes each one put to sleep
/// while another is still awake, and would sleep only if all went to sleep in the same step.
bool BodySystem::Calm(Body& b, const bodies::BodyState& st) {
  if (b.displaced <= 0) {
    b.calm_at.reset();
  } else if (!b.calm_at || std::hypot(st.pose.x - b.calm_at->x, st.pose.y - b.calm_at->y) +
                                   std::abs(st.pose.angle - b.calm_at->angle) * b.reach >
                               kCalmBand) {
    b.calm_at = st.pose, b.calm_since = host_->step();
  } else if (host_->step() - b.calm_since >= kCalmSteps) {
    physics_->SetAwake(b.physics, false);
    b.displaced_asleep = b.displaced;
    return true;
  }
  return !st.awake;
}

/// Where the body's cells land is geometry: moved by whole cells from its last full placement,
/// if it has one, has barely turned and does not keep close, and else placed in full.
void BodySystem::Land(Body& b, const bodies::BodyState& st, bool close, std::vector<Point>& to) {
  if (!close && !b.in_full.empty() &&
      std::abs(st.pose.angle - b.in_full_at.angle) * b.reach < kTurnKept) {
    const auto dx = static_cast<int32_t>(std::lround(st.pose.x - b.in_full_at.x));
    const auto dy = static_cast<int32_t>(std::lround(st.pose.y - b.in_full_at.y));
    to = b.in_full;
    for (Point& p : to) p.x += dx, p.y += dy;
  } else {
    to = bodies::PlaceCells(b.local, st.pose);
    b.in_full_at = st.pose;
    b.in_full = to;
  }
}

/// Writes the moving bodies back where Box2D put them. A cell lands on the grid cell PlaceCells
/// gives it; what was there, powder, liquid or gas, is pushed to the nearest empty cell; if that
/// grid cell is taken by something solid (the world, or a body) the body's cell takes the nearest
/// empty cell itself. Every cell ends up somewhere, one cell each.
/// The bodies are lifted out and written back in groups, side by side on all the threads. A body
/// reads and writes only cells in its reach: the box of where its cells were and go, widened by
/// kWriteReach. Its group is every body whose reach meets its own or another's of the group, so
/// no two groups read or write a cell in common. In a group every body is lifted out of the grid,
/// every plane of its cells with it, before any is written back, so that bodies moving together
/// do not stand in each other's way; then one is written after another in the list's order,
/// which alone decides who gets a cell two want. A cell that finds no empty cell in its body's
/// reach (a block sunk in a full tank, pushing water where the cells it left are not near
/// enough) is put afterwards, one body after another in the list's order, with the whole world
/// to look in.
void BodySystem::WriteBack(Moves& moves) {
  const std::vector<std::vector<size_t>> groups = bodies::GroupOverlapping(moves.reach);
  std::vector<size_t> group_cells(groups.size(), 0);
  for (size_t g = 0; g < groups.size(); ++g)
    for (const size_t n : groups[g]) group_cells[g] += moves.places[n].size();
  std::vector<BodyWrite> written(moves.bodies.size());
  // The biggest groups first, so that no thread is left with a big one at the end.
  std::vector<size_t> order(groups.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return group_cells[a] != group_cells[b] ? group_cells[a] > group_cells[b] : a < b;
  });
  if (groups.size() > 1 && moves.settling_cells >= kPlaceApart) {
    pool_.Run(static_cast<int>(groups.size()),
              [&](int q) { WriteGroup(moves, groups[order[static_cast<size_t>(q)]], written); });
  } else {
    for (const std::vector<size_t>& group : groups) WriteGroup(moves, group, written);
  }
  CellWriter writer(grid_, tables_, owner_.data());
  for (size_t n = 0; n < moves.bodies.size(); ++n)
    FinishWrite(writer, *moves.bodies[n], moves.places[n], written[n]);
}

/// Lifts out every body of a group, then writes each back in turn (WriteBack), into `out` by
/// their place in `moves`.
void BodySystem::WriteGroup(const Moves& moves, std::span<const size_t> group,
                            std::span<BodyWrite> out) {
  CellWriter writer(grid_, tables_, owner_.data());
  for (const size_t n : group) writer.Lift(*moves.bodies[n]);
  std::vector<std::ptrdiff_t> target;
  for (const size_t n : group) {
    Body& b = *moves.bodies[n];
    const uint32_t key = b.key;
    const Point* const to = moves.places[n].data();
    const size_t count = moves.places[n].size();
    // The places are claimed first, so that nothing pushed aside lands on one still to come.
    target.resize(count);
    for (size_t k = 0; k < count; ++k) target[k] = writer.Claim(to[k], key);
    WriteOutcome outcome;
    outcome.touched = b.bounds;
    const LiftedCell* const lifted = b.lifted.data();
    std::ptrdiff_t* const at = b.at.data();
    const bodies::Box in = moves.reach[n];
    for (size_t k = 0; k < count; ++k) {
      const std::ptrdiff_t i = writer.Put(lifted[k], to[k], target[k], key, in, outcome);
      if (i >= 0) {
        at[k] = i;
        continue;
      }
      if (target[k] >= 0) writer.Unclaim(target[k]);  // claimed again afterwards
      out[n].late.push_back(k);
    }
    b.bounds = outcome.cells;
    out[n].outcome = outcome;
  }
}

/// Puts the body's cells that found no empty cell in its reach, with the whole world to look in,
/// and marks where it moved cells for the air, for charge and (at the next Before) for the
/// cells' step. The air reads again what blocks it where a body moved, and the step looks for
/// charge again if the body or what it pushed aside holds some or makes it (Grid::charged).
void BodySystem::FinishWrite(CellWriter& writer, Body& b, std::span<const Point> places,
                             BodyWrite& w) {
  WriteOutcome& o = w.outcome;
  for (const size_t k : w.late)
    b.at[k] = writer.Put(b.lifted[k], places[k], writer.Claim(places[k], b.key), b.key,
                         writer.Everywhere(), o);
  b.bounds = o.cells;
  o.touched.Add(b.bounds);
  b.lifted.clear();
  b.placed = physics_->State(b.physics).pose;
  host_->MarkAir(o.touched, (o.asks & Tables::kBodyFan) != 0);
  if (o.charge || (o.asks & Tables::kBodyCharges) != 0) grid_.charged = true;
  moved_.push_back(o.touched);
}

}  // namespace sandfall::detail
