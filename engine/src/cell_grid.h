// The grid: the cells and their planes with a border no rule reads past, cut into 64x64 chunks
// that each keep the rectangles of cells marked to update (step.h says how the marks are used).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "planes.h"
#include "sandfall/engine.h"

namespace sandfall::detail {

/// An inclusive rectangle of cells in world coordinates; empty when x0 > x1.
/// An empty one spans from +kFar to -kFar, so adding to it needs no test.
struct Rect {
  static constexpr int kFar = 1 << 28;
  int x0 = kFar, y0 = kFar, x1 = -kFar, y1 = -kFar;
  bool Empty() const { return x0 > x1 || y0 > y1; }
  [[gnu::always_inline]] void Add(int ax0, int ay0, int ax1, int ay1) {
    x0 = std::min(x0, ax0), y0 = std::min(y0, ay0);
    x1 = std::max(x1, ax1), y1 = std::max(y1, ay1);
  }
  void Add(const Rect& r) { Add(r.x0, r.y0, r.x1, r.y1); }
};

/// One 64x64 chunk's bookkeeping.
struct Chunk {
  // Marks waiting for an update, by the parity of the step they are for, and by writer: two
  // stripes of one pass may reach the same chunk from either side, and they have different
  // slots ((stripe / 2) % 2).
  Rect pending[2][2];
  int x0, y0, x1, y1;
  bool updated = false;  // updated during the current step
};

/// The cells and their planes, with a border wide enough that no rule ever reads outside (its
/// cells are edge cells).
struct Grid {
  int w = 0, h = 0, pad = 0, stride = 0;
  PlaneStore<Cell> cells;
#define SANDFALL_PLANE_STORE(Plane, member) PlaneStore<Plane::Value> member;
  SANDFALL_PLANES(SANDFALL_PLANE_STORE)
#undef SANDFALL_PLANE_STORE
  // One byte per cell, laid out as the planes: it moved or was made this step. Scratch, not a
  // plane: it is cleared at the end of every step. (Not a bit: stripes updated at once would
  // write to the same cache lines of a bitmap all the time.)
  PlaneStore<uint8_t> moved;
  // Whether any cell may hold charge in this step, or a battery or spark make some: false only
  // when the last step found none, made no battery or spark, and nothing changed from outside
  // since. Without, the sweep does not look for charge and moves carry none (ChargePlane), so a
  // world with no electricity pays almost nothing for it.
  bool charged = true;
  int cw = 0, ch = 0;  // chunks across and down
  std::vector<Chunk> chunks;

  /// Where cell (x, y) is in each of the arrays, from cell (0, 0).
  std::ptrdiff_t Index(int x, int y) const {
    return static_cast<std::ptrdiff_t>(y) * stride + x;
  }
  /// Cell (x, y) in every array.
  CellRef Ref(std::ptrdiff_t i) const {
    CellRef r;
    r.cell = cells.origin + i;
#define SANDFALL_PLANE_REF(Plane, member) \
  r.member = !Plane::kSparse || charged ? member.origin + i : nullptr;
    SANDFALL_PLANES(SANDFALL_PLANE_REF)
#undef SANDFALL_PLANE_REF
    r.moved = moved.origin + i;
    return r;
  }
  CellRef Ref(int x, int y) const {
    return Ref(Index(x, y));
  }
  Cell& At(int x, int y) {
    return cells.origin[y * stride + x];
  }
  const Cell& At(int x, int y) const {
    return cells.origin[y * stride + x];
  }
  float& Temperature(int x, int y) {
    return temperature.origin[y * stride + x];
  }
  const float& Temperature(int x, int y) const {
    return temperature.origin[y * stride + x];
  }
  Chunk& ChunkAt(int cx, int cy) {
    return chunks[static_cast<size_t>(cy * cw + cx)];
  }
};

/// The four neighbours, clockwise from the one above.
inline constexpr int kNeighbours[4][2] = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}};

}  // namespace sandfall::detail
