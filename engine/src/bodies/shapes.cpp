// Shapes: marching squares, Douglas-Peucker, ear clipping and Hertel-Mehlhorn on lattice points.
//
// [SECTION] Lattice arithmetic
// [SECTION] Outlines
// [SECTION] Simplification
// [SECTION] Convex polygons
// [SECTION] Pieces
// [SECTION] Static chains
#include "bodies/shapes.h"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <unordered_map>

namespace sandfall::bodies {

namespace {

//-----------------------------------------------------------------------------
// [SECTION] Lattice arithmetic
//-----------------------------------------------------------------------------

/// Twice the signed area of the triangle o, a, b: > 0 when a -> b turns left about o (in the
/// (x, y) numbers; that is counter-clockwise for Box2D, clockwise on the screen).
int64_t Cross(Point o, Point a, Point b) {
  return static_cast<int64_t>(a.x - o.x) * (b.y - o.y) -
         static_cast<int64_t>(a.y - o.y) * (b.x - o.x);
}

int Sign(int64_t v) {
  return (v > 0) - (v < 0);
}

uint64_t Key(Point p) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(p.x)) << 32) | static_cast<uint32_t>(p.y);
}

uint64_t EdgeKey(int a, int b) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
}

/// Whether c, known to be on the line through a and b, lies on the segment between them.
bool Within(Point a, Point b, Point c) {
  return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
         c.y <= std::max(a.y, b.y);
}

/// Whether segments ab and cd share any point.
bool SegmentsMeet(Point a, Point b, Point c, Point d) {
  if (std::max(a.x, b.x) < std::min(c.x, d.x) || std::max(c.x, d.x) < std::min(a.x, b.x) ||
      std::max(a.y, b.y) < std::min(c.y, d.y) || std::max(c.y, d.y) < std::min(a.y, b.y)) {
    return false;
  }
  const int o1 = Sign(Cross(a, b, c)), o2 = Sign(Cross(a, b, d));
  const int o3 = Sign(Cross(c, d, a)), o4 = Sign(Cross(c, d, b));
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && Within(a, b, c)) || (o2 == 0 && Within(a, b, d)) ||
         (o3 == 0 && Within(c, d, a)) || (o4 == 0 && Within(c, d, b));
}

//-----------------------------------------------------------------------------
// [SECTION] Outlines
//-----------------------------------------------------------------------------

/// The four directions of a unit edge; +1 is a left turn in the (x, y) numbers.
constexpr std::array<Point, 4> kStep = {{{1, 0}, {0, 1}, {-1, 0}, {0, -1}}};

/// A unit edge of an outline: from corner (x, y) one step in direction d, cells on its left.
struct Edge {
  int32_t x = 0, y = 0;
  int d = -1;  // -1: none

  Point Start() const { return {x, y}; }
  Point End() const { return {x + kStep[d].x, y + kStep[d].y}; }
  bool operator==(const Edge&) const = default;
};

/// The outline of the cells of a mask that have one of `bits`, edge by edge. At each corner the
/// edge that continues an outline follows from the 2x2 cells around it (the marching squares
/// cases); the two saddle cases (cells touching at the corner only) turn by the connectivity.
class Outline {
 public:
  Outline(const MaskView& mask, uint8_t bits, Connectivity connectivity)
      : mask_(mask), bits_(bits), connectivity_(connectivity) {}

  bool Filled(int x, int y) const { return mask_.Has(x, y, bits_); }

  /// The cell on the edge's left, which the edge bounds.
  Point Owner(Edge e) const {
    switch (e.d) {
      case 0:
        return {e.x, e.y};
      case 1:
        return {e.x - 1, e.y};
      case 2:
        return {e.x - 1, e.y - 1};
      default:
        return {e.x, e.y - 1};
    }
  }
  /// The cell on the edge's right, outside.
  Point Outside(Edge e) const {
    switch (e.d) {
      case 0:
        return {e.x, e.y - 1};
      case 1:
        return {e.x, e.y};
      case 2:
        return {e.x - 1, e.y};
      default:
        return {e.x - 1, e.y - 1};
    }
  }
  bool Exists(Edge e) const {
    const Point in = Owner(e), out = Outside(e);
    return Filled(in.x, in.y) && !Filled(out.x, out.y);
  }

  /// The edge after e. Hugging the cell on the left (a left turn first) keeps cells that touch
  /// at a corner apart; a right turn first joins them.
  Edge Next(Edge e) const {
    const Point v = e.End();
    static constexpr std::array<int, 3> kApart = {1, 0, 3}, kJoined = {3, 0, 1};
    const auto& turns = connectivity_ == Connectivity::kFour ? kApart : kJoined;
    for (int turn : turns) {
      const Edge n{v.x, v.y, (e.d + turn) & 3};
      if (Exists(n)) return n;
    }
    return {};
  }
  /// The edge before e.
  Edge Prev(Edge e) const {
    for (int d = 0; d < 4; ++d) {
      const Edge in{e.x - kStep[d].x, e.y - kStep[d].y, d};
      if (Exists(in) && Next(in) == e) return in;
    }
    return {};
  }

 private:
  MaskView mask_;
  uint8_t bits_;
  Connectivity connectivity_;
};

/// Walks a closed outline from `start`, calling visit on each edge; returns its corners.
template <typename Visit>
Loop WalkLoop(const Outline& outline, Edge start, Visit visit) {
  Loop corners;
  Edge e = start;
  do {
    visit(e);
    const Edge n = outline.Next(e);
    if (n.d < 0) break;  // not a closed outline: cannot happen for edges that exist
    if (n.d != e.d) corners.push_back(e.End());
    e = n;
  } while (!(e == start));
  return corners;
}

}  // namespace

int64_t TwiceArea(std::span<const Point> loop) {
  int64_t sum = 0;
  for (size_t i = 0; i < loop.size(); ++i) {
    const Point a = loop[i], b = loop[(i + 1) % loop.size()];
    sum += static_cast<int64_t>(a.x) * b.y - static_cast<int64_t>(b.x) * a.y;
  }
  return sum;
}

std::vector<Loop> TraceLoops(const MaskView& mask, uint8_t bits, Connectivity connectivity) {
  const Outline outline(mask, bits, connectivity);
  // Every outline has an edge running right (+x), along the top of a cell with none above:
  // those are the starts, marked as the walk passes them.
  const int row = mask.width + 1;
  std::vector<uint8_t> passed(static_cast<size_t>(row) * (mask.height + 1), 0);
  std::vector<Loop> loops;
  for (int y = 0; y <= mask.height; ++y) {
    for (int x = 0; x < mask.width; ++x) {
      const Edge start{x, y, 0};
      if (passed[static_cast<size_t>(y) * row + x] || !outline.Exists(start)) continue;
      loops.push_back(WalkLoop(outline, start, [&](Edge e) {
        if (e.d == 0) passed[static_cast<size_t>(e.y) * row + e.x] = 1;
      }));
    }
  }
  return loops;
}

std::vector<Loop> SplitPinches(const Loop& loop) {
  std::vector<Loop> out;
  Loop stack;
  std::unordered_map<uint64_t, size_t> at;  // corner -> its place in the stack
  for (Point p : loop) {
    const auto seen = at.find(Key(p));
    if (seen == at.end()) {
      at.emplace(Key(p), stack.size());
      stack.push_back(p);
      continue;
    }
    // The corners since p's first visit close a loop of their own.
    const size_t first = seen->second;
    Loop sub(stack.begin() + static_cast<std::ptrdiff_t>(first), stack.end());
    for (size_t i = first + 1; i < stack.size(); ++i) at.erase(Key(stack[i]));
    stack.resize(first + 1);
    if (sub.size() >= 3) out.push_back(std::move(sub));
  }
  if (stack.size() >= 3) out.push_back(std::move(stack));
  return out;
}

Loop RemoveCollinear(Loop loop) {
  bool changed = true;
  while (changed && loop.size() >= 3) {
    changed = false;
    for (size_t i = 0; i < loop.size() && loop.size() >= 3;) {
      const size_t n = loop.size();
      if (Cross(loop[(i + n - 1) % n], loop[i], loop[(i + 1) % n]) == 0) {
        loop.erase(loop.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
      } else {
        ++i;
      }
    }
  }
  return loop;
}

bool IsSimple(std::span<const Point> loop) {
  const size_t n = loop.size();
  if (n < 3) return false;
  std::vector<uint64_t> keys(n);
  for (size_t i = 0; i < n; ++i) keys[i] = Key(loop[i]);
  std::sort(keys.begin(), keys.end());
  if (std::adjacent_find(keys.begin(), keys.end()) != keys.end()) return false;
  for (size_t i = 0; i < n; ++i) {
    const Point a = loop[i], b = loop[(i + 1) % n];
    // Neighbouring edges share a corner; they must not fold back over each other.
    const Point c = loop[(i + 2) % n];
    if (Cross(b, a, c) == 0 && static_cast<int64_t>(a.x - b.x) * (c.x - b.x) +
                                       static_cast<int64_t>(a.y - b.y) * (c.y - b.y) >
                                   0) {
      return false;
    }
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours across the closing corner
      if (SegmentsMeet(a, b, loop[j], loop[(j + 1) % n])) return false;
    }
  }
  return true;
}

//-----------------------------------------------------------------------------
// [SECTION] Simplification
//-----------------------------------------------------------------------------

namespace {

double SquaredDistanceToSegment(Point p, Point a, Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double px = p.x - a.x, py = p.y - a.y;
  const double length2 = dx * dx + dy * dy;
  double t = length2 > 0.0 ? (px * dx + py * dy) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = px - t * dx, ey = py - t * dy;
  return ex * ex + ey * ey;
}

}  // namespace

std::vector<Point> SimplifyOpen(std::span<const Point> chain, float tolerance) {
  const size_t n = chain.size();
  if (n <= 2) return {chain.begin(), chain.end()};
  const double limit = static_cast<double>(tolerance) * tolerance;
  std::vector<uint8_t> keep(n, 0);
  keep[0] = keep[n - 1] = 1;
  std::vector<std::pair<size_t, size_t>> spans = {{0, n - 1}};
  while (!spans.empty()) {
    const auto [a, b] = spans.back();
    spans.pop_back();
    if (b - a < 2) continue;
    size_t worst = a;
    double worst_d = -1.0;
    for (size_t i = a + 1; i < b; ++i) {
      const double d = SquaredDistanceToSegment(chain[i], chain[a], chain[b]);
      if (d > worst_d) {
        worst_d = d;
        worst = i;
      }
    }
    if (worst_d > limit) {
      keep[worst] = 1;
      spans.push_back({worst, b});
      spans.push_back({a, worst});
    }
  }
  std::vector<Point> out;
  for (size_t i = 0; i < n; ++i) {
    if (keep[i]) out.push_back(chain[i]);
  }
  return out;
}

Loop SimplifyLoop(const Loop& loop, float tolerance, std::span<const uint8_t> pinned) {
  const size_t n = loop.size();
  if (n < 4) return loop;
  std::vector<size_t> anchors;
  for (size_t i = 0; i < pinned.size() && i < n; ++i) {
    if (pinned[i]) anchors.push_back(i);
  }
  if (anchors.size() < 2) {
    const size_t from = anchors.empty() ? 0 : anchors[0];
    size_t far = from;
    int64_t far_d = -1;
    for (size_t i = 0; i < n; ++i) {
      const int64_t dx = loop[i].x - loop[from].x, dy = loop[i].y - loop[from].y;
      if (dx * dx + dy * dy > far_d) {
        far_d = dx * dx + dy * dy;
        far = i;
      }
    }
    anchors = {std::min(from, far), std::max(from, far)};
  }
  Loop out;
  std::vector<Point> chain;
  for (size_t k = 0; k < anchors.size(); ++k) {
    const size_t a = anchors[k], b = anchors[(k + 1) % anchors.size()];
    chain.clear();
    for (size_t i = a;; i = (i + 1) % n) {
      chain.push_back(loop[i]);
      if (i == b && chain.size() > 1) break;
    }
    const auto simple = SimplifyOpen(chain, tolerance);
    out.insert(out.end(), simple.begin(), simple.end() - 1);
  }
  return out;
}

//-----------------------------------------------------------------------------
// [SECTION] Convex polygons
//-----------------------------------------------------------------------------

bool IsValidPolygon(const ConvexPolygon& polygon) {
  const int n = polygon.count;
  if (n < 3 || n > kMaxPolygonVertices) return false;
  for (int i = 0; i < n; ++i) {
    if (Cross(polygon.v[i], polygon.v[(i + 1) % n], polygon.v[(i + 2) % n]) <= 0) return false;
  }
  // Left turns all round could still wind twice (a star); a simple one winds once.
  return IsSimple(polygon.Vertices());
}

std::vector<std::array<int, 3>> Triangulate(const Loop& loop) {
  const int n = static_cast<int>(loop.size());
  if (n < 3 || TwiceArea(loop) <= 0 || !IsSimple(loop)) return {};
  std::vector<int> prev(n), next(n);
  std::vector<uint8_t> alive(n, 1);
  for (int i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  int remaining = n;
  auto unlink = [&](int i) {
    alive[i] = 0;
    next[prev[i]] = next[i];
    prev[next[i]] = prev[i];
    --remaining;
  };
  // A corner that lies on the line between its neighbours needs no triangle: drop it, and look
  // again at the neighbours, which may now lie on a line.
  std::vector<int> todo;
  auto drop_flat = [&](int i) {
    todo.assign(1, i);
    while (!todo.empty() && remaining > 3) {
      const int j = todo.back();
      todo.pop_back();
      if (!alive[j] || Cross(loop[prev[j]], loop[j], loop[next[j]]) != 0) continue;
      unlink(j);
      todo.push_back(prev[j]);
      todo.push_back(next[j]);
    }
  };
  for (int i = 0; i < n; ++i) drop_flat(i);

  // An ear: a left turn whose triangle holds no other corner, not even on its edges (then the
  // cut from prev to next would pass through that corner).
  auto is_ear = [&](int i) {
    const int a = prev[i], c = next[i];
    const Point pa = loop[a], pi = loop[i], pc = loop[c];
    if (Cross(pa, pi, pc) <= 0) return false;
    const int x0 = std::min({pa.x, pi.x, pc.x}), x1 = std::max({pa.x, pi.x, pc.x});
    const int y0 = std::min({pa.y, pi.y, pc.y}), y1 = std::max({pa.y, pi.y, pc.y});
    for (int j = next[c]; j != a; j = next[j]) {
      const Point p = loop[j];
      if (p.x < x0 || p.x > x1 || p.y < y0 || p.y > y1) continue;
      if (Cross(pa, pi, p) >= 0 && Cross(pi, pc, p) >= 0 && Cross(pc, pa, p) >= 0) return false;
    }
    return true;
  };

  std::vector<std::array<int, 3>> triangles;
  int i = 0;
  while (!alive[i]) ++i;
  int tried = 0;
  while (remaining > 3) {
    if (is_ear(i)) {
      const int a = prev[i], c = next[i];
      triangles.push_back({a, i, c});
      unlink(i);
      drop_flat(a);
      drop_flat(c);
      i = alive[c] ? c : next[a];
      tried = 0;
    } else {
      i = next[i];
      if (++tried > remaining) return {};  // no ear: the loop was not simple after all
    }
  }
  const int a = prev[i], c = next[i];
  if (Cross(loop[a], loop[i], loop[c]) > 0) triangles.push_back({a, i, c});
  return triangles;
}

std::vector<ConvexPolygon> MergeConvex(const Loop& loop,
                                       std::span<const std::array<int, 3>> triangles,
                                       int max_vertices) {
  max_vertices = std::clamp(max_vertices, 3, kMaxPolygonVertices);
  std::vector<std::vector<int>> rings;
  std::unordered_map<uint64_t, int> owner;  // directed edge (a, b) -> ring holding it
  for (const auto& t : triangles) {
    const int id = static_cast<int>(rings.size());
    rings.push_back({t[0], t[1], t[2]});
    for (int k = 0; k < 3; ++k) owner[EdgeKey(t[k], t[(k + 1) % 3])] = id;
  }
  std::vector<uint8_t> dead(rings.size(), 0);
  auto turn = [&](const std::vector<int>& r, size_t k) {
    const size_t m = r.size();
    return Cross(loop[r[(k + m - 1) % m]], loop[r[k]], loop[r[(k + 1) % m]]);
  };
  // Merged rings keep their straight-through corners: they are the ends of other rings' edges,
  // and the edge map needs them. They are dropped at the end and do not count to the limit.
  auto corners = [&](const std::vector<int>& r) {
    int count = 0;
    for (size_t k = 0; k < r.size(); ++k) count += turn(r, k) > 0;
    return count;
  };

  std::vector<int> merged;
  bool changed = true;
  while (changed) {
    changed = false;
    for (size_t p = 0; p < rings.size(); ++p) {
      if (dead[p]) continue;
      for (size_t k = 0; k < rings[p].size(); ++k) {
        const auto& rp = rings[p];
        const int a = rp[k], b = rp[(k + 1) % rp.size()];
        const auto across = owner.find(EdgeKey(b, a));
        if (across == owner.end()) continue;  // the loop's own edge
        const auto q = static_cast<size_t>(across->second);
        if (q == p || dead[q]) continue;
        const auto& rq = rings[q];
        const size_t mq = rq.size();
        size_t j = 0;
        while (!(rq[j] == b && rq[(j + 1) % mq] == a)) ++j;
        // p from b round to a, then q's corners from after a round to before b.
        merged.clear();
        for (size_t s = 1; s <= rp.size(); ++s) merged.push_back(rp[(k + s) % rp.size()]);
        for (size_t s = 2; s < mq; ++s) merged.push_back(rq[(j + s) % mq]);
        std::vector<int> sorted = merged;
        std::sort(sorted.begin(), sorted.end());
        if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) continue;
        // Only the two ends of the shared edge change their turn.
        const size_t at_a = rp.size() - 1, at_b = 0;
        if (turn(merged, at_a) < 0 || turn(merged, at_b) < 0) continue;
        if (corners(merged) > max_vertices) continue;
        owner.erase(EdgeKey(a, b));
        owner.erase(EdgeKey(b, a));
        for (size_t s = 0; s < merged.size(); ++s) {
          owner[EdgeKey(merged[s], merged[(s + 1) % merged.size()])] = static_cast<int>(p);
        }
        rings[p] = merged;
        rings[q].clear();
        dead[q] = 1;
        changed = true;
        k = static_cast<size_t>(-1);  // the ring changed: look at its edges again
      }
    }
  }

  std::vector<ConvexPolygon> out;
  for (size_t p = 0; p < rings.size(); ++p) {
    if (dead[p]) continue;
    ConvexPolygon polygon;
    for (size_t k = 0; k < rings[p].size(); ++k) {
      if (turn(rings[p], k) > 0)
        polygon.v[static_cast<size_t>(polygon.count++)] = loop[rings[p][k]];
    }
    out.push_back(polygon);
  }
  return out;
}

//-----------------------------------------------------------------------------
// [SECTION] Pieces
//-----------------------------------------------------------------------------

namespace {

/// The loop simplified as far as it stays simple and within a quarter of its area, trying
/// `tolerance`, half and a quarter of it, and none.
Loop SimplifyChecked(const Loop& loop, float tolerance, std::span<const uint8_t> pinned) {
  const int64_t area = TwiceArea(loop);
  for (int attempt = 0; attempt < 3; ++attempt) {
    const float t = tolerance / static_cast<float>(1 << attempt);
    if (t <= 0.0f) break;
    Loop s = RemoveCollinear(SimplifyLoop(loop, t, pinned));
    const int64_t a = TwiceArea(s);
    if (s.size() >= 3 && Sign(a) == Sign(area) && 4 * std::abs(a - area) <= std::abs(area) &&
        IsSimple(s)) {
      return s;
    }
  }
  return RemoveCollinear(loop);
}

/// A hole-free loop of positive area as convex polygons, appended to out; false if it could
/// not be cut up (then nothing is appended).
bool LoopToConvex(const Loop& loop, std::span<const uint8_t> pinned, const ShapeOptions& options,
                  std::vector<ConvexPolygon>& out) {
  const Loop s = SimplifyChecked(loop, options.tolerance, pinned);
  if (TwiceArea(s) <= 0) return false;
  const auto triangles = Triangulate(s);
  if (triangles.empty()) return false;
  const auto polygons = MergeConvex(s, triangles, options.max_vertices);
  for (const auto& p : polygons) {
    if (!IsValidPolygon(p)) return false;
  }
  out.insert(out.end(), polygons.begin(), polygons.end());
  return true;
}

/// The last resort, exact and always valid: runs of cells in each row, stacked while the rows
/// below have the same run.
void Rectangles(const Mask& mask, std::vector<ConvexPolygon>& out) {
  struct Open {
    int x0, x1, y0;
  };
  std::vector<Open> open, still;
  auto close = [&](const Open& r, int y_end) {
    ConvexPolygon p;
    p.count = 4;
    p.v[0] = {r.x0, r.y0};
    p.v[1] = {r.x1, r.y0};
    p.v[2] = {r.x1, y_end};
    p.v[3] = {r.x0, y_end};
    out.push_back(p);
  };
  for (int y = 0; y <= mask.height; ++y) {
    still.clear();
    std::vector<Open> runs;
    for (int x = 0; y < mask.height && x < mask.width;) {
      if (!(mask.At(x, y) & kRigid)) {
        ++x;
        continue;
      }
      int e = x;
      while (e < mask.width && (mask.At(e, y) & kRigid)) ++e;
      runs.push_back({x, e, y});
      x = e;
    }
    for (const Open& r : open) {
      const auto same = std::find_if(runs.begin(), runs.end(),
                                     [&](const Open& u) { return u.x0 == r.x0 && u.x1 == r.x1; });
      if (same != runs.end()) {
        still.push_back(r);
        runs.erase(same);
      } else {
        close(r, y);
      }
    }
    still.insert(still.end(), runs.begin(), runs.end());
    open.swap(still);
  }
}

}  // namespace

std::vector<ConvexPolygon> Decompose(const MaskView& piece, const ShapeOptions& options) {
  struct Part {
    Mask mask;
    std::vector<int> cuts;  // grid lines x = c the part was cut along: their corners stay
  };
  std::vector<Part> work(1);
  work[0].mask = Mask(piece.width, piece.height);
  for (int y = 0; y < piece.height; ++y) {
    for (int x = 0; x < piece.width; ++x) work[0].mask.At(x, y) = piece.At(x, y) & kRigid;
  }
  std::vector<ConvexPolygon> out;
  while (!work.empty()) {
    Part part = std::move(work.back());
    work.pop_back();
    if (static_cast<int>(part.cuts.size()) > piece.width) {  // cannot happen: each cut opens a hole
      Rectangles(part.mask, out);
      continue;
    }
    std::vector<Loop> loops;
    for (const Loop& traced : TraceLoops(part.mask.View(), kRigid, Connectivity::kFour)) {
      for (Loop& l : SplitPinches(traced)) loops.push_back(std::move(l));
    }
    const auto hole =
        std::find_if(loops.begin(), loops.end(), [](const Loop& l) { return TwiceArea(l) < 0; });
    if (hole != loops.end()) {
      // The grid line along the hole's left side opens it on both sides of the cut.
      int c = hole->front().x;
      for (Point p : *hole) c = std::min(c, p.x);
      Part left{part.mask, part.cuts}, right{std::move(part.mask), std::move(part.cuts)};
      for (int y = 0; y < left.mask.height; ++y) {
        for (int x = 0; x < left.mask.width; ++x) (x < c ? right.mask : left.mask).At(x, y) = 0;
      }
      left.cuts.push_back(c);
      right.cuts.push_back(c);
      work.push_back(std::move(right));
      work.push_back(std::move(left));
      continue;
    }
    std::vector<ConvexPolygon> polygons;
    std::vector<uint8_t> pinned;
    bool ok = true;
    for (const Loop& l : loops) {
      pinned.assign(l.size(), 0);
      for (size_t i = 0; i < l.size(); ++i) {
        pinned[i] = std::find(part.cuts.begin(), part.cuts.end(), l[i].x) != part.cuts.end();
      }
      if (!LoopToConvex(l, pinned, options, polygons)) {
        ok = false;
        break;
      }
    }
    if (!ok) {
      polygons.clear();
      Rectangles(part.mask, polygons);
    }
    out.insert(out.end(), polygons.begin(), polygons.end());
  }
  return out;
}

//-----------------------------------------------------------------------------
// [SECTION] Static chains
//-----------------------------------------------------------------------------

namespace {

/// A maximal run of outline edges owned by one chunk.
struct Run {
  std::vector<Point> points;  // open: both ends and the corners between; closed: the corners
  bool closed = false;
  Edge first, last;
};

class ChunkGrid {
 public:
  explicit ChunkGrid(int size) : size_(size) {}
  std::pair<int, int> Of(Point cell) const { return {cell.x / size_, cell.y / size_}; }

 private:
  int size_;
};

/// The lattice point nearest `from` on the way to `to`: Box2D reads only the direction of a
/// ghost vertex, and a neighbour's chain that changes further along leaves it as it was.
Point Toward(Point from, Point to) {
  int dx = to.x - from.x, dy = to.y - from.y;
  const int g = std::gcd(std::abs(dx), std::abs(dy));
  if (g > 1) {
    dx /= g;
    dy /= g;
  }
  return {from.x + dx, from.y + dy};
}

template <typename Visit>
Run TraceRun(const Outline& outline, const ChunkGrid& chunks, Edge e, Visit visit) {
  const auto home = chunks.Of(outline.Owner(e));
  auto at_home = [&](Edge x) { return x.d >= 0 && chunks.Of(outline.Owner(x)) == home; };
  Run run;
  Edge s = e;
  for (;;) {
    const Edge p = outline.Prev(s);
    if (!at_home(p)) break;
    if (p == e) {
      run.closed = true;
      s = e;
      break;
    }
    s = p;
  }
  run.first = s;
  if (run.closed) {
    run.points = WalkLoop(outline, s, visit);
    run.last = outline.Prev(s);
    return run;
  }
  run.points.push_back(s.Start());
  for (Edge x = s;;) {
    visit(x);
    const Edge n = outline.Next(x);
    if (!at_home(n)) {
      run.points.push_back(x.End());
      run.last = x;
      break;
    }
    if (n.d != x.d) run.points.push_back(x.End());
    x = n;
  }
  return run;
}

}  // namespace

std::vector<Chain> ChunkChains(const MaskView& mask, uint8_t bits, int cx, int cy, int chunk_size,
                               float tolerance, RunCache* cache) {
  const Outline outline(mask, bits, Connectivity::kEight);
  RunCache own;
  RunCache& runs = cache != nullptr ? *cache : own;
  auto id = [](Edge e) {
    return uint64_t{static_cast<uint32_t>(e.x)} << 32 | uint64_t{static_cast<uint32_t>(e.y)} << 2 |
           static_cast<uint64_t>(e.d);
  };
  // An open run's simplified points, by their index in `runs`.
  auto simplified = [&](const Run& run) {
    if (const auto it = runs.by_first.find(id(run.first)); it != runs.by_first.end())
      return it->second;
    const auto k = static_cast<uint32_t>(runs.runs.size());
    runs.runs.push_back(SimplifyOpen(run.points, tolerance));
    runs.by_first.emplace(id(run.first), k);
    runs.by_last.emplace(id(run.last), k);
    return k;
  };
  const ChunkGrid chunks(chunk_size);
  const int x0 = cx * chunk_size, y0 = cy * chunk_size;
  const int x1 = std::min(x0 + chunk_size, mask.width), y1 = std::min(y0 + chunk_size, mask.height);
  std::vector<Chain> out;
  if (x0 >= x1 || y0 >= y1) return out;
  // The chunk's edges have their corners in [x0, x1] x [y0, y1].
  const int row = x1 - x0 + 1;
  std::vector<uint8_t> passed(static_cast<size_t>(row) * (y1 - y0 + 1), 0);
  auto mark = [&](Edge e) { passed[static_cast<size_t>(e.y - y0) * row + (e.x - x0)] |= 1 << e.d; };
  auto no_visit = [](Edge) {};
  // The chunk's cells and a ring round them, a bit each (filled or not), read once: an edge
  // starts at a corner only where the four cells round it differ, and most corners of a chunk
  // lie in open air or inside solid ground, so the scan below finds the others a word at a time.
  const int fw = x1 - x0 + 2, fh = y1 - y0 + 2;  // cells x0-1 .. x1 (bit j: x0-1+j), y0-1 .. y1
  const int nw = (fw + 63) / 64;
  std::vector<uint64_t> filled(static_cast<size_t>(nw) * fh, 0);
  for (int y = std::max(y0 - 1, 0); y <= std::min(y1, mask.height - 1); ++y) {
    uint64_t* to = &filled[static_cast<size_t>(y - y0 + 1) * nw];
    const uint8_t* from = mask.flags + static_cast<ptrdiff_t>(y) * mask.stride;
    auto set = [&](int j, uint64_t b) {  // bits j, j+1, ... from b's bits 0, 1, ...
      to[j >> 6] |= b << (j & 63);
      if ((j & 63) != 0 && (j >> 6) + 1 < nw) to[(j >> 6) + 1] |= b >> (64 - (j & 63));
    };
    int x = std::max(x0 - 1, 0);
    const int last = std::min(x1, mask.width - 1);
    for (; x + 7 <= last; x += 8) {
      uint64_t v = 0;
      std::memcpy(&v, from + x, sizeof v);
      v &= uint64_t{bits} * 0x0101010101010101ULL;
      // Each byte's bits or'ed into its lowest, then the eight lowest gathered into one byte:
      // no carry reaches the top byte, where the product holds byte k's bit at bit 56 + k.
      v |= v >> 4, v |= v >> 2, v |= v >> 1;
      set(x - x0 + 1, ((v & 0x0101010101010101ULL) * 0x0102040810204080ULL) >> 56);
    }
    for (; x <= last; ++x)
      if ((from[x] & bits) != 0) set(x - x0 + 1, 1);
  }
  // Corner i (x = x0 + i) lies between bits i and i + 1 of the rows above and below it.
  const uint64_t last_bits =
      (fw - 1) % 64 == 0 ? ~uint64_t{0} : (uint64_t{1} << ((fw - 1) % 64)) - 1;
  const int corner_words = (fw - 1 + 63) / 64;
  for (int y = y0; y <= y1; ++y) {
    const uint64_t* above = &filled[static_cast<size_t>(y - y0) * nw];  // cells of row y - 1
    const uint64_t* below = above + nw;                                 // ... of row y
    for (int k = 0; k < corner_words; ++k) {
      auto next = [&](const uint64_t* r) { return k + 1 < nw ? r[k + 1] << 63 : uint64_t{0}; };
      const uint64_t a = above[k], a1 = (a >> 1) | next(above);
      const uint64_t b = below[k], b1 = (b >> 1) | next(below);
      uint64_t differ = (a ^ b) | (a1 ^ b1) | (a ^ a1);
      if (k == corner_words - 1) differ &= last_bits;
      for (; differ != 0; differ &= differ - 1) {
        const int x = x0 + k * 64 + std::countr_zero(differ);
        for (int d = 0; d < 4; ++d) {
          const Edge e{x, y, d};
          if ((passed[static_cast<size_t>(y - y0) * row + (x - x0)] >> d) & 1) continue;
          if (!outline.Exists(e)) continue;
          const Point owner = outline.Owner(e);
          if (owner.x < x0 || owner.x >= x1 || owner.y < y0 || owner.y >= y1) continue;
          const Run run = TraceRun(outline, chunks, e, mark);
          Chain chain;
          chain.closed = run.closed;
          if (run.closed) {
            chain.points = SimplifyChecked(run.points, tolerance, {});
          } else {
            // The neighbours' runs, simplified as their own chunks simplify them, give the ghost
            // vertices: the same points their chains have next to this chain's ends.
            chain.points = runs.runs[simplified(run)];
            chain.prev = chain.points.front();
            chain.next = chain.points.back();
            // The run before ends at p, the one after starts at n.
            auto beside = [&](Edge e, const std::unordered_map<uint64_t, uint32_t>& by) {
              const auto it = by.find(id(e));
              return it != by.end() ? it->second
                                    : simplified(TraceRun(outline, chunks, e, no_visit));
            };
            if (const Edge p = outline.Prev(run.first); p.d >= 0) {
              const std::vector<Point>& b = runs.runs[beside(p, runs.by_last)];
              if (b.size() >= 2) chain.prev = Toward(chain.points.front(), b[b.size() - 2]);
            }
            if (const Edge n = outline.Next(run.last); n.d >= 0) {
              const std::vector<Point>& a = runs.runs[beside(n, runs.by_first)];
              if (a.size() >= 2) chain.next = Toward(chain.points.back(), a[1]);
            }
          }
          out.push_back(std::move(chain));
        }
      }
    }
  }
  return out;
}

namespace {

/// CutChains's cut points: a fixed eighth of the lattice, scattered.
bool IsCut(Point p) {
  uint32_t h = static_cast<uint32_t>(p.x) * 0x9E3779B1u ^ static_cast<uint32_t>(p.y) * 0x85EBCA77u;
  h ^= h >> 15;
  return (h & 7u) == 0;
}

}  // namespace

std::vector<Chain> CutChains(std::vector<Chain> chains, int most) {
  std::vector<Chain> out;
  for (Chain& c : chains) {
    const std::vector<Point>& p = c.points;
    const size_t n = p.size();
    if (n < 2) {  // nothing to cut (and no vertex to go round a loop by)
      out.push_back(std::move(c));
      continue;
    }
    // The vertices (by index, in order) where pieces meet, and the first one again at the end.
    std::vector<size_t> cuts;
    for (size_t i = c.closed ? 0 : 1; i + (c.closed ? 0 : 1) < n; ++i)
      if (IsCut(p[i])) cuts.push_back(i);
    if (c.closed) {
      if (cuts.size() < 2) {
        out.push_back(std::move(c));
        continue;
      }
      cuts.push_back(cuts.front() + n);
    } else {
      cuts.insert(cuts.begin(), 0);
      cuts.push_back(n - 1);
    }
    auto at = [&](size_t i) { return p[i % n]; };
    for (size_t k = 0; k + 1 < cuts.size(); ++k) {
      // From one cut to the next, in pieces of `most` edges or fewer.
      for (size_t a = cuts[k]; a < cuts[k + 1];) {
        const size_t b = std::min(a + static_cast<size_t>(most), cuts[k + 1]);
        Chain piece;
        for (size_t i = a; i <= b; ++i) piece.points.push_back(at(i));
        const bool first = !c.closed && a == 0, last = !c.closed && b == n - 1;
        piece.prev = first ? c.prev : at(a + n - 1);
        piece.next = last ? c.next : at(b + 1);
        out.push_back(std::move(piece));
        a = b;
      }
    }
  }
  return out;
}

}  // namespace sandfall::bodies
