// Placement: a one-to-one matching of body cells to grid cells: nearest pairs first, then chains
// of shifts by a cell that fill what is left, inside the body's turned outline before outside.
#include "bodies/placement.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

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

class Placer {
 public:
  /// `pad`: the grid cells kept around where the cells land, for the last resort.
  Placer(std::span<const Point> local, const Pose& pose, int pad)
      : local_(local), n_(local.size()), pad_(pad) {
    centre_x_.resize(n_);
    centre_y_.resize(n_);
    home_.resize(n_);
    cos_ = trig::Cos(pose.angle);
    sin_ = trig::Sin(pose.angle);
    int gx0 = INT32_MAX, gy0 = INT32_MAX, gx1 = INT32_MIN, gy1 = INT32_MIN;
    for (size_t k = 0; k < n_; ++k) {
      Turn(local[k], pose, cos_, sin_, centre_x_[k], centre_y_[k]);
      home_[k] = {static_cast<int32_t>(std::floor(centre_x_[k])),
                  static_cast<int32_t>(std::floor(centre_y_[k]))};
      gx0 = std::min(gx0, home_[k].x);
      gx1 = std::max(gx1, home_[k].x);
      gy0 = std::min(gy0, home_[k].y);
      gy1 = std::max(gy1, home_[k].y);
    }
    x0_ = gx0 - pad_;
    y0_ = gy0 - pad_;
    w_ = gx1 - gx0 + 1 + 2 * pad_;
    h_ = gy1 - gy0 + 1 + 2 * pad_;
    const size_t cells = static_cast<size_t>(w_) * h_;
    owner_.assign(cells, -1);
    seen_grid_.assign(cells, 0);
    seen_cell_.assign(n_, 0);
    from_.resize(n_);
    out_.resize(n_);
    placed_.assign(n_, 0);
    choices_.resize(n_);
    best_cost_.resize(n_);
    MarkInside(pose, gx0, gy0, gx1, gy1);
    // The cells landing at each grid cell, for the chains that fill a hole.
    arrivals_.assign(cells + 1, 0);
    for (size_t k = 0; k < n_; ++k) ++arrivals_[At(home_[k]) + 1];
    for (size_t i = 0; i < cells; ++i) arrivals_[i + 1] += arrivals_[i];
    arrived_.resize(n_);
    std::vector<uint32_t> fill(arrivals_.begin(), arrivals_.end() - 1);
    for (size_t k = 0; k < n_; ++k) arrived_[fill[At(home_[k])]++] = static_cast<uint32_t>(k);
    sorted_.assign(n_, 0);
    for (size_t k = 0; k < n_; ++k) FirstChoice(k);
  }

  /// False if the last resort found no room within the pad.
  bool Place(std::vector<Point>& out) {
    Greedy();
    for (size_t u = 0; u < n_; ++u) {
      if (!placed_[u] && !Push(u, true)) Push(u, false);
    }
    FillHoles();
    if (!LastResort()) return false;
    out = std::move(out_);
    return true;
  }

 private:
  size_t At(Point g) const { return static_cast<size_t>(g.y - y0_) * w_ + (g.x - x0_); }
  Point Choice(size_t k, uint8_t m) const {
    return {home_[k].x + static_cast<int32_t>(m % 3) - 1,
            home_[k].y + static_cast<int32_t>(m / 3) - 1};
  }
  float Cost(size_t k, Point g) const {
    const float dx = static_cast<float>(g.x) + 0.5f - centre_x_[k];
    const float dy = static_cast<float>(g.y) + 0.5f - centre_y_[k];
    return dx * dx + dy * dy + (inside_[At(g)] ? 0.0f : kOutsideCost);
  }
  void Take(size_t k, Point g) {
    owner_[At(g)] = static_cast<int32_t>(k);
    out_[k] = g;
  }

  /// Inside the turned outline: grid cells whose centre falls in one of the body's cells.
  void MarkInside(const Pose& pose, int gx0, int gy0, int gx1, int gy1) {
    int lx0 = INT32_MAX, ly0 = INT32_MAX, lx1 = INT32_MIN, ly1 = INT32_MIN;
    for (Point p : local_) {
      lx0 = std::min(lx0, p.x);
      lx1 = std::max(lx1, p.x);
      ly0 = std::min(ly0, p.y);
      ly1 = std::max(ly1, p.y);
    }
    const int lw = lx1 - lx0 + 1, lh = ly1 - ly0 + 1;
    std::vector<uint8_t> body(static_cast<size_t>(lw) * lh, 0);
    for (Point p : local_) body[static_cast<size_t>(p.y - ly0) * lw + (p.x - lx0)] = 1;
    inside_.assign(owner_.size(), 0);
    const float c = cos_, s = sin_;
    for (int gy = gy0 - 1; gy <= gy1 + 1; ++gy) {
      for (int gx = gx0 - 1; gx <= gx1 + 1; ++gx) {
        const float dx = static_cast<float>(gx) + 0.5f - pose.x;
        const float dy = static_cast<float>(gy) + 0.5f - pose.y;
        const int lx = static_cast<int>(std::floor(c * dx + s * dy));
        const int ly = static_cast<int>(std::floor(-s * dx + c * dy));
        if (lx < lx0 || ly < ly0 || lx > lx1 || ly > ly1) continue;
        if (body[static_cast<size_t>(ly - ly0) * lw + (lx - lx0)]) inside_[At({gx, gy})] = 1;
      }
    }
  }

  /// The nearest of a cell's 3x3 choices (the first in scan order of equals), as the first of
  /// its choices: all that a cell taking its place at once needs. The rest are sorted when a
  /// chain of shifts first looks at them.
  void FirstChoice(size_t k) {
    uint8_t best = 0;
    float best_cost = Cost(k, Choice(k, 0));
    for (uint8_t m = 1; m < 9; ++m) {
      const float c = Cost(k, Choice(k, m));
      if (c < best_cost) best = m, best_cost = c;
    }
    choices_[k][0] = best;
    best_cost_[k] = best_cost;
  }

  const std::array<uint8_t, 9>& Choices(size_t k) {
    if (!sorted_[k]) SortChoices(k), sorted_[k] = 1;
    return choices_[k];
  }

  void SortChoices(size_t k) {
    float cost[9];
    for (uint8_t m = 0; m < 9; ++m) cost[m] = Cost(k, Choice(k, m));
    auto& o = choices_[k];
    for (uint8_t m = 0; m < 9; ++m) o[m] = m;
    // Insertion sort of nine: stable, so ties keep the scan order.
    for (int i = 1; i < 9; ++i) {
      const uint8_t m = o[static_cast<size_t>(i)];
      int j = i - 1;
      for (; j >= 0 && cost[o[static_cast<size_t>(j)]] > cost[m]; --j) {
        o[static_cast<size_t>(j + 1)] = o[static_cast<size_t>(j)];
      }
      o[static_cast<size_t>(j + 1)] = m;
    }
    best_cost_[k] = cost[o[0]];
  }

  /// A cell alone in wanting its nearest grid cell, and within half a cell of its centre, takes
  /// it at once (what the nearest-first pass would nearly always give it, without sorting it);
  /// the rest go nearest pair first, over their 3x3 choices.
  void Greedy() {
    std::vector<uint16_t> wanted(owner_.size(), 0);
    for (size_t k = 0; k < n_; ++k) {
      uint16_t& w = wanted[At(Choice(k, choices_[k][0]))];
      if (w < UINT16_MAX) ++w;
    }
    struct Offer {
      float cost;
      uint32_t cell;
      uint32_t choice;
    };
    std::vector<Offer> offers;
    for (size_t k = 0; k < n_; ++k) {
      const Point g = Choice(k, choices_[k][0]);
      if (wanted[At(g)] == 1 && best_cost_[k] < kSure) {
        Take(k, g);
        placed_[k] = 1;
        continue;
      }
      for (uint8_t m = 0; m < 9; ++m) {
        offers.push_back({Cost(k, Choice(k, m)), static_cast<uint32_t>(k), m});
      }
    }
    std::sort(offers.begin(), offers.end(), [](const Offer& a, const Offer& b) {
      if (a.cost != b.cost) return a.cost < b.cost;
      if (a.cell != b.cell) return a.cell < b.cell;
      return a.choice < b.choice;
    });
    for (const Offer& o : offers) {
      if (placed_[o.cell]) continue;
      const Point g = Choice(o.cell, static_cast<uint8_t>(o.choice));
      if (owner_[At(g)] >= 0) continue;
      Take(o.cell, g);
      placed_[o.cell] = 1;
    }
  }

  /// Places u by the shortest chain of cells, each moving to another of its 3x3 choices
  /// (nearest first), that ends on a free grid cell (inside the outline only, if asked).
  bool Push(size_t u, bool inside_only) {
    ++stamp_;
    queue_.assign(1, static_cast<uint32_t>(u));
    seen_cell_[u] = stamp_;
    for (size_t head = 0; head < queue_.size(); ++head) {
      const uint32_t v = queue_[head];
      for (uint8_t m : Choices(v)) {
        const Point g = Choice(v, m);
        const size_t gi = At(g);
        if (seen_grid_[gi] == stamp_) continue;
        seen_grid_[gi] = stamp_;
        const int32_t holder = owner_[gi];
        if (holder < 0) {
          if (inside_only && !inside_[gi]) continue;
          // v moves there, and each pusher into the cell the one it pushed left.
          Point target = g;
          for (uint32_t x = v;;) {
            const Point vacated = out_[x];
            Take(x, target);
            if (x == u) break;
            target = vacated;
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

  /// How deep a grid cell is in the outline: 0 outside, 1 on its rim (a side neighbour is
  /// outside), 2 within.
  int Depth(Point g) const {
    const size_t gi = At(g);
    if (!inside_[gi]) return 0;
    if (g.x <= x0_ || g.y <= y0_ || g.x >= x0_ + w_ - 1 || g.y >= y0_ + h_ - 1) return 1;
    return inside_[gi - 1] && inside_[gi + 1] && inside_[gi - w_] && inside_[gi + w_] ? 2 : 1;
  }

  /// Holes within the outline first, then on its rim: each filled by the shortest chain of cells
  /// that can each move into the place of the one before, ending at a cell less deep than the
  /// hole (which moves in). The outline has about as many grid cells as the body has cells, so
  /// what is left empty, or sits outside, does so at the rim.
  void FillHoles() {
    size_t outside = 0;
    for (size_t k = 0; k < n_; ++k) outside += placed_[k] && !inside_[At(out_[k])];
    for (int depth = 2; depth >= 1; --depth) {
      for (int y = 0; y < h_; ++y) {
        for (int x = 0; x < w_; ++x) {
          const Point hole{x0_ + x, y0_ + y};
          if (owner_[At(hole)] >= 0 || Depth(hole) != depth) continue;
          // A hole on the rim can only be filled from outside.
          if (depth == 1 && outside == 0) return;
          const int from = FillFrom(hole, depth);
          if (from == 0) --outside;
        }
      }
    }
  }

  /// Returns the depth the chain's last cell came from, or -1 if no chain was found.
  int FillFrom(Point hole, int depth) {
    ++stamp_;
    // Each entry: a cell that can move into `target_[entry]`.
    queue_.clear();
    targets_.clear();
    auto offer = [&](Point target, int32_t parent) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const Point g{target.x + dx, target.y + dy};
          if (g.x < x0_ || g.y < y0_ || g.x >= x0_ + w_ || g.y >= y0_ + h_) continue;
          const size_t gi = At(g);
          for (uint32_t i = arrivals_[gi]; i < arrivals_[gi + 1]; ++i) {
            const uint32_t k = arrived_[i];
            if (!placed_[k] || seen_cell_[k] == stamp_) continue;
            seen_cell_[k] = stamp_;
            queue_.push_back(k);
            targets_.push_back({target, parent});
          }
        }
      }
    };
    offer(hole, -1);
    for (size_t head = 0; head < queue_.size(); ++head) {
      const uint32_t k = queue_[head];
      if (const int came_from = Depth(out_[k]); came_from < depth) {
        // From the hole out: each cell on the chain moves into its target, the place the one
        // before it left; the last, k, comes in from nearer the rim.
        chain_.clear();
        for (int32_t e = static_cast<int32_t>(head); e >= 0;
             e = targets_[static_cast<size_t>(e)].parent) {
          chain_.push_back(e);
        }
        for (auto e = chain_.rbegin(); e != chain_.rend(); ++e) {
          const uint32_t cell = queue_[static_cast<size_t>(*e)];
          owner_[At(out_[cell])] = -1;
          Take(cell, targets_[static_cast<size_t>(*e)].target);
        }
        return came_from;
      }
      offer(out_[k], static_cast<int32_t>(head));
    }
    return -1;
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
      Take(k, best);
      placed_[k] = 1;
    }
    return true;
  }

  struct Target {
    Point target;
    int32_t parent;
  };

  std::span<const Point> local_;
  size_t n_;
  int pad_;
  float cos_ = 1.0f, sin_ = 0.0f;
  std::vector<float> centre_x_, centre_y_;
  std::vector<Point> home_;
  int x0_ = 0, y0_ = 0, w_ = 0, h_ = 0;
  std::vector<int32_t> owner_;  // grid cell of the box -> body cell, or -1
  std::vector<uint8_t> inside_;
  std::vector<uint32_t> arrivals_, arrived_;     // grid cell -> the cells landing there
  std::vector<std::array<uint8_t, 9>> choices_;  // each cell's 3x3 choices, nearest first
  std::vector<uint8_t> sorted_;                  // ... all nine, or only the first, so far
  std::vector<float> best_cost_;
  std::vector<Point> out_;
  std::vector<uint8_t> placed_;
  uint32_t stamp_ = 0;
  std::vector<uint32_t> seen_cell_, seen_grid_;
  std::vector<uint32_t> from_;
  std::vector<uint32_t> queue_;
  std::vector<Target> targets_;
  std::vector<int32_t> chain_;
};

}  // namespace

std::vector<Point> PlaceCells(std::span<const Point> local, const Pose& pose) {
  std::vector<Point> out;
  if (local.empty()) return out;
  // Two cells around where the cells land are room enough but for bodies that the 3x3 choices
  // fail; then as much room as a body of this size can need.
  if (Placer(local, pose, 3).Place(out)) return out;
  const int room = 3 + static_cast<int>(std::ceil(std::sqrt(static_cast<double>(local.size()))));
  Placer(local, pose, room).Place(out);
  return out;
}

}  // namespace sandfall::bodies
