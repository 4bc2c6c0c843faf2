// Placement: a one-to-one matching of body cells to grid cells: nearest pairs first, then chains
// of shifts by a cell that fill what is left, inside the body's turned outline before outside.
#include "bodies/placement.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "bodies/trig.h"

namespace sandfall::bodies {

namespace {

void Turn(Point local, const Pose& pose, float c, float s, float& x, float& y) {
  const float lx = static_cast<float>(local.x) + 0.5f, ly = static_cast<float>(local.y) + 0.5f;
  x = pose.x + (c * lx - s * ly);
  y = pose.y + (s * lx + c * ly);
}

}  // namespace

void CellCentre(Point local, const Pose& pose, float& x, float& y) {
  Turn(local, pose, trig::Cos(pose.angle), trig::Sin(pose.angle), x, y);
}

namespace {

/// What a grid cell outside the body's turned outline costs on top of the squared distance:
/// a cell goes there only when nothing inside within its reach is free.
constexpr float kOutsideCost = 1.0f;

/// A squared distance, cells^2, within which a cell alone in wanting a grid cell takes it.
constexpr float kSure = 0.25f;

/// A cell's 3x3 choices, numbered row by row from the top left: where each is from the grid
/// cell its centre lands in (its home, the middle one).
constexpr std::array<int32_t, 9> kDx{-1, 0, 1, -1, 0, 1, -1, 0, 1};
constexpr std::array<int32_t, 9> kDy{-1, -1, -1, 0, 0, 0, 1, 1, 1};
constexpr uint8_t kHome = 4;

/// floor(x) for the coordinates of a world (far inside int's range): std::floor is a call into
/// libm on the baseline x86-64 the build targets, and placement takes a few per cell.
int32_t Floor(float x) {
  const auto i = static_cast<int32_t>(x);
  return i - (static_cast<float>(i) > x ? 1 : 0);
}

/// A non-negative float's bits, which sort as the numbers do.
uint32_t Bits(float x) {
  uint32_t u = 0;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

/// The matching, kept from one body to the next (one a thread, in PlaceCells) so that its
/// buffers, a score of them, are allocated once rather than for every body every step.
///
/// Its shortcuts skip only work whose outcome is known beforehand: the same cells either way
/// (PlaceCellsInFull does without them, and the tests compare the two).
class Placer {
 public:
  /// Where `local` lands at `pose`, into `out`. `pad`: the grid cells kept around where the
  /// cells land, for the last resort; false if it found no room within them.
  bool Place(std::span<const Point> local, const Pose& pose, int pad, bool shortcuts,
             std::vector<Point>& out) {
    Start(local, pose, pad, shortcuts, out);
    for (size_t k = 0; k < n_; ++k) FirstChoice(k);
    Greedy();
    for (size_t u = 0; u < n_; ++u) {
      if (!placed_[u] && !Push(u, true)) Push(u, false);
    }
    FillHoles();
    const bool placed = LastResort();
    out_ = nullptr;
    return placed;
  }

 private:
  // The box of grid cells around where the cells land, and the outline in it.

  void Start(std::span<const Point> local, const Pose& pose, int pad, bool shortcuts,
             std::vector<Point>& out) {
    n_ = local.size();
    pad_ = pad;
    shortcuts_ = shortcuts;
    centre_x_.resize(n_);
    centre_y_.resize(n_);
    home_.resize(n_);
    const float c = trig::Cos(pose.angle), s = trig::Sin(pose.angle);
    int gx0 = INT32_MAX, gy0 = INT32_MAX, gx1 = INT32_MIN, gy1 = INT32_MIN;
    int lx0 = INT32_MAX, ly0 = INT32_MAX, lx1 = INT32_MIN, ly1 = INT32_MIN;
    for (size_t k = 0; k < n_; ++k) {
      float& x = centre_x_[k];
      float& y = centre_y_[k];
      Turn(local[k], pose, c, s, x, y);
      const Point g{Floor(x), Floor(y)};
      home_[k] = g;
      gx0 = std::min(gx0, g.x), gx1 = std::max(gx1, g.x);
      gy0 = std::min(gy0, g.y), gy1 = std::max(gy1, g.y);
      lx0 = std::min(lx0, local[k].x), lx1 = std::max(lx1, local[k].x);
      ly0 = std::min(ly0, local[k].y), ly1 = std::max(ly1, local[k].y);
    }
    x0_ = gx0 - pad_;
    y0_ = gy0 - pad_;
    w_ = gx1 - gx0 + 1 + 2 * pad_;
    h_ = gy1 - gy0 + 1 + 2 * pad_;
    for (size_t m = 0; m < 9; ++m) around_[m] = kDy[m] * static_cast<std::ptrdiff_t>(w_) + kDx[m];
    const size_t cells = static_cast<size_t>(w_) * h_;
    home_at_.resize(n_);
    for (size_t k = 0; k < n_; ++k) home_at_[k] = static_cast<uint32_t>(At(home_[k]));
    owner_.assign(cells, -1);
    stamp_ = 0;
    seen_grid_.assign(cells, 0);
    seen_cell_.assign(n_, 0);
    from_.resize(n_);
    out.resize(n_);
    out_ = out.data();
    at_.resize(n_);
    placed_.assign(n_, 0);
    first_.resize(n_);
    best_cost_.resize(n_);
    choices_.resize(n_);
    sorted_.assign(n_, 0);
    arrivals_listed_ = false;
    MarkInside(local, pose, c, s, {gx0, gy0, gx1, gy1}, {lx0, ly0, lx1, ly1});
  }

  struct Bounds {
    int x0, y0, x1, y1;
  };

  size_t At(Point g) const { return static_cast<size_t>(g.y - y0_) * w_ + (g.x - x0_); }
  Point Choice(size_t k, uint8_t m) const { return {home_[k].x + kDx[m], home_[k].y + kDy[m]}; }
  size_t ChoiceAt(size_t k, uint8_t m) const {
    return static_cast<size_t>(static_cast<std::ptrdiff_t>(home_at_[k]) + around_[m]);
  }
  bool Inside(size_t gi) const { return depth_[gi] != 0; }
  void Take(size_t k, size_t gi, Point g) {
    owner_[gi] = static_cast<int32_t>(k);
    at_[k] = static_cast<uint32_t>(gi);
    out_[k] = g;
  }

  /// Inside the turned outline: grid cells whose centre falls in one of the body's cells,
  /// listed row by row. `homes`: the bounds of the grid cells the centres land in; `cells`: of
  /// the body's own cells.
  void MarkInside(std::span<const Point> local, const Pose& pose, float c, float s, Bounds homes,
                  Bounds cells) {
    const int lw = cells.x1 - cells.x0 + 1, lh = cells.y1 - cells.y0 + 1;
    body_.assign(static_cast<size_t>(lw) * lh, 0);
    for (Point p : local) body_[static_cast<size_t>(p.y - cells.y0) * lw + (p.x - cells.x0)] = 1;
    depth_.assign(owner_.size(), 0);
    inside_list_.clear();
    // The products of the turn for each column and row, once: -s * dx is -(s * dx) to the bit,
    // so each grid cell's turned centre is the same float as when worked out in full.
    const int cols = homes.x1 - homes.x0 + 3;
    column_c_.resize(static_cast<size_t>(cols));
    column_s_.resize(static_cast<size_t>(cols));
    for (int i = 0; i < cols; ++i) {
      const float dx = static_cast<float>(homes.x0 - 1 + i) + 0.5f - pose.x;
      column_c_[static_cast<size_t>(i)] = c * dx;
      column_s_[static_cast<size_t>(i)] = s * dx;
    }
    const auto fx0 = static_cast<float>(cells.x0), fx1 = static_cast<float>(cells.x1 + 1);
    const auto fy0 = static_cast<float>(cells.y0), fy1 = static_cast<float>(cells.y1 + 1);
    // Where a row's first column's centre is from the origin, across, in exact arithmetic.
    const double across = static_cast<double>(homes.x0 - 1) + 0.5 - static_cast<double>(pose.x);
    for (int gy = homes.y0 - 1; gy <= homes.y1 + 1; ++gy) {
      const float dy = static_cast<float>(gy) + 0.5f - pose.y;
      const float sdy = s * dy, cdy = c * dy;
      const size_t row = At({homes.x0 - 1, gy});
      int first = 0, last = cols - 1;
      if (shortcuts_) {
        // Only the columns whose centres turn to within the body's bounding box, as exact
        // arithmetic finds them, widened by far more than the floats' rounding (they differ by
        // a few of the last bits of coordinates of a few hundred cells): no other is inside.
        Columns(c, sdy, cells.x0, cells.x1 + 1, across, first, last);
        Columns(-s, cdy, cells.y0, cells.y1 + 1, across, first, last);
      }
      for (int i = first; i <= last; ++i) {
        const float u = column_c_[static_cast<size_t>(i)] + sdy;
        const float v = -column_s_[static_cast<size_t>(i)] + cdy;
        // Compared as floats first: floor(u) >= x0 exactly when u >= x0, and so on.
        if (!(u >= fx0 && u < fx1 && v >= fy0 && v < fy1)) continue;
        // Truncation floors what is not negative, as the body's own cells nearly always are.
        const int lx = cells.x0 >= 0 ? static_cast<int>(u) : Floor(u);
        const int ly = cells.y0 >= 0 ? static_cast<int>(v) : Floor(v);
        if (body_[static_cast<size_t>(ly - cells.y0) * lw + (lx - cells.x0)]) {
          depth_[row + static_cast<size_t>(i)] = 1;
          inside_list_.push_back(static_cast<uint32_t>(row + static_cast<size_t>(i)));
        }
      }
    }
  }

  /// Narrows [first, last] to the columns i where offset + slope * (across + i), a turned
  /// coordinate along a row, can fall in [lo, hi), with a margin; unchanged where the slope is
  /// too shallow to tell.
  static void Columns(float slope, float offset, int lo, int hi, double across, int& first,
                      int& last) {
    constexpr double kMargin = 1.0 / 64;
    if (std::abs(slope) < 1e-3f) return;
    double a = (static_cast<double>(lo) - kMargin - offset) / slope - across;
    double b = (static_cast<double>(hi) + kMargin - offset) / slope - across;
    if (a > b) std::swap(a, b);
    // Within int's range, and truncated towards zero: no further in than the whole columns
    // between a and b.
    a = std::clamp(a, -1.0, static_cast<double>(last) + 1.0);
    b = std::clamp(b, -1.0, static_cast<double>(last) + 1.0);
    first = std::max(first, static_cast<int>(a));
    last = std::min(last, static_cast<int>(b));
  }

  /// How deep each grid cell of the outline is: 1 on its rim (a side neighbour is outside), 2
  /// within; 0 outside it. Needed only once a hole is found. The box holds pad >= 2 cells
  /// around the outline, so a cell of it has all four side neighbours in the box.
  void MarkDepths() {
    for (const uint32_t gi : inside_list_) {
      if (depth_[gi - 1] && depth_[gi + 1] && depth_[gi - w_] && depth_[gi + w_]) depth_[gi] = 2;
    }
  }

  // What each choice costs.

  float Cost(size_t k, Point g) const {
    const float dx = static_cast<float>(g.x) + 0.5f - centre_x_[k];
    const float dy = static_cast<float>(g.y) + 0.5f - centre_y_[k];
    return dx * dx + dy * dy + (Inside(At(g)) ? 0.0f : kOutsideCost);
  }
  /// The squared distances along x to the three columns of a cell's choices, and along y to
  /// the three rows: each of the nine costs is a sum of one of each, as Cost rounds it. (The
  /// columns' centres are whole numbers and a half, exact as floats, so adding to one is as
  /// converting each.)
  void Squares(size_t k, float (&sx)[3], float (&sy)[3]) const {
    const float ax = static_cast<float>(home_[k].x), ay = static_cast<float>(home_[k].y);
    const float dx0 = ax - 0.5f - centre_x_[k], dx1 = ax + 0.5f - centre_x_[k],
                dx2 = ax + 1.5f - centre_x_[k];
    const float dy0 = ay - 0.5f - centre_y_[k], dy1 = ay + 0.5f - centre_y_[k],
                dy2 = ay + 1.5f - centre_y_[k];
    sx[0] = dx0 * dx0, sx[1] = dx1 * dx1, sx[2] = dx2 * dx2;
    sy[0] = dy0 * dy0, sy[1] = dy1 * dy1, sy[2] = dy2 * dy2;
  }
  /// All nine costs of a cell's choices, each the same float as Cost gives.
  void Costs(size_t k, float (&cost)[9]) const {
    float sx[3], sy[3];
    Squares(k, sx, sy);
    for (uint8_t m = 0; m < 9; ++m) {
      cost[m] = sx[m % 3] + sy[m / 3] + (Inside(ChoiceAt(k, m)) ? 0.0f : kOutsideCost);
    }
  }

  /// The nearest of a cell's 3x3 choices (the first in scan order of equals), as the first of
  /// its choices: all that a cell taking its place at once needs. The rest are sorted when a
  /// chain of shifts first looks at them.
  void FirstChoice(size_t k) {
    if (shortcuts_ && Inside(home_at_[k])) {
      // The home cell is no further than any other along either axis, and every choice but it
      // is at least as far as one of the four beside it: nearer than those four, the home is
      // the nearest of all (the rounded sums grow with their terms).
      float sx[3], sy[3];
      Squares(k, sx, sy);
      const float home = sx[1] + sy[1];
      if (home < sx[0] + sy[1] && home < sx[2] + sy[1] && home < sx[1] + sy[0] &&
          home < sx[1] + sy[2]) {
        first_[k] = kHome;
        best_cost_[k] = home;
        return;
      }
    }
    float cost[9];
    Costs(k, cost);
    uint8_t best = 0;
    for (uint8_t m = 1; m < 9; ++m) {
      if (cost[m] < cost[best]) best = m;
    }
    first_[k] = best;
    best_cost_[k] = cost[best];
  }

  /// All nine choices, nearest first.
  const std::array<uint8_t, 9>& Choices(size_t k) {
    if (!sorted_[k]) SortChoices(k), sorted_[k] = 1;
    return choices_[k];
  }

  void SortChoices(size_t k) {
    float cost[9];
    Costs(k, cost);
    // Sorted as words, cost then choice: ties keep the scan order.
    std::array<uint64_t, 9> key{};
    for (uint8_t m = 0; m < 9; ++m) key[m] = uint64_t{Bits(cost[m])} << 4 | m;
    for (size_t i = 1; i < 9; ++i) {
      const uint64_t x = key[i];
      size_t j = i;
      for (; j > 0 && key[j - 1] > x; --j) key[j] = key[j - 1];
      key[j] = x;
    }
    for (size_t i = 0; i < 9; ++i) choices_[k][i] = static_cast<uint8_t>(key[i] & 15u);
  }

  // Nearest pairs first.

  /// A cell alone in wanting its nearest grid cell, and within half a cell of its centre, takes
  /// it at once (what the nearest-first pass would nearly always give it, without sorting it);
  /// the rest go nearest pair first, over their 3x3 choices.
  void Greedy() {
    wanted_.assign(owner_.size(), 0);
    for (size_t k = 0; k < n_; ++k) {
      uint16_t& w = wanted_[ChoiceAt(k, first_[k])];
      if (w < UINT16_MAX) ++w;
    }
    size_t left = 0;
    for (size_t k = 0; k < n_; ++k) {
      const size_t gi = ChoiceAt(k, first_[k]);
      if (wanted_[gi] == 1 && best_cost_[k] < kSure) {
        Take(k, gi, Choice(k, first_[k]));
        placed_[k] = 1;
      } else {
        ++left;
      }
    }
    if (left == 0) return;
    if (shortcuts_) {
      Propose();
    } else {
      NearestPairsFirst(left);
    }
  }

  /// An offer of a grid cell to a cell in one word, cost (never negative), then cell, then
  /// choice: ordered as numbers, the same order as by each in turn, at a fraction of the cost of
  /// comparing them so.
  static uint64_t Offer(float cost, size_t k, uint8_t m) {
    return uint64_t{Bits(cost)} << 32 | uint64_t{k} << 4 | m;
  }

  /// Nearest pair first: every offer sorted, each taken if its cell and grid cell are both free.
  void NearestPairsFirst(size_t left) {
    offers_.clear();
    for (size_t k = 0; k < n_; ++k) {
      if (placed_[k]) continue;
      float cost[9];
      Costs(k, cost);
      for (uint8_t m = 0; m < 9; ++m) offers_.push_back(Offer(cost[m], k, m));
    }
    std::sort(offers_.begin(), offers_.end());
    for (const uint64_t o : offers_) {
      const auto cell = static_cast<size_t>((o >> 4) & 0xFFFFFFFu);
      if (placed_[cell]) continue;
      const auto m = static_cast<uint8_t>(o & 15u);
      const size_t gi = ChoiceAt(cell, m);
      if (owner_[gi] >= 0) continue;
      Take(cell, gi, Choice(cell, m));
      placed_[cell] = 1;
      if (--left == 0) break;
    }
  }

  /// The same cells as NearestPairsFirst, without sorting all the offers: each cell asks for its
  /// choices nearest first, and a grid cell keeps the best offer it has had, turning away the
  /// cell it held before, which asks on down its list (Gale and Shapley's deferred acceptance).
  /// Both sides ranking by the one order of offers, there is one stable matching, the one the
  /// nearest pair first builds: its first pair prefer each other to anything else, so are
  /// paired in any stable matching, and so on down.
  void Propose() {
    asks_.resize(n_);
    lowest_.resize(n_);
    held_.assign(n_, 0);
    // What each grid cell holds: read only where a cell that asked holds it.
    best_offer_.resize(owner_.size());
    for (size_t u = 0; u < n_; ++u) {
      if (placed_[u]) continue;
      lowest_[u] = 0;
      for (size_t k = u; k != SIZE_MAX;) k = Ask(k);
    }
    // A cell turned away by all nine is left to the chains of shifts.
    for (size_t k = 0; k < n_; ++k) placed_[k] |= held_[k];
  }

  /// k asks for its choices nearest first, from the one after the last it asked for, until one
  /// holds it; returns the cell that one turned away, if any, or SIZE_MAX. Its first ask is its
  /// nearest choice, known already; most cells ask once or twice, so the next are looked for
  /// among the nine rather than all nine sorted.
  size_t Ask(size_t k) {
    std::array<uint64_t, 9>& asks = asks_[k];
    for (;;) {
      // Each choice as one word, cost then choice, as they are ranked.
      uint64_t ask = UINT64_MAX;
      const uint64_t lowest = lowest_[k];
      if (lowest == 0) {
        ask = uint64_t{Bits(best_cost_[k])} << 4 | first_[k];
      } else {
        if (lowest == ((uint64_t{Bits(best_cost_[k])} << 4 | first_[k]) + 1)) {
          float cost[9];
          Costs(k, cost);
          for (uint8_t m = 0; m < 9; ++m) asks[m] = uint64_t{Bits(cost[m])} << 4 | m;
        }
        for (const uint64_t a : asks) {
          if (a >= lowest && a < ask) ask = a;
        }
        if (ask == UINT64_MAX) return SIZE_MAX;
      }
      lowest_[k] = ask + 1;
      const auto m = static_cast<uint8_t>(ask & 15u);
      const size_t gi = ChoiceAt(k, m);
      const int32_t holder = owner_[gi];
      // Taken at once by a cell alone in wanting it: never free.
      if (holder >= 0 && placed_[static_cast<size_t>(holder)]) continue;
      const uint64_t offer = (ask >> 4) << 32 | uint64_t{k} << 4 | m;
      if (holder >= 0 && best_offer_[gi] < offer) continue;
      Take(k, gi, Choice(k, m));
      best_offer_[gi] = offer;
      held_[k] = 1;
      if (holder < 0) return SIZE_MAX;
      held_[static_cast<size_t>(holder)] = 0;
      return static_cast<size_t>(holder);
    }
  }

  // Chains of shifts.

  /// Places u by the shortest chain of cells, each moving to another of its 3x3 choices
  /// (nearest first), that ends on a free grid cell (inside the outline only, if asked).
  bool Push(size_t u, bool inside_only) {
    ++stamp_;
    queue_.assign(1, static_cast<uint32_t>(u));
    seen_cell_[u] = stamp_;
    for (size_t head = 0; head < queue_.size(); ++head) {
      const uint32_t v = queue_[head];
      for (uint8_t m : Choices(v)) {
        const size_t gi = ChoiceAt(v, m);
        if (seen_grid_[gi] == stamp_) continue;
        seen_grid_[gi] = stamp_;
        const int32_t holder = owner_[gi];
        if (holder < 0) {
          if (inside_only && !Inside(gi)) continue;
          // v moves there, and each pusher into the cell the one it pushed left.
          size_t target = gi;
          Point g = Choice(v, m);
          for (uint32_t x = v;;) {
            const size_t vacated = at_[x];
            const Point left = out_[x];
            Take(x, target, g);
            if (x == u) break;
            target = vacated;
            g = left;
            x = from_[x];
          }
          placed_[u] = 1;
          return true;
        }
        if (seen_cell_[static_cast<size_t>(holder)] == stamp_) continue;
        seen_cell_[static_cast<size_t>(holder)] = stamp_;
        from_[static_cast<size_t>(holder)] = v;
        queue_.push_back(static_cast<uint32_t>(holder));
      }
    }
    return false;
  }

  /// Holes within the outline first, then on its rim: each filled by the shortest chain of cells
  /// that can each move into the place of the one before, ending at a cell less deep than the
  /// hole (which moves in). The outline has about as many grid cells as the body has cells, so
  /// what is left empty, or sits outside, does so at the rim.
  void FillHoles() {
    if (shortcuts_) {
      bool hole = false;
      for (const uint32_t gi : inside_list_) hole |= owner_[gi] < 0;
      if (!hole) return;
    }
    MarkDepths();
    size_t outside = 0;
    for (size_t k = 0; k < n_; ++k) outside += placed_[k] && !Inside(at_[k]);
    for (int depth = 2; depth >= 1; --depth) {
      // Row by row, as the outline was listed: the grid cells outside it are never holes.
      for (const uint32_t gi : inside_list_) {
        if (owner_[gi] >= 0 || depth_[gi] != depth) continue;
        // A hole on the rim can only be filled from outside.
        if (depth == 1 && outside == 0) return;
        const int from = FillFrom(gi, depth);
        if (from == 0) --outside;
      }
    }
  }

  /// The cells landing at each grid cell, in order, for the chains that fill a hole.
  void ListArrivals() {
    first_arrival_.assign(owner_.size(), -1);
    next_arrival_.resize(n_);
    for (size_t k = n_; k-- > 0;) {
      int32_t& first = first_arrival_[home_at_[k]];
      next_arrival_[k] = first;
      first = static_cast<int32_t>(k);
    }
    arrivals_listed_ = true;
  }

  /// Fills the hole at grid cell `hole`; returns the depth the chain's last cell came from, or
  /// -1 if no chain was found.
  int FillFrom(size_t hole, int depth) {
    if (!arrivals_listed_) ListArrivals();
    ++stamp_;
    // Each entry: a cell that can move into `targets_[entry]`.
    queue_.clear();
    targets_.clear();
    // The search goes breadth first, and the first cell it reaches that sits less deep than the
    // hole ends it: found as the cell joins the queue, it is the one the queue would come to.
    // A target is within a cell of a landing cell, and the box holds pad >= 2 cells around
    // those: the cells around a target are all in it.
    auto offer = [&](size_t target, int32_t parent) -> int32_t {
      for (const std::ptrdiff_t d : around_) {
        const auto g = static_cast<size_t>(static_cast<std::ptrdiff_t>(target) + d);
        for (int32_t k = first_arrival_[g]; k >= 0; k = next_arrival_[static_cast<size_t>(k)]) {
          const auto cell = static_cast<size_t>(k);
          if (!placed_[cell] || seen_cell_[cell] == stamp_) continue;
          seen_cell_[cell] = stamp_;
          queue_.push_back(static_cast<uint32_t>(cell));
          targets_.push_back({static_cast<uint32_t>(target), parent});
          if (shortcuts_ && depth_[at_[cell]] < depth) {
            return static_cast<int32_t>(queue_.size() - 1);
          }
        }
      }
      return -1;
    };
    int32_t found = offer(hole, -1);
    for (size_t head = 0; found < 0 && head < queue_.size(); ++head) {
      const uint32_t k = queue_[head];
      if (!shortcuts_ && depth_[at_[k]] < depth) {
        found = static_cast<int32_t>(head);
        break;
      }
      found = offer(at_[k], static_cast<int32_t>(head));
    }
    if (found < 0) return -1;
    const int came_from = depth_[at_[queue_[static_cast<size_t>(found)]]];
    // From the hole out: each cell on the chain moves into its target, the place the one
    // before it left; the last comes in from nearer the rim.
    chain_.clear();
    for (int32_t e = found; e >= 0; e = targets_[static_cast<size_t>(e)].parent) {
      chain_.push_back(e);
    }
    for (auto e = chain_.rbegin(); e != chain_.rend(); ++e) {
      const uint32_t cell = queue_[static_cast<size_t>(*e)];
      const uint32_t target = targets_[static_cast<size_t>(*e)].target;
      owner_[at_[cell]] = -1;
      Take(cell, target,
           {x0_ + static_cast<int32_t>(target % static_cast<uint32_t>(w_)),
            y0_ + static_cast<int32_t>(target / static_cast<uint32_t>(w_))});
    }
    return came_from;
  }

  /// Never needed unless the 3x3 choices run out: the nearest free cell in the first square ring
  /// around the landing cell that has one, or the ring after it (nearer ones sit off the axes).
  bool LastResort() {
    for (size_t k = 0; k < n_; ++k) {
      if (placed_[k]) continue;
      Point best{};
      float best_cost = INFINITY;
      int found_at = -1;
      for (int r = 2; r <= pad_ && (found_at < 0 || r <= found_at + 1); ++r) {
        for (int dy = -r; dy <= r; ++dy) {
          for (int dx = -r; dx <= r; ++dx) {
            if (std::max(std::abs(dx), std::abs(dy)) != r) continue;
            const Point g{home_[k].x + dx, home_[k].y + dy};
            if (owner_[At(g)] >= 0) continue;
            const float c = Cost(k, g);
            if (c < best_cost) {
              best_cost = c;
              best = g;
            }
            if (found_at < 0) found_at = r;
          }
        }
      }
      if (found_at < 0) return false;
      Take(k, At(best), best);
      placed_[k] = 1;
    }
    return true;
  }

  struct Target {
    uint32_t target;  // grid cell of the box
    int32_t parent;   // the queue's entry whose cell's place this is, or -1 for the hole
  };

  size_t n_ = 0;
  int pad_ = 0;
  bool shortcuts_ = true;
  int x0_ = 0, y0_ = 0, w_ = 0, h_ = 0;     // the box, grid cells
  std::array<std::ptrdiff_t, 9> around_{};  // from a grid cell of the box to each around it
  // Each body cell:
  std::vector<float> centre_x_, centre_y_;       // where its centre lands
  std::vector<Point> home_;                      // ... in which grid cell
  std::vector<uint32_t> home_at_;                // ... of the box
  std::vector<uint8_t> first_;                   // its nearest choice
  std::vector<float> best_cost_;                 // ... and what it costs
  std::vector<std::array<uint8_t, 9>> choices_;  // all nine, nearest first
  std::vector<uint8_t> sorted_;                  // ... if sorted yet
  std::vector<uint8_t> placed_;                  // whether it has its grid cell
  Point* out_ = nullptr;                         // ... which
  std::vector<uint32_t> at_;                     // ... of the box
  std::vector<std::array<uint64_t, 9>> asks_;    // its choices as cost, then choice
  std::vector<uint64_t> lowest_;                 // ... the least it may ask for next
  std::vector<uint8_t> held_;                    // ... whether a grid cell holds it
  std::vector<int32_t> next_arrival_;            // the next cell landing where it lands
  // Each grid cell of the box:
  std::vector<int32_t> owner_;          // the body cell it holds, or -1
  std::vector<uint8_t> depth_;          // its depth in the outline (see MarkDepths)
  std::vector<uint16_t> wanted_;        // how many cells have it as their nearest choice
  std::vector<uint64_t> best_offer_;    // the offer it holds (see Propose)
  std::vector<int32_t> first_arrival_;  // the first cell landing in it, or -1
  // The outline:
  std::vector<uint32_t> inside_list_;  // its grid cells, row by row
  bool arrivals_listed_ = false;
  std::vector<uint8_t> body_;               // the body's own cells, in their bounding box
  std::vector<float> column_c_, column_s_;  // the turn's products along a row
  // The searches:
  std::vector<uint64_t> offers_;
  uint32_t stamp_ = 0;
  std::vector<uint32_t> seen_cell_, seen_grid_;
  std::vector<uint32_t> from_;
  std::vector<uint32_t> queue_;
  std::vector<Target> targets_;
  std::vector<int32_t> chain_;
};

std::vector<Point> Place(std::span<const Point> local, const Pose& pose, bool shortcuts) {
  std::vector<Point> out;
  if (local.empty()) return out;
  // One a thread: the engine places its bodies on all of its threads, and tests on several.
  thread_local Placer placer;
  // Two cells around where the cells land are room enough but for bodies that the 3x3 choices
  // fail; then as much room as a body of this size can need.
  if (placer.Place(local, pose, 3, shortcuts, out)) return out;
  const int room = 3 + static_cast<int>(std::ceil(std::sqrt(static_cast<double>(local.size()))));
  if (!placer.Place(local, pose, room, shortcuts, out)) out.clear();
  return out;
}

}  // namespace

std::vector<Point> PlaceCells(std::span<const Point> local, const Pose& pose) {
  return Place(local, pose, true);
}

std::vector<Point> PlaceCellsInFull(std::span<const Point> local, const Pose& pose) {
  return Place(local, pose, false);
}

}  // namespace sandfall::bodies
