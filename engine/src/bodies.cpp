// The rigid bodies in the step (issue 17): the one fixed point at the start of each step, on the
// calling thread, where pieces of rigid cells that came loose become bodies, awake bodies are
// lifted out of the grid, Box2D steps and their cells are written back at the new pose.
//
// A body's cells are ordinary cells of the grid between two steps: heat, fire and reactions act
// on them as on any static cell. They are static, so no rule moves them; a rule that turns one
// into something else (burning out, melting) goes through StepContext::Replace, which notes the
// place, and the body gives the cell up at the next fixed point. So the world's table of bodies
// keeps, for each body, where each of its cells is, and a per-cell owner beside the grid (not a
// plane: nothing the rules do ever moves it).
#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "bodies/physics.h"
#include "bodies/pieces.h"
#include "bodies/placement.h"
#include "bodies/shapes.h"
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
  std::vector<LiftedCell> lifted;  // during the fixed point: its cells, out of the grid
  bool damaged = false;            // lost a cell since the last fixed point
};

struct BodyWorld {
  std::unique_ptr<bodies::Physics> physics;
  std::vector<Body> list;       // in the order they were made: the order of every pass
  std::vector<uint32_t> owner;  // per world cell (y * w + x): the key of its body, 0 for none
  bodies::Mask solid;           // per world cell: kSolid where bodies collide with the world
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

Point CellOf(const Grid& g, std::ptrdiff_t i) {
  return {static_cast<int32_t>(i % g.stride), static_cast<int32_t>(i / g.stride)};
}
size_t OwnerIndex(const Grid& g, int x, int y) {
  return static_cast<size_t>(y) * static_cast<size_t>(g.w) + static_cast<size_t>(x);
}

/// Whether bodies collide with the cell: static cells of no body, and powder at rest (so a
/// body lands on a pile rather than sinking through it).
bool SolidForBodies(const Props& p, const Cell& c) {
  if (p.kind == Kind::kStatic) return true;
  return p.kind == Kind::kPowder && c.Speed() == 0 && !detail::Flying(c);
}

}  // namespace

void World::Impl::StepBodies() {
  if (!def.bodies) return;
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
  if (!bodies && gone.empty()) return;
  const auto& props = tables().props;
  auto rigid = [&](std::ptrdiff_t i) { return props[grid.cells.origin[i].material].rigid; };

  if (!bodies) {
    bodies.reset(new detail::BodyWorld);
    bodies->owner.assign(static_cast<size_t>(grid.w) * grid.h, 0);
    bodies->solid = bodies::Mask(grid.w, grid.h);
    bodies->physics = std::make_unique<bodies::Physics>(bodies::PhysicsDef{}, grid.w, grid.h);
    for (int y = 0; y < grid.h; ++y)
      for (int x = 0; x < grid.w; ++x) {
        const Cell& c = grid.At(x, y);
        bodies->solid.At(x, y) = SolidForBodies(props[c.material], c) ? bodies::kSolid : 0;
      }
    std::vector<uint8_t> all(static_cast<size_t>(grid.cw) * grid.ch, 1);
    bodies->physics->UpdateStatic(bodies->solid.View(), all);
  }
  BodyWorld& bw = *bodies;

  auto inside = [&](int x, int y) { return x >= 0 && y >= 0 && x < grid.w && y < grid.h; };
  auto owner = [&](std::ptrdiff_t i) -> uint32_t& {
    const Point p = CellOf(grid, i);
    return bw.owner[OwnerIndex(grid, p.x, p.y)];
  };

  // Cells the bodies lost: the body gives them up (it is rebuilt below); cells of the static
  // world that went may have held a piece up.
  std::vector<std::ptrdiff_t> freed;  // rigid cells beside a lost one, in the static world
  for (const std::ptrdiff_t i : gone) {
    const Point p = CellOf(grid, i);
    if (uint32_t& o = owner(i); o != 0) {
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

  std::vector<Body> made;
  // A body of the cells at grid indices `at`, which sit at `local` in a frame at `pose`, moving
  // as `vel` says at a point of the grid. Its own origin is its cells' top-left corner.
  auto make = [&](std::vector<Point> local, std::vector<std::ptrdiff_t> at,
                  const bodies::Pose& pose, auto vel) {
    int x0 = local[0].x, y0 = local[0].y, x1 = x0, y1 = y0;
    for (const Point& q : local)
      x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x),
      y1 = std::max(y1, q.y);
    bodies::Mask mask(x1 - x0 + 1, y1 - y0 + 1);
    double density = 0.0;
    for (size_t k = 0; k < local.size(); ++k) {
      local[k].x -= x0, local[k].y -= y0;
      mask.At(local[k].x, local[k].y) = bodies::kRigid;
      density += props[grid.cells.origin[at[k]].material].density;
    }
    const float c = std::cos(pose.angle), s = std::sin(pose.angle);
    const bodies::Pose origin{pose.x + c * static_cast<float>(x0) - s * static_cast<float>(y0),
                              pose.y + s * static_cast<float>(x0) + c * static_cast<float>(y0),
                              pose.angle};
    float vx = 0, vy = 0, spin = 0;
    vel(origin.x, origin.y, vx, vy, spin);
    Body b;
    b.key = bw.next_key++;
    b.physics = bw.physics->AddBody(bodies::Decompose(mask.View()),
                                    static_cast<float>(density / static_cast<double>(local.size())),
                                    origin, vx, vy, spin);
    b.local = std::move(local);
    b.at = std::move(at);
    for (const std::ptrdiff_t i : b.at) owner(i) = b.key;
    made.push_back(std::move(b));
  };

  // A damaged body is rebuilt from the cells it kept: each 4-connected part of them is a body of
  // its own, moving as the old one did at its origin.
  for (Body& b : bw.list) {
    if (!b.damaged) continue;
    std::vector<Point> local;
    std::vector<std::ptrdiff_t> at;
    for (size_t k = 0; k < b.at.size(); ++k)
      if (owner(b.at[k]) == b.key) local.push_back(b.local[k]), at.push_back(b.at[k]);
    const bodies::BodyState st = bw.physics->State(b.physics);
    bw.physics->RemoveBody(b.physics);
    b.physics = -1;
    for (const std::ptrdiff_t i : at) owner(i) = 0;
    if (local.empty()) continue;
    int x0 = local[0].x, y0 = local[0].y, x1 = x0, y1 = y0;
    for (const Point& q : local)
      x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x),
      y1 = std::max(y1, q.y);
    bodies::Mask mask(x1 - x0 + 1, y1 - y0 + 1);
    std::vector<size_t> of(mask.flags.size());
    for (size_t k = 0; k < local.size(); ++k) {
      mask.At(local[k].x - x0, local[k].y - y0) = bodies::kRigid;
      of[static_cast<size_t>(local[k].y - y0) * mask.width + (local[k].x - x0)] = k;
    }
    bodies::PieceLimits whole;
    whole.min_cells = 1, whole.max_cells = 1 << 30, whole.max_side = 1 << 30;
    whole.edges_anchor = false;
    for (const bodies::Piece& piece : bodies::FindPieces(mask.View(), whole).pieces) {
      std::vector<Point> pl;
      std::vector<std::ptrdiff_t> pa;
      for (const Point& q : piece.cells) {
        const size_t k = of[static_cast<size_t>(q.y) * mask.width + q.x];
        pl.push_back(local[k]), pa.push_back(at[k]);
      }
      make(std::move(pl), std::move(pa), st.pose,
           [&](float px, float py, float& vx, float& vy, float& spin) {
             vx = st.vx - st.spin * (py - st.pose.y);
             vy = st.vy + st.spin * (px - st.pose.x);
             spin = st.spin;
           });
    }
  }
  std::erase_if(bw.list, [](const Body& b) { return b.physics < 0; });

  // Pieces of the static world that nothing holds up any more: each is flooded from a rigid cell
  // beside a lost one, at most once a step, and given up as soon as it is held (by an anchored
  // material beside it or the world's edge) or too big to move.
  std::unordered_set<std::ptrdiff_t> seen;
  for (const std::ptrdiff_t seed : freed) {
    if (!seen.insert(seed).second) continue;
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
    std::vector<Point> local;
    for (const std::ptrdiff_t i : piece) local.push_back(CellOf(grid, i));
    make(std::move(local), std::move(piece), bodies::Pose{},
         [](float, float, float& vx, float& vy, float& spin) { vx = vy = spin = 0; });
  }
  for (Body& b : made) bw.list.push_back(std::move(b));
  if (bw.list.empty()) return;

  // Lift the awake bodies out of the grid, every plane of their cells with them.
  std::vector<uint8_t> changed(static_cast<size_t>(grid.cw) * grid.ch, 0);
  auto touch = [&](std::ptrdiff_t i) {
    const Point p = CellOf(grid, i);
    changed[static_cast<size_t>((p.y / kChunkSize) * grid.cw + p.x / kChunkSize)] = 1;
  };
  const int here = static_cast<int>(step & 1);
  for (int cy = 0; cy < grid.ch; ++cy)
    for (int cx = 0; cx < grid.cw; ++cx) {
      const detail::Chunk& k = grid.ChunkAt(cx, cy);
      if (!k.pending[here][0].Empty() || !k.pending[here][1].Empty())
        changed[static_cast<size_t>(cy * grid.cw + cx)] = 1;
    }
  std::vector<Body*> moving;
  for (Body& b : bw.list) {
    if (!bw.physics->State(b.physics).awake) continue;
    moving.push_back(&b);
    b.lifted.resize(b.at.size());
    for (size_t k = 0; k < b.at.size(); ++k) {
      const std::ptrdiff_t i = b.at[k];
      LiftedCell& l = b.lifted[k];
      l.cell = grid.cells.origin[i];
#define SANDFALL_PLANE_LIFT(Plane, member) l.member = grid.member.origin[i];
      SANDFALL_PLANES(SANDFALL_PLANE_LIFT)
#undef SANDFALL_PLANE_LIFT
      Empty(i);
      owner(i) = 0;
      touch(i);
    }
  }

  // The static world's outline where cells changed, then Box2D's step.
  for (int cy = 0; cy < grid.ch; ++cy)
    for (int cx = 0; cx < grid.cw; ++cx) {
      if (!changed[static_cast<size_t>(cy * grid.cw + cx)]) continue;
      const detail::Chunk& k = grid.ChunkAt(cx, cy);
      for (int y = k.y0; y <= k.y1; ++y)
        for (int x = k.x0; x <= k.x1; ++x) {
          const Cell& c = grid.At(x, y);
          const bool solid =
              bw.owner[OwnerIndex(grid, x, y)] == 0 && SolidForBodies(props[c.material], c);
          bw.solid.At(x, y) = solid ? bodies::kSolid : 0;
        }
    }
  bw.physics->UpdateStatic(bw.solid.View(), changed);
  bw.physics->Step();

  // Write the moving bodies back where Box2D put them. A cell lands on the grid cell
  // PlaceCells gives it; what was there, powder, liquid or gas, is pushed to the nearest empty
  // cell; if that grid cell is taken by something solid (the world, or a body) the body's cell
  // takes the nearest empty cell itself. Every cell ends up somewhere, one cell each.
  auto nearest_empty = [&](int x, int y) -> std::ptrdiff_t {
    const int most = std::max(grid.w, grid.h);
    for (int r = 1; r <= most; ++r) {
      for (int dy = -r; dy <= r; ++dy) {
        const int step_x = (dy == -r || dy == r) ? 1 : 2 * r;
        for (int dx = -r; dx <= r; dx += step_x) {
          const int nx = x + dx, ny = y + dy;
          if (!inside(nx, ny)) continue;
          const std::ptrdiff_t n = grid.Index(nx, ny);
          if (grid.cells.origin[n].material == 0 && owner(n) == 0) return n;
        }
      }
    }
    return -1;
  };
  auto move_cell = [&](std::ptrdiff_t from, std::ptrdiff_t to) {
    grid.cells.origin[to] = grid.cells.origin[from];
#define SANDFALL_PLANE_MOVE(Plane, member) grid.member.origin[to] = grid.member.origin[from];
    SANDFALL_PLANES(SANDFALL_PLANE_MOVE)
#undef SANDFALL_PLANE_MOVE
    Empty(from);
  };
  for (Body* b : moving) {
    const bodies::BodyState st = bw.physics->State(b->physics);
    const std::vector<Point> to = bodies::PlaceCells(b->local, st.pose);
    // The targets are claimed first, so that nothing pushed aside lands on one still to come.
    std::vector<std::ptrdiff_t> target(to.size(), -1);
    for (size_t k = 0; k < to.size(); ++k) {
      if (!inside(to[k].x, to[k].y)) continue;
      const std::ptrdiff_t i = grid.Index(to[k].x, to[k].y);
      if (owner(i) != 0 || props[grid.cells.origin[i].material].kind == Kind::kStatic) continue;
      target[k] = i;
      owner(i) = b->key;
    }
    int bx0 = grid.w, by0 = grid.h, bx1 = -1, by1 = -1;
    auto box = [&](std::ptrdiff_t i) {
      const Point p = CellOf(grid, i);
      bx0 = std::min(bx0, p.x), by0 = std::min(by0, p.y);
      bx1 = std::max(bx1, p.x), by1 = std::max(by1, p.y);
      touch(i);
    };
    for (const std::ptrdiff_t i : b->at) box(i);
    for (size_t k = 0; k < to.size(); ++k) {
      std::ptrdiff_t i = target[k];
      if (i < 0) {
        const Point p{std::clamp(to[k].x, 0, grid.w - 1), std::clamp(to[k].y, 0, grid.h - 1)};
        i = nearest_empty(p.x, p.y);
        owner(i) = b->key;
      } else if (grid.cells.origin[i].material != 0) {
        const Point p = CellOf(grid, i);
        const std::ptrdiff_t free = nearest_empty(p.x, p.y);
        move_cell(i, free);
        box(free);
      }
      const LiftedCell& l = b->lifted[k];
      grid.cells.origin[i] = l.cell;
#define SANDFALL_PLANE_PUT(Plane, member) grid.member.origin[i] = l.member;
      SANDFALL_PLANES(SANDFALL_PLANE_PUT)
#undef SANDFALL_PLANE_PUT
      b->at[k] = i;
      box(i);
    }
    b->lifted.clear();
    MarkOutside(bx0, by0, bx1, by1);
  }
}

}  // namespace sandfall
