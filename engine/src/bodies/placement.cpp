// Placement: a body's cells turned onto the grid by a whole number of quarter turns and three
// shears, each a one-to-one map of the lattice onto itself (A. W. Paeth, "A fast algorithm for
// general raster rotation", Graphics Interface 1986, applied to a body's cells, not an image's).
#include "bodies/placement.h"

#include <cstdint>

#include "bodies/trig.h"

namespace sandfall::bodies {

namespace {

/// floor(x) for the coordinates of a world (far inside int's range): std::floor is a call into
/// libm on the baseline x86-64 the build targets, and placement takes three a cell.
int32_t Floor(float x) {
  const auto i = static_cast<int32_t>(x);
  return i - (static_cast<float>(i) > x ? 1 : 0);
}

}  // namespace

void CellCentre(Point local, const Pose& pose, float& x, float& y) {
  const float c = trig::Cos(pose.angle), s = trig::Sin(pose.angle);
  const float lx = static_cast<float>(local.x) + 0.5f, ly = static_cast<float>(local.y) + 0.5f;
  x = pose.x + (c * lx - s * ly);
  y = pose.y + (s * lx + c * ly);
}

std::vector<Point> PlaceCells(std::span<const Point> local, const Pose& pose) {
  // The angle is a whole number of quarter turns, done exactly, and what is left, phi, within
  // an eighth of a turn either way. A turn by phi is three shears, along x, y and x again:
  // [1 a; 0 1] [1 0; b 1] [1 a; 0 1] with a = -tan(phi / 2), b = sin(phi). The pose's move goes
  // into the last two: (t1, 0) after the third and (0, t2) after the second move the turned
  // cells by (t1 + a t2, t2), which is (pose.x, pose.y) for the t1 and t2 below.
  //
  // A shear along x moves each row by a whole number of cells, rounded from where its centre
  // goes: no two cells of a row meet, and no two rows, so nothing is lost or doubled; along y
  // the same by columns. The three roundings, of half a cell at most each, add up to at most
  // sqrt(5) / 2 cells from where the cell's centre turns to (docs/bodies.md).
  constexpr float kQuarter = 1.57079632679489661923f;
  const int32_t quarters = Floor(pose.angle / kQuarter + 0.5f);
  const float phi = pose.angle - static_cast<float>(quarters) * kQuarter;
  const float s = trig::Sin(phi), c = trig::Cos(phi);
  const float a = -s / (1.0f + c), b = s;
  const float t1 = pose.x - a * pose.y, t2 = pose.y;
  const int32_t q = quarters & 3;  // 0 to 3, for negative turns too
  std::vector<Point> out(local.size());
  for (size_t k = 0; k < local.size(); ++k) {
    const Point l = local[k];
    // A quarter turn takes the cell [x, x+1] x [y, y+1] to [-y-1, -y] x [x, x+1].
    int32_t x = l.x, y = l.y;
    if (q == 1) {
      x = -l.y - 1, y = l.x;
    } else if (q == 2) {
      x = -l.x - 1, y = -l.y - 1;
    } else if (q == 3) {
      x = l.y, y = -l.x - 1;
    }
    x += Floor(a * (static_cast<float>(y) + 0.5f) + 0.5f);
    y += Floor(b * (static_cast<float>(x) + 0.5f) + t2 + 0.5f);
    x += Floor(a * (static_cast<float>(y) + 0.5f) + t1 + 0.5f);
    out[k] = {x, y};
  }
  return out;
}

}  // namespace sandfall::bodies
