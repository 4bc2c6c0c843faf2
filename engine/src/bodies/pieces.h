// Pieces: the connected runs of rigid cells on a mask, whether each is held up by an anchor or
// the world's edge, and what becomes of it (stays, falls as a body, or crumbles).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "bodies/mask.h"
#include "sandfall/engine.h"

namespace sandfall::bodies {

/// What decides a piece's fate. Pieces are 4-connected: two rigid cells that touch only at a
/// corner belong to different pieces, as they would break apart at a point contact.
struct PieceLimits {
  int min_cells = 4;              ///< a loose piece of fewer cells crumbles into its powder
  int max_cells = kMaxBodyCells;  ///< a loose piece of more cells stays where it is (too big)
  int max_side = kMaxBodySide;    ///< ... and so does one whose bounding box is wider or taller
  bool edges_anchor = true;       ///< a piece that touches the mask's edge is held up by it
};

enum class Fate : uint8_t {
  kAnchored,  ///< touches an anchor (or the edge): stays part of the static world
  kTooLarge,  ///< loose but over a size limit: stays, fixed
  kCrumbles,  ///< loose and under min_cells: falls apart into powder
  kLoose,     ///< loose and within the limits: becomes a rigid body
};

struct Piece {
  std::vector<Point> cells;  ///< the piece's cells, in row order (top row first, left to right)
  int x0 = 0, y0 = 0;        ///< bounding box, cells, inclusive
  int x1 = 0, y1 = 0;
  bool anchored = false;  ///< touches an anchor cell (4-neighbour or itself) or the edge
  Fate fate = Fate::kLoose;

  int Width() const { return x1 - x0 + 1; }
  int Height() const { return y1 - y0 + 1; }
};

struct Pieces {
  std::vector<int32_t> label;  ///< per cell of the mask, row by row: piece index, or -1
  std::vector<Piece> pieces;   ///< numbered in the order of their first cell in row order
};

/// Finds the 4-connected pieces of kRigid cells of `mask` and decides each one's fate.
Pieces FindPieces(const MaskView& mask, const PieceLimits& limits = {});

/// The 4-connected parts of a set of cells of a grid whose rows are `stride` indices apart, given
/// by their indices, sorted and without repeats (a cell next to a row's end is never in the set:
/// the grid's rows have a border). Each part is the positions in `cells` of its cells, in row
/// order; the parts come in the order of their first cells. However far apart the cells are, it
/// costs n log n for n cells: no mask of their bounding box is made.
std::vector<std::vector<size_t>> SparseParts(std::span<const std::ptrdiff_t> cells,
                                             std::ptrdiff_t stride);

/// The piece alone in its bounding box: kRigid on its cells, nothing elsewhere; cell (0, 0) of
/// the result is cell (x0, y0) of the mask.
Mask PieceMask(const Piece& piece);

}  // namespace sandfall::bodies
