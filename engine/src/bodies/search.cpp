// Searches the bodies' step makes: the 4-connected parts of a set of cells, and the groups of
// boxes that overlap (NearestEmpty, inline, is in the header).
#include "bodies/search.h"

#include <algorithm>
#include <numeric>

#include "bodies/pieces.h"

namespace sandfall::bodies {

std::vector<std::vector<size_t>> ConnectedParts(std::span<const Point> cells,
                                                std::span<const int32_t> label) {
  if (!label.empty()) {
    std::vector<int32_t> labels(label.begin(), label.end());
    std::sort(labels.begin(), labels.end());
    labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
    std::vector<std::vector<size_t>> parts;
    for (const int32_t l : labels) {
      std::vector<Point> some;
      std::vector<size_t> of;
      for (size_t k = 0; k < cells.size(); ++k)
        if (label[k] == l) some.push_back(cells[k]), of.push_back(k);
      for (std::vector<size_t>& part : ConnectedParts(some)) {
        for (size_t& k : part) k = of[k];
        parts.push_back(std::move(part));
      }
    }
    return parts;
  }
  if (cells.empty()) return {};
  int x0 = cells[0].x, y0 = cells[0].y, x1 = x0, y1 = y0;
  for (const Point& q : cells)
    x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
  Mask mask(x1 - x0 + 1, y1 - y0 + 1);
  std::vector<size_t> of(mask.flags.size());
  for (size_t k = 0; k < cells.size(); ++k) {
    mask.At(cells[k].x - x0, cells[k].y - y0) = kRigid;
    of[static_cast<size_t>(cells[k].y - y0) * mask.width + (cells[k].x - x0)] = k;
  }
  // Every part, however small or big, and none held by the mask's edge.
  PieceLimits whole;
  whole.min_cells = 1, whole.max_cells = 1 << 30, whole.max_side = 1 << 30;
  whole.edges_anchor = false;
  std::vector<std::vector<size_t>> parts;
  for (const Piece& piece : FindPieces(mask.View(), whole).pieces) {
    parts.emplace_back();
    for (const Point& q : piece.cells)
      parts.back().push_back(of[static_cast<size_t>(q.y) * mask.width + q.x]);
  }
  return parts;
}

std::vector<std::vector<size_t>> GroupOverlapping(std::span<const Box> boxes) {
  // Each box's parent towards its group's root; a root is always its group's lowest index.
  std::vector<size_t> up(boxes.size()), by_x(boxes.size());
  std::iota(up.begin(), up.end(), size_t{0});
  std::iota(by_x.begin(), by_x.end(), size_t{0});
  std::sort(by_x.begin(), by_x.end(), [&](size_t a, size_t b) {
    return boxes[a].x0 != boxes[b].x0 ? boxes[a].x0 < boxes[b].x0 : a < b;
  });
  auto root = [&](size_t a) {
    while (up[a] != a) a = up[a] = up[up[a]];
    return a;
  };
  for (size_t i = 0; i < by_x.size(); ++i) {
    const Box& a = boxes[by_x[i]];
    for (size_t j = i + 1; j < by_x.size() && boxes[by_x[j]].x0 <= a.x1; ++j) {
      const Box& b = boxes[by_x[j]];
      if (a.y0 > b.y1 || b.y0 > a.y1) continue;
      const size_t ra = root(by_x[i]), rb = root(by_x[j]);
      up[std::max(ra, rb)] = std::min(ra, rb);
    }
  }
  std::vector<std::vector<size_t>> groups;
  std::vector<size_t> group_of(boxes.size());
  for (size_t n = 0; n < boxes.size(); ++n) {
    const size_t r = root(n);
    if (r == n) group_of[n] = groups.size(), groups.emplace_back();
    group_of[n] = group_of[r];
    groups[group_of[n]].push_back(n);
  }
  return groups;
}

}  // namespace sandfall::bodies
