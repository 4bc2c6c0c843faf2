// Searches the bodies' step makes: the nearest empty cell to a place, the 4-connected parts of a
// set of cells, and the groups of boxes that overlap.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "bodies/mask.h"

namespace sandfall::bodies {

/// A box of cells, inclusive at both ends.
struct Box {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
};

/// The nearest cell to (x, y) inside `in` for which `empty(index)` holds, where a cell's index is
/// y * stride + x; -1 if there is none. Nearest is by rings (the cells at Chebyshev distance 1,
/// then 2, ...); within a ring, row by row from the top: all of its top and bottom rows, left to
/// right, and of each row in between its left end, then its right. (x, y) itself is not looked at.
/// The write-back of a moved body pushes each cell it lands on here, in the fixed order the
/// world's result depends on; most searches end in the first ring, so it is written for that.
template <typename Empty>
inline std::ptrdiff_t NearestEmpty(int x, int y, const Box& in, std::ptrdiff_t stride,
                                   Empty empty) {
  const int most = std::max({x - in.x0, in.x1 - x, y - in.y0, in.y1 - y});
  for (int r = 1; r <= most; ++r) {
    const int left = std::max(x - r, in.x0), right = std::min(x + r, in.x1);
    for (int ny = std::max(y - r, in.y0); ny <= std::min(y + r, in.y1); ++ny) {
      const std::ptrdiff_t row = ny * stride;
      if (ny == y - r || ny == y + r) {
        for (int nx = left; nx <= right; ++nx)
          if (empty(row + nx)) return row + nx;
      } else {
        if (x - r >= in.x0 && empty(row + x - r)) return row + x - r;
        if (x + r <= in.x1 && empty(row + x + r)) return row + x + r;
      }
    }
  }
  return -1;
}

/// The 4-connected parts of a set of cells, as indices into `cells`: each part's cells in row
/// order (top row first, left to right), the parts in the row order of their first cells. With
/// `label` (one a cell), two cells of different labels are never in one part, and the parts come
/// label by label, lowest first.
std::vector<std::vector<size_t>> ConnectedParts(std::span<const Point> cells,
                                                std::span<const int32_t> label = {});

/// The boxes that overlap (share a cell), directly or through others, grouped: each group's
/// indices into `boxes` in increasing order, the groups in the order of their first. A union-find
/// over the pairs that meet, found by sweeping the boxes left to right.
std::vector<std::vector<size_t>> GroupOverlapping(std::span<const Box> boxes);

}  // namespace sandfall::bodies
