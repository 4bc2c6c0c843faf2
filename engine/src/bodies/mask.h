// The small grid views the rigid-body module reads: which cells are rigid, which anchor, which
// collide; and the integer points its outlines are made of.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sandfall::bodies {

/// A cell of a rigid material (wood, stone blocks, ice, ...): it joins the pieces it touches.
inline constexpr uint8_t kRigid = 1 << 0;
/// A cell that holds up whatever rigid piece touches it (a wall, an anchored material).
inline constexpr uint8_t kAnchor = 1 << 1;
/// A cell a body collides with (the static world's solid cells).
inline constexpr uint8_t kSolid = 1 << 2;

/// A point of the integer lattice: a cell (its top-left corner) or a corner between cells.
/// x grows to the right, y downwards, as the grid's rows do.
struct Point {
  int32_t x = 0, y = 0;
  bool operator==(const Point&) const = default;
};

/// A read-only view of per-cell flags (kRigid | kAnchor | kSolid), row by row from the top.
/// Cells outside read as 0: the edge is no cell of anything, and whether it holds pieces up is
/// decided by the reader (see PieceLimits::edges_anchor).
struct MaskView {
  const uint8_t* flags = nullptr;
  int width = 0, height = 0;  ///< cells
  int stride = 0;             ///< flags from one row to the next

  bool Inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  uint8_t At(int x, int y) const { return Inside(x, y) ? flags[y * stride + x] : uint8_t{0}; }
  bool Has(int x, int y, uint8_t bits) const { return (At(x, y) & bits) != 0; }
};

/// An owned mask: a piece cut out of the world, or a grid a test draws.
struct Mask {
  int width = 0, height = 0;
  std::vector<uint8_t> flags;

  Mask() = default;
  Mask(int w, int h) : width(w), height(h), flags(static_cast<size_t>(w) * h, 0) {}
  MaskView View() const { return {flags.data(), width, height, width}; }
  uint8_t& At(int x, int y) { return flags[static_cast<size_t>(y) * width + x]; }
  uint8_t At(int x, int y) const { return flags[static_cast<size_t>(y) * width + x]; }
};

}  // namespace sandfall::bodies
