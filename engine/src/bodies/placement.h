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
/// each within sqrt(5) / 2 (1.12) cells of where that cell's centre lands. A body at a right
/// angle and a whole-cell position lands exactly as its cells turned, and one moved without
/// turning keeps its shape. A few dozen instructions a cell.
std::vector<Point> PlaceCells(std::span<const Point> local, const Pose& pose);

}  // namespace sandfall::bodies
