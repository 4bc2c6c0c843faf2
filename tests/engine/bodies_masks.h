// Test support for the rigid-body module: masks drawn as rows of text, and checks on polygons.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bodies/mask.h"
#include "bodies/shapes.h"

namespace sandfall::bodies::test {

/// '#' rigid, 'A' anchor, 'S' solid (static world), 'W' a wall (anchor and solid), '.' nothing.
inline Mask MaskFrom(const std::vector<std::string>& rows) {
  Mask m(static_cast<int>(rows.at(0).size()), static_cast<int>(rows.size()));
  for (int y = 0; y < m.height; ++y) {
    for (int x = 0; x < m.width; ++x) {
      switch (rows[static_cast<size_t>(y)].at(static_cast<size_t>(x))) {
        case '#':
          m.At(x, y) = kRigid;
          break;
        case 'A':
          m.At(x, y) = kAnchor;
          break;
        case 'S':
          m.At(x, y) = kSolid;
          break;
        case 'W':
          m.At(x, y) = kAnchor | kSolid;
          break;
        default:
          break;
      }
    }
  }
  return m;
}

inline int CountCells(const Mask& m, uint8_t bits) {
  int n = 0;
  for (uint8_t f : m.flags) n += (f & bits) != 0;
  return n;
}

/// Twice the area of all polygons, cells^2.
inline int64_t TwiceAreaOf(const std::vector<ConvexPolygon>& polygons) {
  int64_t sum = 0;
  for (const auto& p : polygons) sum += TwiceArea(p.Vertices());
  return sum;
}

/// Whether the point is strictly inside the convex polygon.
inline bool Inside(const ConvexPolygon& p, double x, double y) {
  for (int i = 0; i < p.count; ++i) {
    const Point a = p.v[static_cast<size_t>(i)], b = p.v[static_cast<size_t>((i + 1) % p.count)];
    if ((b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x) <= 0.0) return false;
  }
  return true;
}

/// How well the polygons cover the kRigid cells of `m`, sampled at 4 points a cell.
struct Cover {
  int samples_in = 0, covered_in = 0;  // samples inside the cells, and of those covered
  int samples_out = 0, covered_out = 0;
  int overlapped = 0;  // samples covered by two polygons or more
};

inline Cover Sample(const Mask& m, const std::vector<ConvexPolygon>& polygons) {
  Cover c;
  for (int y = -1; y <= m.height; ++y) {
    for (int x = -1; x <= m.width; ++x) {
      const bool in = x >= 0 && y >= 0 && x < m.width && y < m.height && (m.At(x, y) & kRigid);
      for (int s = 0; s < 4; ++s) {
        // Off every lattice line and diagonal: no sample sits on a polygon's edge.
        const double px = x + 0.2137 + 0.5 * (s % 2), py = y + 0.2771 + 0.5 * (s / 2);
        int hits = 0;
        for (const auto& p : polygons) hits += Inside(p, px, py);
        (in ? c.samples_in : c.samples_out) += 1;
        if (hits > 0) (in ? c.covered_in : c.covered_out) += 1;
        if (hits > 1) ++c.overlapped;
      }
    }
  }
  return c;
}

}  // namespace sandfall::bodies::test
