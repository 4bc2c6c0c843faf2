// Placement: where a body's cells land in the grid at its position and angle, one grid cell per
// body cell, so that nothing is lost or doubled as the body turns.
#pragma once

#include <span>
#include <vector>

#include "bodies/mask.h"

namespace sandfall::bodies {

/// Where a body is: its origin in the grid, cells (the corner (0, 0) of its own cells), and its
/// angle, radians from +x towards +y (clockwise on the screen, whose y grows downwards).
struct Pose {
  float x = 0.0f, y = 0.0f;
  float angle = 0.0f;
};

/// Where the centre of the body's cell `local` (its cell coordinates relative to the origin)
/// is in the grid at `pose`, cells.
void CellCentre(Point local, const Pose& pose, float& x, float& y);

/// The grid cell each of the body's cells takes at `pose`, in the order given: all different,
/// each the nearest to where that cell's centre lands that no nearer cell took. Cells whose
/// centres land nearest to a grid cell's centre choose first, so a body at a right angle and a
/// whole-cell position lands exactly as its cells turned; a cell crowded out of its 3x3
/// neighbourhood takes the nearest free cell further out.
std::vector<Point> PlaceCells(std::span<const Point> local, const Pose& pose);

/// PlaceCells without its shortcuts, each step of the matching worked out in full: the same
/// cells, slower, for the tests that show the shortcuts change nothing.
std::vector<Point> PlaceCellsInFull(std::span<const Point> local, const Pose& pose);

}  // namespace sandfall::bodies
