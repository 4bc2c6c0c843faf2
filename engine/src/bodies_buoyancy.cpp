// The rigid bodies' buoyancy (BodySystem::Buoyancy, bodies.h): the liquid a body displaces,
// read from the cells beside its rows, and the surface of the liquid on each side of it.
#include <algorithm>

#include "bodies.h"

namespace sandfall::detail {
namespace {

/// Share of its speed a body wholly in a liquid loses per step (and its spin): water is thick,
/// and of the speed a body went under with, a twentieth is left after a second (0.95^60).
constexpr float kLiquidDrag = 0.05f;
/// Columns out from a floating body over which the surface of the liquid on each side is
/// averaged, past the kSurfaceSkip nearest it: the water pushed aside as a body's cells are
/// written back piles up against its sides for a step or two, and one column's top is a row off
/// as often as not while the liquid's cells shuffle.
constexpr int kSurfaceColumns = 6;
constexpr int kSurfaceSkip = 2;

/// The liquid beside one side of a body (0: left, 1: right).
struct Side {
  int x = 0, y = -1;  // its topmost liquid cell beside the body's outer run, y < 0 if none
  int open = -1;      // the lowest row with air or gas beside the outer run, -1 if none
};

/// What Buoyancy reads of the grid: the material of a cell.
struct Liquids {
  const Grid& grid;
  const Tables& tables;
  const Props& At(int x, int y) const { return tables.props[grid.At(x, y).material]; }
};

/// The liquid a body displaces, read from its runs of cells, row by row (its cells are those of
/// its box it owns): the cells of a run between two liquid cells are below that liquid's surface
/// (a body in a pool has liquid on both sides of each row under the surface, air beside the rows
/// above it). Liquid at one end and air or gas at the other means the surface is higher on one
/// side than the other (water pushed aside that has not yet flowed back under the body): the run
/// counts half. Liquid at one end and a solid at the other (a wall, another body) says nothing
/// of the far side's surface: the run counts whole. Adds the cells counted to `cells`, sets each
/// side's liquid, and returns their count weighted by the liquid's density.
double LiquidBeside(const Liquids& g, const uint32_t* owner_of, const Body& b, double& cells,
                    Side side[2]) {
  double density = 0;
  const Rect& r = b.bounds;
  for (int y = r.y0; y <= r.y1; ++y) {
    const uint32_t* owner = owner_of + g.grid.Index(0, y);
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
      const Props& left = g.At(x - 1, y);
      const Props& right = g.At(e, y);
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
      const Props& beside = g.At(outer[s], y);
      if (beside.kind == Kind::kLiquid && side[s].y < 0) side[s].x = outer[s], side[s].y = y;
      if (beside.airy) side[s].open = y;
    }
  }
  return density;
}

/// The surface on side `s` of a body `height` cells tall, which has liquid beside it: the mean
/// over kSurfaceColumns columns out from the body of the top of the liquid in each (up its
/// column from the row of the side's topmost liquid beside the body while it is liquid, or down
/// from it through air and gas), at most the body's height above that row (higher, the body is
/// wholly under on that side). The kSurfaceSkip columns nearest the body are left out if there
/// are more: the column beside it alone would float a block of ice a row higher than the water
/// round it.
float SurfaceLevel(const Liquids& g, const Side& side, int s, int height) {
  int tops[kSurfaceSkip + kSurfaceColumns];
  int columns = 0;
  for (int k = 0; k < kSurfaceSkip + kSurfaceColumns; ++k) {
    const int x = side.x + (s == 0 ? -k : k);
    if (x < 0 || x >= g.grid.w) break;
    int y = side.y;
    if (g.At(x, y).kind == Kind::kLiquid) {
      const int top = std::max(0, side.y - height);
      while (y > top && g.At(x, y - 1).kind == Kind::kLiquid) --y;
    } else {
      while (y < std::min(g.grid.h - 1, side.y + height) && g.At(x, y).airy) ++y;
      if (g.At(x, y).kind != Kind::kLiquid) break;  // a wall, or the pool's floor: no surface
    }
    tops[columns++] = y;  // the top edge of that cell
  }
  const int from = columns > kSurfaceSkip ? kSurfaceSkip : 0;
  double sum = 0;
  for (int k = from; k < columns; ++k) sum += tops[k];
  return static_cast<float>(sum / (columns - from));
}

}  // namespace

/// The liquid's count of the body's cells (LiquidBeside) is what is returned, to see the liquid
/// change round a body at rest. What pushes it up is the liquid under the surface round it, as
/// Archimedes has it: the part of its shapes below the surface, at the pose Box2D has it in now
/// (Physics::SetBuoyancy), not its cells, which lag it and move by whole cells: counted, they would
/// make the buoyancy jump a cell's worth at a time, and lag the body's turn.
double BodySystem::Buoyancy(const Body& b, bool push) {
  const Liquids g{grid_, tables_};
  double cells = 0;
  Side side[2];
  const double density = LiquidBeside(g, owner_.data(), b, cells, side);
  if (!push) return density;
  if (cells == 0 || (side[0].y < 0 && side[1].y < 0)) {
    physics_->Dry(b.physics);
    return density;
  }
  float level[2] = {0, 0};
  const int height = b.bounds.y1 - b.bounds.y0 + 1;
  for (int s = 0; s < 2; ++s)
    if (side[s].y >= 0) level[s] = SurfaceLevel(g, side[s], s, height);
  // Level, at the mean of the two sides: the surface round a body is uneven by a row or so from
  // step to step as the liquid's cells shuffle, and a line from one side's to the other's would
  // tilt with it, rocking floating bodies that way. A side with no liquid is open (air or gas
  // beside the body below the other side's surface: its level is the body's bottom, so half the
  // rows under count, as counted above) or closed (a solid: the other side's level alone).
  for (int s = 0; s < 2; ++s) {
    if (side[s].y >= 0) continue;
    const int other = s ^ 1;
    const bool open = side[s].open >= side[other].y;
    level[s] = open ? static_cast<float>(b.bounds.y1 + 1) : level[other];
  }
  physics_->SetBuoyancy(b.physics, 0.5f * (level[0] + level[1]),
                        static_cast<float>(density / cells), kLiquidDrag);
  return density;
}

}  // namespace sandfall::detail
