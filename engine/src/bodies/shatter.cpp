// Shatter: the impacts bodies take and the cracks a brittle one breaks along (bodies/shatter.h).
// No trigonometry: directions are compared by dot products, so the cracks are the same bits on
// every machine for the same impact.
#include "bodies/shatter.h"

#include <algorithm>
#include <cmath>

#include "mix.h"

namespace sandfall::bodies {
namespace {

/// Shares of the impact's speed a shard flies off with, away from the point of impact and back
/// the way the impact pushed (a shard bounces off the floor): enough to see the pieces part and
/// hop, too little to throw them far.
constexpr float kSpread = 0.12f;
constexpr float kBounce = 0.12f;
/// The most shards one impact makes, and the fewest cells a shard has on average.
constexpr int kMostShards = 12;
constexpr int kCellsPerShard = 10;
/// The radius of the powder at the point of impact at the hardest impacts, cells.
constexpr float kMostDust = 4.0f;
/// How far the cracks wander from straight lines out of the point of impact, cells.
constexpr float kWander = 0.8f;

/// A SplitMix64 stream: the cracks' random numbers from one seed.
struct Stream {
  uint64_t s;
  uint64_t Next() { return detail::Mix64(s += 0x9e3779b97f4a7c15ULL); }
  float Unit() { return static_cast<float>(Next() >> 40) * (1.0f / 16777216.0f); }  // [0, 1)
  size_t Below(size_t n) { return static_cast<size_t>(Next() % n); }
};

/// A number in [0, 1) of the seed and a few integers: per cell, or per block of cells.
float Hashed(uint64_t seed, uint32_t a, uint32_t b, uint32_t c) {
  Stream s{seed ^ (static_cast<uint64_t>(a) << 40) ^ (static_cast<uint64_t>(b) << 20) ^ c};
  return s.Unit();
}

float Cx(Point p) {
  return static_cast<float>(p.x) + 0.5f;
}
float Cy(Point p) {
  return static_cast<float>(p.y) + 0.5f;
}

/// The middle of a body's cells, grid cells (`cells` not empty).
void Middle(std::span<const Point> cells, float& x, float& y) {
  double sx = 0, sy = 0;
  for (const Point& c : cells) sx += Cx(c), sy += Cy(c);
  x = static_cast<float>(sx / static_cast<double>(cells.size()));
  y = static_cast<float>(sy / static_cast<double>(cells.size()));
}

}  // namespace

Impact FindImpact(std::span<const Point> cells, const BodyState& before, const BodyState& after,
                  float gravity) {
  Impact out;
  if (cells.empty()) return out;
  float mx, my;
  Middle(cells, mx, my);
  out.x = mx, out.y = my;
  // What the contacts did to the body this step: its change of velocity (of its centre of mass,
  // about where its cells' middle is) and of spin, without the step's own gravity.
  const float dvx = after.vx - before.vx, dvy = after.vy - before.vy - gravity;
  const float dw = after.spin - before.spin;
  auto knock = [&](const Point& c, float& ax, float& ay) {
    ax = dvx - dw * (Cy(c) - my);
    ay = dvy + dw * (Cx(c) - mx);
  };
  float most = 0, bx = 0, by = 0;
  for (const Point& c : cells) {
    float ax, ay;
    knock(c, ax, ay);
    const float k = ax * ax + ay * ay;
    if (k > most) most = k, bx = ax, by = ay;
  }
  out.speed = std::sqrt(most);
  if (most == 0) return out;
  {
    const float push = std::sqrt(dvx * dvx + dvy * dvy);
    if (push > 0) out.nx = dvx / push, out.ny = dvy / push;
  }
  // The contact pushed the body away from itself: it is on the side the push came from, where
  // the body's cells reach furthest that way. A knock that is mostly a change of spin (a corner
  // caught) has its contact where the cells were knocked hardest.
  float nx = -dvx, ny = -dvy;
  if (nx * nx + ny * ny < 0.0625f * most) nx = -bx, ny = -by;
  float reach = -1e30f;
  for (const Point& c : cells) reach = std::max(reach, Cx(c) * nx + Cy(c) * ny);
  const float len = std::sqrt(nx * nx + ny * ny);
  double w = 0, wx = 0, wy = 0;
  for (const Point& c : cells) {
    if ((reach - (Cx(c) * nx + Cy(c) * ny)) > 1.5f * len) continue;
    float ax, ay;
    knock(c, ax, ay);
    const double k = static_cast<double>(ax * ax + ay * ay) + 1e-9;
    w += k, wx += k * Cx(c), wy += k * Cy(c);
  }
  out.x = static_cast<float>(wx / w), out.y = static_cast<float>(wy / w);
  return out;
}

Impact StruckAt(std::span<const Point> cells, float speed, float x, float y) {
  Impact out{speed, x, y, 0.0f, 0.0f};
  if (cells.empty()) return out;
  float mx, my;
  Middle(cells, mx, my);
  const float dx = mx - x, dy = my - y;
  const float len = std::sqrt(dx * dx + dy * dy);
  if (len > 1e-3f) out.nx = dx / len, out.ny = dy / len;
  return out;
}

std::vector<int32_t> Crack(std::span<const Point> cells, std::span<const uint8_t> flags,
                           const Impact& impact, float severity, uint64_t seed) {
  std::vector<int32_t> label(cells.size(), 0);
  std::vector<size_t> brittle;
  for (size_t k = 0; k < cells.size(); ++k)
    if (flags[k] & kBreaks) brittle.push_back(k);
  if (brittle.empty()) return label;
  Stream rng{seed};
  const float r = std::max(severity, 1.0f);
  // The energy of the impact goes as the square of its speed, and so does the number of shards.
  int shards = std::clamp(static_cast<int>(std::lround(1.0f + 2.0f * r * r)), 2, kMostShards);
  shards = std::max(1, std::min(shards, static_cast<int>(brittle.size()) / kCellsPerShard));
  auto dir = [&](size_t k, float& dx, float& dy) {
    dx = Cx(cells[k]) - impact.x, dy = Cy(cells[k]) - impact.y;
  };

  // The wedges: each shard is the cells whose direction from the point of impact is nearest its
  // middle's, so cracks run out straight from the point as they do from a stone's hit on a pane.
  // The middles are the directions of cells picked at random, each the best spread of a few
  // tries from those picked before.
  std::vector<float> ux, uy;
  for (int s = 0; s < shards; ++s) {
    float best = -1e30f, bx = 0, by = -1;
    for (int t = 0; t < (s == 0 ? 1 : 6); ++t) {
      float dx, dy;
      dir(brittle[rng.Below(brittle.size())], dx, dy);
      const float len = std::sqrt(dx * dx + dy * dy);
      if (len < 0.5f) continue;
      dx /= len, dy /= len;
      float apart = 2.0f;  // 1 - cos of the angle to the nearest middle so far
      for (size_t i = 0; i < ux.size(); ++i)
        apart = std::min(apart, 1.0f - (dx * ux[i] + dy * uy[i]));
      if (apart > best) best = apart, bx = dx, by = dy;
    }
    ux.push_back(bx), uy.push_back(by);
  }
  // A hard impact also cracks a ring around the point: the wedges break again across, into
  // smaller pieces near the point than far from it.
  float far = 0;
  for (const size_t k : brittle) {
    float dx, dy;
    dir(k, dx, dy);
    far = std::max(far, dx * dx + dy * dy);
  }
  far = std::sqrt(far);
  const float ring = r * r >= 2.0f ? far * (0.3f + 0.3f * rng.Unit()) : 0.0f;
  // Powder within about `dust` of the point, its rim ragged; kMostDust keeps the hardest falls
  // from grinding a thin pane wholly to powder.
  const float dust = std::min(1.0f + 2.0f * (r - 1.0f), kMostDust);
  const uint64_t block_seed = rng.Next(), cell_seed = rng.Next();

  for (const size_t k : brittle) {
    float dx, dy;
    dir(k, dx, dy);
    const float dist = std::sqrt(dx * dx + dy * dy);
    const uint32_t cx = static_cast<uint32_t>(cells[k].x), cy = static_cast<uint32_t>(cells[k].y);
    if ((flags[k] & kPowders) && dist < dust + Hashed(cell_seed, cx, cy, 0)) {
      label[k] = kPowder;
      continue;
    }
    // The cracks wander: each 2x2 block of cells sees the point a little off where it is.
    dx += kWander * (Hashed(block_seed, cx >> 1, cy >> 1, 1) - 0.5f);
    dy += kWander * (Hashed(block_seed, cx >> 1, cy >> 1, 2) - 0.5f);
    size_t nearest = 0;
    float best = -1e30f;
    for (size_t i = 0; i < ux.size(); ++i) {
      const float d = dx * ux[i] + dy * uy[i];  // |d| cos: the same order as the cosine
      if (d > best) best = d, nearest = i;
    }
    label[k] = 1 + static_cast<int32_t>(nearest) + (dist < ring ? shards : 0);
  }
  return label;
}

void Spread(std::span<const Point> cells, const Impact& impact, uint64_t seed, float& vx,
            float& vy) {
  vx = vy = 0;
  if (cells.empty()) return;
  float mx, my;
  Middle(cells, mx, my);
  const float dx = mx - impact.x, dy = my - impact.y;
  const float len = std::sqrt(dx * dx + dy * dy);
  const uint32_t x = static_cast<uint32_t>(cells[0].x), y = static_cast<uint32_t>(cells[0].y);
  const float out = kSpread * impact.speed * (0.5f + Hashed(seed, x, y, 3));
  const float back = kBounce * impact.speed * Hashed(seed, x, y, 4);
  if (len >= 1e-3f) vx = out * dx / len, vy = out * dy / len;
  vx += back * impact.nx, vy += back * impact.ny;
}

}  // namespace sandfall::bodies
