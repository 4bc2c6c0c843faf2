// Pieces: a flood fill over the rigid cells, in row order so that numbering is deterministic.
#include "bodies/pieces.h"

#include <algorithm>
#include <array>

namespace sandfall::bodies {

namespace {

constexpr std::array<Point, 4> kSides = {{{1, 0}, {0, 1}, {-1, 0}, {0, -1}}};

bool HeldUp(const MaskView& mask, int x, int y, bool edges_anchor) {
  if (mask.Has(x, y, kAnchor)) return true;
  if (edges_anchor && (x == 0 || y == 0 || x == mask.width - 1 || y == mask.height - 1)) {
    return true;
  }
  for (Point d : kSides) {
    if (mask.Has(x + d.x, y + d.y, kAnchor)) return true;
  }
  return false;
}

Fate Decide(const Piece& piece, const PieceLimits& limits) {
  if (piece.anchored) return Fate::kAnchored;
  const int cells = static_cast<int>(piece.cells.size());
  if (cells > limits.max_cells || piece.Width() > limits.max_side ||
      piece.Height() > limits.max_side) {
    return Fate::kTooLarge;
  }
  if (cells < limits.min_cells) return Fate::kCrumbles;
  return Fate::kLoose;
}

}  // namespace

Pieces FindPieces(const MaskView& mask, const PieceLimits& limits) {
  Pieces out;
  out.label.assign(static_cast<size_t>(mask.width) * mask.height, -1);
  std::vector<Point> queue;
  for (int y = 0; y < mask.height; ++y) {
    for (int x = 0; x < mask.width; ++x) {
      const size_t at = static_cast<size_t>(y) * mask.width + x;
      if (!mask.Has(x, y, kRigid) || out.label[at] >= 0) continue;
      const auto id = static_cast<int32_t>(out.pieces.size());
      Piece piece;
      piece.x0 = piece.x1 = x;
      piece.y0 = piece.y1 = y;
      queue.assign(1, Point{x, y});
      out.label[at] = id;
      for (size_t head = 0; head < queue.size(); ++head) {
        const Point c = queue[head];
        piece.x0 = std::min(piece.x0, c.x);
        piece.x1 = std::max(piece.x1, c.x);
        piece.y0 = std::min(piece.y0, c.y);
        piece.y1 = std::max(piece.y1, c.y);
        if (!piece.anchored && HeldUp(mask, c.x, c.y, limits.edges_anchor)) piece.anchored = true;
        for (Point d : kSides) {
          const int nx = c.x + d.x, ny = c.y + d.y;
          if (!mask.Has(nx, ny, kRigid)) continue;
          int32_t& l = out.label[static_cast<size_t>(ny) * mask.width + nx];
          if (l >= 0) continue;
          l = id;
          queue.push_back({nx, ny});
        }
      }
      std::sort(queue.begin(), queue.end(),
                [](Point a, Point b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
      piece.cells = queue;
      piece.fate = Decide(piece, limits);
      out.pieces.push_back(std::move(piece));
    }
  }
  return out;
}

std::vector<std::vector<size_t>> SparseParts(std::span<const std::ptrdiff_t> cells,
                                             std::ptrdiff_t stride) {
  std::vector<uint8_t> seen(cells.size(), 0);
  std::vector<std::vector<size_t>> parts;
  for (size_t first = 0; first < cells.size(); ++first) {
    if (seen[first]) continue;
    seen[first] = 1;
    std::vector<size_t> part{first};
    for (size_t k = 0; k < part.size(); ++k)
      for (const std::ptrdiff_t d : {-stride, std::ptrdiff_t{-1}, std::ptrdiff_t{1}, stride}) {
        const auto it = std::lower_bound(cells.begin(), cells.end(), cells[part[k]] + d);
        if (it == cells.end() || *it != cells[part[k]] + d) continue;
        const size_t at = static_cast<size_t>(it - cells.begin());
        if (!seen[at]) seen[at] = 1, part.push_back(at);
      }
    std::sort(part.begin(), part.end());  // positions in sorted indices: row order
    parts.push_back(std::move(part));
  }
  return parts;
}

Mask PieceMask(const Piece& piece) {
  Mask mask(piece.Width(), piece.Height());
  for (Point c : piece.cells) mask.At(c.x - piece.x0, c.y - piece.y0) = kRigid;
  return mask;
}

}  // namespace sandfall::bodies
