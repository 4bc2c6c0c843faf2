// What a rigid body's hard impact breaks (BodySystem::Shatter and BreakStruck, bodies.h): a
// brittle body cracks into shards, and brittle cells of the static world it hit break.
#include <algorithm>
#include <cmath>

#include "bodies.h"
#include "flight.h"

namespace sandfall::detail {
namespace {

using bodies::Point;

/// Cells in the order of the grid's rows.
bool RowOrder(const Point& a, const Point& b) {
  return a.y != b.y ? a.y < b.y : a.x < b.x;
}

/// No cell of the body changed speed in the step by more than this (its middle's change, and
/// its spin's at the furthest cell), not counting gravity: no impact FindImpact sees is harder.
float ImpactBound(const Body& b, const bodies::BodyState& before, const bodies::BodyState& after) {
  const float dvx = after.vx - before.vx, dvy = after.vy - before.vy - bodies::PhysicsDef{}.gravity;
  return std::abs(dvx) + std::abs(dvy) +
         std::abs(after.spin - before.spin) * 2.0f * (b.reach + 1.0f);
}

}  // namespace

void BodySystem::Shatter(Body& b, const bodies::BodyState& before) {
  // A hard impact breaks a brittle body (bodies/shatter.h): its cells near the point of impact
  // turn into their powder now, and at the next step it is rebuilt as a damaged body is, each
  // shard between the cracks a body of its own.
  if (b.damaged || static_cast<int>(b.at.size()) < bodies::kMinShatterCells) return;
  const bodies::BodyState after = physics_->State(b.physics);
  if (!after.awake) return;  // asleep: at rest, or put to rest by Box2D (which stops it)
  // A body struck by another while the ground holds it changes speed little: what it takes then
  // is the other's push (a stone dropped on a pane lying on the floor). Too gentle a blow for
  // the most brittle material breaks nothing, whatever the body is made of.
  const bodies::Physics::Struck struck = physics_->StruckBy(b.physics);
  const float bound = ImpactBound(b, before, after);
  if (bound <= tables_.least_shatter && struck.speed <= tables_.least_shatter) return;
  const auto& props = tables_.props;
  float least = 0;  // the lowest shatter_speed of its cells
  for (const std::ptrdiff_t i : b.at) {
    const float s = props[grid_.cells.origin[i].material].shatter_speed;
    if (s > 0 && (least == 0 || s < least)) least = s;
  }
  if (least == 0) return;
  if (bound <= least && struck.speed <= least) return;
  std::vector<Point> cells;
  for (const std::ptrdiff_t i : b.at) cells.push_back(CellOf(i));
  bodies::Impact impact = bodies::FindImpact(cells, before, after, bodies::PhysicsDef{}.gravity);
  if (struck.speed > impact.speed)
    impact = bodies::StruckAt(cells, struck.speed, struck.x, struck.y);
  if (impact.speed <= least) return;
  std::vector<uint8_t> flags(b.at.size(), 0);
  for (size_t k = 0; k < b.at.size(); ++k) {
    const Props& p = props[grid_.cells.origin[b.at[k]].material];
    if (p.shatter_speed <= 0 || p.shatter_speed >= impact.speed) continue;
    flags[k] = bodies::kBreaks | (p.crumbles_into != 0 ? bodies::kPowders : 0);
  }
  const uint64_t seed = Mix64(host_->seed() ^ Mix64(host_->step() ^ (uint64_t{b.key} << 32)));
  b.crack = bodies::Crack(cells, flags, impact, impact.speed / least, seed);
  b.impact = impact;
  b.damaged = true;
  for (size_t k = 0; k < b.at.size(); ++k) {
    if (b.crack[k] != bodies::kPowder) continue;
    const std::ptrdiff_t i = b.at[k];
    owner_[static_cast<size_t>(i)] = 0;
    host_->Crumble(cells[k], seed ^ static_cast<uint64_t>(i));
  }
}

void BodySystem::BreakStruck(Body& b, const bodies::BodyState& before) {
  if (b.at.empty() || tables_.least_shatter <= 0) return;
  const bodies::BodyState after = physics_->State(b.physics);
  if (!after.awake) return;
  // Nothing it hit breaks: most bodies stop here.
  if (ImpactBound(b, before, after) <= tables_.least_shatter) return;
  const float gravity = bodies::PhysicsDef{}.gravity;
  std::vector<Point> cells;
  for (const std::ptrdiff_t i : b.at) cells.push_back(CellOf(i));
  const bodies::Impact impact = bodies::FindImpact(cells, before, after, gravity);
  if (impact.speed <= tables_.least_shatter || (impact.nx == 0 && impact.ny == 0)) return;
  float takes = 0;
  const std::vector<Point> hits = StruckCells(b, cells, impact, before, takes);
  if (hits.empty()) return;
  // Breaking through took the blow that the material takes: the body goes on as it came, that
  // much slower along the push, instead of bouncing off what is no longer there, and so do the
  // shards of the hole it goes on through.
  const float vx = before.vx + impact.nx * takes, vy = before.vy + gravity + impact.ny * takes;
  const float over = impact.speed / takes;
  const uint64_t seed =
      Mix64(host_->seed() ^ Mix64(host_->step() ^ (uint64_t{b.key} << 32) ^ 0x5a11ULL));
  BreakAround(hits, WayThrough(hits, impact, over), over, impact.speed, seed, vx, vy);
  physics_->SetVelocity(b.physics, vx, vy, before.spin);
}

/// What the body hit lies behind its cells, against the push: a cell or two past each of them,
/// the first there that is not the body's own. Only brittle cells of the static world knocked
/// harder than their shatter_speed break (another body breaks by its own Shatter). Returns
/// them, and in `takes` the highest shatter_speed among them.
std::vector<Point> BodySystem::StruckCells(const Body& b, std::span<const Point> cells,
                                           const bodies::Impact& impact,
                                           const bodies::BodyState& before, float& takes) const {
  const auto& props = tables_.props;
  const float reach = 1.5f + std::min(6.0f, std::abs(before.vx) + std::abs(before.vy));
  std::vector<Point> hits;
  for (const Point& c : cells) {
    for (float t = 1.0f; t <= reach; t += 0.5f) {
      const int x = static_cast<int>(std::floor(c.x + 0.5f - impact.nx * t));
      const int y = static_cast<int>(std::floor(c.y + 0.5f - impact.ny * t));
      if (x < 0 || y < 0 || x >= grid_.w || y >= grid_.h) break;
      const uint32_t o = owner_[static_cast<size_t>(grid_.Index(x, y))];
      if (o == b.key) break;  // the body's own: this cell is not on the side it was hit
      const Props& p = props[grid_.At(x, y).material];
      if (o == 0 && p.kind == Kind::kEmpty) continue;
      if (o == 0 && p.kind == Kind::kStatic && p.shatter_speed > 0 &&
          p.shatter_speed < impact.speed) {
        if (hits.empty() || hits.back().x != x || hits.back().y != y) hits.push_back({x, y});
        takes = std::max(takes, p.shatter_speed);
      }
      break;
    }
  }
  return hits;
}

/// Whether the cell at (x, y) is a brittle cell of the static world that a blow of `speed` breaks.
bool BodySystem::BreaksAt(int x, int y, float speed) const {
  if (x < 0 || y < 0 || x >= grid_.w || y >= grid_.h) return false;
  const std::ptrdiff_t i = grid_.Index(x, y);
  const Props& p = tables_.props[grid_.cells.origin[i].material];
  return owner_[static_cast<size_t>(i)] == 0 && p.kind == Kind::kStatic && p.shatter_speed > 0 &&
         p.shatter_speed < speed;
}

/// The way a body goes on through what it broke: from each hit, and from the cells beside it
/// across the body's way, on along the way (against the push), the brittle static cells a blow
/// `over` times what they take breaks, as far as they run and at most 1 + over cells from where
/// the ray starts (the reach of the break round a hit, BreakAround, without its ragged rim). A
/// pane a few cells thick so breaks through under the whole body and a cell wider on each side:
/// through a hole just its width, or with what is left under a corner, it would tilt and wedge.
/// In row order.
std::vector<Point> BodySystem::WayThrough(std::span<const Point> hits, const bodies::Impact& impact,
                                          float over) const {
  const float depth = 1.0f + std::min(6.0f, over);
  const int sx = static_cast<int>(std::lround(-impact.ny)),
            sy = static_cast<int>(std::lround(impact.nx));
  std::vector<Point> way;
  for (const Point& h : hits) {
    for (const int side : {-1, 0, 1}) {
      const Point from{h.x + side * sx, h.y + side * sy};
      if (!BreaksAt(from.x, from.y, impact.speed)) continue;
      way.push_back(from);
      Point last = from;
      for (float t = 0.5f; t <= depth; t += 0.5f) {
        const int x =
            static_cast<int>(std::floor(static_cast<float>(from.x) + 0.5f - impact.nx * t));
        const int y =
            static_cast<int>(std::floor(static_cast<float>(from.y) + 0.5f - impact.ny * t));
        if (x == last.x && y == last.y) continue;
        if (!BreaksAt(x, y, impact.speed)) break;
        way.push_back({x, y});
        last = {x, y};
      }
    }
  }
  std::sort(way.begin(), way.end(), RowOrder);
  way.erase(std::unique(way.begin(), way.end()), way.end());
  return way;
}

/// Breaks the brittle static cells round `hits` that a blow of `speed` breaks: the harder the
/// blow (`over`: how many times what the material takes), the wider the break round where the
/// body met it: a cell at what the material takes, a cell more for each time over, at most six,
/// and a ragged rim a cell on; and every cell of `way` (WayThrough), whose shards are thrown on
/// at (vx, vy), cells/step, ahead of the body: at rest they would be, to the body, the pane they
/// were.
void BodySystem::BreakAround(std::span<const Point> hits, std::span<const Point> way, float over,
                             float speed, uint64_t seed, float vx, float vy) {
  const auto& props = tables_.props;
  const float r = std::min(6.0f, over);
  const int ri = static_cast<int>(std::ceil(r + 1.0f));
  int x0 = hits[0].x, y0 = hits[0].y, x1 = x0, y1 = y0;
  for (const Point& h : hits)
    x0 = std::min(x0, h.x), y0 = std::min(y0, h.y), x1 = std::max(x1, h.x), y1 = std::max(y1, h.y);
  for (int y = std::max(y0 - ri, 0); y <= std::min(y1 + ri, grid_.h - 1); ++y) {
    for (int x = std::max(x0 - ri, 0); x <= std::min(x1 + ri, grid_.w - 1); ++x) {
      if (!BreaksAt(x, y, speed)) continue;
      if (std::binary_search(way.begin(), way.end(), Point{x, y}, RowOrder)) continue;
      const std::ptrdiff_t i = grid_.Index(x, y);
      int nearest = INT32_MAX;
      for (const Point& h : hits)
        nearest = std::min(nearest, (x - h.x) * (x - h.x) + (y - h.y) * (y - h.y));
      const float d = std::sqrt(static_cast<float>(nearest));
      if (d > r + 1.0f) continue;
      if (d > r && (Mix64(seed ^ static_cast<uint64_t>(i)) & 1) == 0) continue;
      host_->NoteLost(x, y, props[grid_.cells.origin[i].material].crumbles_into);
      host_->Crumble({x, y}, seed ^ static_cast<uint64_t>(i));
    }
  }
  const int qx = static_cast<int>(std::lround(vx * 4.0f)),
            qy = static_cast<int>(std::lround(vy * 4.0f));
  for (const Point& c : way) {
    const std::ptrdiff_t i = grid_.Index(c.x, c.y);
    host_->NoteLost(c.x, c.y, props[grid_.cells.origin[i].material].crumbles_into);
    host_->Crumble(c, seed ^ static_cast<uint64_t>(i));
    Cell& shard = grid_.cells.origin[i];
    if (props[shard.material].kind == Kind::kPowder) Launch(shard, qx, qy);
  }
}

}  // namespace sandfall::detail
