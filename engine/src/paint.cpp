// Painting: brush strokes swept along a line, rectangles and flood fills, clipped to the world.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <vector>

#include "world_impl.h"

namespace sandfall {

namespace {

/// The squared distance from (px, py) to the segment from (ax, ay) to (bx, by).
double SegmentDistance2(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = ax + t * dx - px, ey = ay + t * dy - py;
  return ex * ex + ey * ey;
}

/// Pulls the ends of a segment that reach beyond +-kFar (far beyond any world) in along it,
/// so that the painting's integer arithmetic cannot overflow. False if none of it is within.
bool PullIn(int& x0, int& y0, int& x1, int& y1) {
  constexpr double kFar = 1 << 20;
  auto far = [&](int v) { return std::abs(static_cast<double>(v)) > kFar; };
  if (!far(x0) && !far(y0) && !far(x1) && !far(y1)) return true;
  const double ax = x0, ay = y0, dx = static_cast<double>(x1) - ax,
               dy = static_cast<double>(y1) - ay;
  double t0 = 0.0, t1 = 1.0;
  // Liang-Barsky: the part of the segment inside each of the four half-planes.
  const double p[4] = {-dx, dx, -dy, dy}, q[4] = {ax + kFar, kFar - ax, ay + kFar, kFar - ay};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
  }
  if (t0 > t1) return false;
  x0 = static_cast<int>(std::lround(ax + t0 * dx));
  y0 = static_cast<int>(std::lround(ay + t0 * dy));
  x1 = static_cast<int>(std::lround(ax + t1 * dx));
  y1 = static_cast<int>(std::lround(ay + t1 * dy));
  return true;
}

}  // namespace

int64_t World::Impl::PaintWhere(int x0, int y0, int x1, int y1, int material, const Brush& brush,
                                const std::function<bool(int, int)>& inside,
                                const std::function<void(int, int&, int&)>& row) {
  if (material < 0 || material >= materials->Size()) return 0;
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, grid.w - 1), y1 = std::min(y1, grid.h - 1);
  const uint64_t salt = ++paints;
  // The body brush lays a rigid solid down whole: sprinkled, a stroke would be as many bodies
  // as specks.
  const bool body = brush.body && def.bodies && tables().props[static_cast<size_t>(material)].rigid;
  const uint32_t keep = body ? detail::kAlways : detail::ToChance(brush.density);
  int64_t changed = 0;
  int bx0 = grid.w, by0 = grid.h, bx1 = -1, by1 = -1;
  // A fan keeps the way it was painted to blow in its timer; painting fans over fans turns them.
  const bool fan = tables().props[static_cast<size_t>(material)].behavior == detail::Behavior::kFan;
  const uint8_t direction = static_cast<uint8_t>(brush.direction & 7);
  for (int y = y0; y <= y1; ++y) {
    int from = x0, to = x1;
    if (row) {
      row(y, from, to);
      from = std::max(from, x0), to = std::min(to, x1);
    }
    for (int x = from; x <= to; ++x) {
      Cell& cell = grid.At(x, y);
      if (cell.material == material && (!fan || cell.timer == direction)) continue;
      if (brush.only_over >= 0 && cell.material != brush.only_over) continue;
      if (!inside(x, y)) continue;
      if (keep < detail::kAlways) {
        detail::CellRandom r;
        r.Reset(detail::Mix64(salt * 0x9e3779b97f4a7c15ULL + static_cast<uint64_t>(y) * 65537 + x));
        if (!r.Roll(keep)) continue;
      }
      NoteLost(x, y, static_cast<uint8_t>(material));
      cell = FreshOutside(x, y, material, salt);
      FreshPlanes(grid.Index(x, y), static_cast<uint8_t>(material));
      if (fan) cell.timer = direction;
      if (body) bodies.Painted(grid.Index(x, y));
      ++changed;
      bx0 = std::min(bx0, x), by0 = std::min(by0, y);
      bx1 = std::max(bx1, x), by1 = std::max(by1, y);
    }
  }
  if (changed > 0) MarkOutside(bx0, by0, bx1, by1);
  return changed;
}

int64_t World::Paint(int cx, int cy, int material, const Brush& brush) {
  return PaintLine(cx, cy, cx, cy, material, brush);
}

// A stroke costs time in proportion to the cells it covers: each row is narrowed to the cells
// the brush can reach in it (a little wider, never narrower), and each cell there is tested in
// O(1). The cells painted are exactly those of the test, whatever the narrowing.
int64_t World::PaintLine(int x0, int y0, int x1, int y1, int material, const Brush& brush) {
  const int r = std::clamp(brush.radius, 0, kMaxWorldSide);
  const double reach2 = static_cast<double>(r) * r + r;  // a round edge, not a diamond
  if (!PullIn(x0, y0, x1, y1)) return 0;
  const int64_t dx = int64_t{x1} - x0, dy = int64_t{y1} - y0;
  const int64_t steps = std::max(std::abs(dx), std::abs(dy));
  const bool along_x = std::abs(dx) >= std::abs(dy);
  // Point i (0..steps) of the line moves one cell a step along its longer axis, and by 0 or 1
  // cells along the other: so the points i in [a, b] pass through every cell of the shorter
  // axis between those of points a and b.
  auto point_x = [&](int64_t i) { return steps ? x0 + dx * i / steps : int64_t{x0}; };
  auto point_y = [&](int64_t i) { return steps ? y0 + dy * i / steps : int64_t{y0}; };
  auto inside = [&](int x, int y) {
    if (!brush.square) return SegmentDistance2(x, y, x0, y0, x1, y1) <= reach2;
    // A square swept along the line: within r of some point of it along both axes. The
    // points within r of (x, y) along the longer axis are those from a to b; along the other
    // axis they cover the cells from point a's to point b's.
    const int64_t mid = along_x ? (dx < 0 ? int64_t{x0} - x : int64_t{x} - x0)
                                : (dy < 0 ? int64_t{y0} - y : int64_t{y} - y0);
    const int64_t a = std::max<int64_t>(0, mid - r), b = std::min(steps, mid + r);
    if (a > b) return false;
    const int64_t pa = along_x ? point_y(a) : point_x(a), pb = along_x ? point_y(b) : point_x(b);
    const int64_t v = along_x ? y : x;
    return v + r >= std::min(pa, pb) && v - r <= std::max(pa, pb);
  };
  // The cells of row y the brush can reach, a cell wider each side than it needs to be.
  auto row = [&](int y, int& from, int& to) {
    if (dy == 0) return;  // a row of the box, which is as tight as it gets
    double lo, hi;
    if (!brush.square) {
      // Within reach of the segment, so within reach of its line: a slab across the row.
      const double reach = std::sqrt(reach2) * std::sqrt(static_cast<double>(dx * dx + dy * dy));
      const double c = static_cast<double>(dx) * (static_cast<double>(y) - y0);
      const double e0 = (c - reach) / static_cast<double>(dy),
                   e1 = (c + reach) / static_cast<double>(dy);
      lo = x0 + std::min(e0, e1);
      hi = x0 + std::max(e0, e1);
    } else if (!along_x) {
      // The points within r of the row, along the line's longer axis, and their reach.
      const int64_t mid = dy < 0 ? int64_t{y0} - y : int64_t{y} - y0;
      const int64_t a = std::max<int64_t>(0, mid - r), b = std::min(steps, mid + r);
      if (a > b) return void(to = from - 1);
      lo = static_cast<double>(std::min(point_x(a), point_x(b)) - r);
      hi = static_cast<double>(std::max(point_x(a), point_x(b)) + r);
    } else {
      // A point's y is within a cell of the line's, so the points whose y can be within r of
      // the row are within r + 1 of it along the line.
      const double near0 = (static_cast<double>(y) - y0 - r - 1) * steps / dy;
      const double near1 = (static_cast<double>(y) - y0 + r + 1) * steps / dy;
      const double a = std::max(0.0, std::floor(std::min(near0, near1)) - 1);
      const double b = std::min(static_cast<double>(steps), std::ceil(std::max(near0, near1)) + 1);
      if (a > b) return void(to = from - 1);
      const double xa = x0 + (dx < 0 ? -a : a), xb = x0 + (dx < 0 ? -b : b);
      lo = std::min(xa, xb) - r;
      hi = std::max(xa, xb) + r;
    }
    lo = std::floor(lo) - 1, hi = std::ceil(hi) + 1;
    if (lo > from) from = lo > to ? to + 1 : static_cast<int>(lo);
    if (hi < to) to = hi < from ? from - 1 : static_cast<int>(hi);
  };
  // The box, clipped to just beyond the world (and so back into an int).
  auto clip = [](int64_t v, int side) {
    return static_cast<int>(std::clamp<int64_t>(v, -1, int64_t{side}));
  };
  const int w = impl_->grid.w, h = impl_->grid.h;
  return impl_->PaintWhere(clip(int64_t{std::min(x0, x1)} - r, w),
                           clip(int64_t{std::min(y0, y1)} - r, h),
                           clip(int64_t{std::max(x0, x1)} + r, w),
                           clip(int64_t{std::max(y0, y1)} + r, h), material, brush, inside, row);
}

int64_t World::PaintRect(int x0, int y0, int x1, int y1, int material, const Brush& brush) {
  return impl_->PaintWhere(std::min(x0, x1), std::min(y0, y1), std::max(x0, x1), std::max(y0, y1),
                           material, brush, [](int, int) { return true; });
}

int64_t World::Fill(int x, int y, int material) {
  if (!Inside(x, y) || material < 0 || material >= Materials().Size()) return 0;
  const int from = At(x, y).material;
  if (from == material) return 0;
  const int w = Width();
  std::vector<uint8_t> seen(static_cast<size_t>(w) * Height(), 0);
  std::vector<std::pair<int, int>> todo{{x, y}};
  seen[static_cast<size_t>(y) * w + x] = 1;
  int bx0 = x, by0 = y, bx1 = x, by1 = y;
  while (!todo.empty()) {
    auto [px, py] = todo.back();
    todo.pop_back();
    const int d[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& s : d) {
      const int nx = px + s[0], ny = py + s[1];
      if (!Inside(nx, ny)) continue;
      uint8_t& v = seen[static_cast<size_t>(ny) * w + nx];
      if (v || At(nx, ny).material != from) continue;
      v = 1;
      todo.emplace_back(nx, ny);
      bx0 = std::min(bx0, nx), by0 = std::min(by0, ny);
      bx1 = std::max(bx1, nx), by1 = std::max(by1, ny);
    }
  }
  Brush all;
  all.radius = 0;
  return impl_->PaintWhere(bx0, by0, bx1, by1, material, all, [&](int cx, int cy) {
    return seen[static_cast<size_t>(cy) * w + cx] != 0;
  });
}

}  // namespace sandfall
