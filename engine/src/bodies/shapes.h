// Shapes: the outlines of cells on a mask (marching squares), simplified (Douglas-Peucker) and
// cut into small convex polygons (ear clipping, then Hertel-Mehlhorn merging) for Box2D; and
// the static world's outline cut into chains per chunk.
//
// Every outline vertex is a lattice point (a corner between cells) and simplification only drops
// vertices, so the orientation tests are exact integer arithmetic.
//
// [SECTION] Outlines
// [SECTION] Simplification
// [SECTION] Convex polygons
// [SECTION] Static chains
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "bodies/mask.h"

namespace sandfall::bodies {

//-----------------------------------------------------------------------------
// [SECTION] Outlines
//-----------------------------------------------------------------------------

/// How two cells that touch only at a corner are traced.
enum class Connectivity : uint8_t {
  kFour,   ///< apart: the outline pinches in between them (pieces, which are 4-connected)
  kEight,  ///< joined: the outline closes the gap (the static world: no body slips through)
};

/// A closed outline: its corners, the closing edge implied. The cells are on the left of each
/// edge taken as (x right, y down) numbers, so an outer boundary has a positive TwiceArea and
/// the boundary of a hole a negative one (Box2D's counter-clockwise, in its y-up terms).
using Loop = std::vector<Point>;

/// Twice the signed area (shoelace), cells^2.
int64_t TwiceArea(std::span<const Point> loop);

/// Every outline of the cells having one of `bits`, by marching squares over the corners: an
/// outer boundary per component, one loop per hole. Loops start from their topmost edge found in
/// row order. A kFour loop may pass a corner twice (a pocket closed off at a corner contact);
/// SplitPinches separates those.
std::vector<Loop> TraceLoops(const MaskView& mask, uint8_t bits, Connectivity connectivity);

/// Cuts a loop at every corner it passes twice, into loops that each pass a corner once: a
/// pocket closed off at a corner contact becomes a hole (negative area) beside its outer loop.
std::vector<Loop> SplitPinches(const Loop& loop);

/// The loop without corners that lie on the line through their neighbours.
Loop RemoveCollinear(Loop loop);

/// Whether the loop has at least 3 corners, no corner twice, and no two edges that meet
/// except neighbours at their shared corner.
bool IsSimple(std::span<const Point> loop);

//-----------------------------------------------------------------------------
// [SECTION] Simplification
//-----------------------------------------------------------------------------

/// Douglas-Peucker on an open chain: keeps both ends and every point further than `tolerance`
/// cells from the simplified chain.
std::vector<Point> SimplifyOpen(std::span<const Point> chain, float tolerance);

/// Douglas-Peucker on a closed loop. `pinned` (one flag per corner, or empty) marks corners
/// that stay; without any, the first corner and the one furthest from it anchor the two halves.
Loop SimplifyLoop(const Loop& loop, float tolerance, std::span<const uint8_t> pinned = {});

//-----------------------------------------------------------------------------
// [SECTION] Convex polygons
//-----------------------------------------------------------------------------

/// The most vertices a convex polygon has (Box2D 2.4's b2_maxPolygonVertices).
inline constexpr int kMaxPolygonVertices = 8;

/// A convex polygon, counter-clockwise in Box2D's terms (positive TwiceArea), lattice points.
struct ConvexPolygon {
  std::array<Point, kMaxPolygonVertices> v{};
  int count = 0;

  std::span<const Point> Vertices() const { return {v.data(), static_cast<size_t>(count)}; }
};

/// Whether Box2D takes the polygon as it is: 3..8 distinct vertices, every turn strictly to the
/// left (convex, no collinear points), area above zero.
bool IsValidPolygon(const ConvexPolygon& polygon);

/// Ear clipping of a simple loop of positive area: triangles as indices into the loop. Empty
/// if the loop is not simple.
std::vector<std::array<int, 3>> Triangulate(const Loop& loop);

/// Hertel-Mehlhorn: merges the triangles across their shared edges while the result stays
/// convex and has at most `max_vertices` vertices (after its collinear points are dropped).
std::vector<ConvexPolygon> MergeConvex(const Loop& loop,
                                       std::span<const std::array<int, 3>> triangles,
                                       int max_vertices = kMaxPolygonVertices);

/// How a piece becomes polygons.
struct ShapeOptions {
  float tolerance = 0.9f;  ///< Douglas-Peucker, cells: about a cell, below the 1-cell features
  int max_vertices = kMaxPolygonVertices;
};

/// The kRigid cells of `piece` (usually PieceMask's) as convex polygons whose union is the
/// cells to within `tolerance` of their outline. Holes are kept: a piece with a hole is cut
/// along the grid line at the hole's left side, and each part decomposed on its own.
std::vector<ConvexPolygon> Decompose(const MaskView& piece, const ShapeOptions& options = {});

//-----------------------------------------------------------------------------
// [SECTION] Static chains
//-----------------------------------------------------------------------------

/// A run of the static world's outline that lies in one chunk: an open chain that ends where the
/// outline leaves the chunk, with the neighbouring chains' next vertices as Box2D's ghost
/// vertices (so a body slides over a chunk seam as over any vertex), or a closed loop.
struct Chain {
  std::vector<Point> points;
  bool closed = false;
  /// Open chains: the ghost vertices, one lattice step from the first and last points towards
  /// the neighbouring chains' next points (Box2D reads only their direction).
  Point prev{}, next{};

  bool operator==(const Chain&) const = default;
};

/// The simplified open runs of outline that ChunkChains has traced, for calls on the same mask
/// (unchanged between them) with the same bits, chunk size and tolerance: a chunk's ghost
/// vertices come from its neighbours' runs, and chunks traced side by side would else each trace
/// and simplify their neighbours' runs again. Keyed by a run's first and last edges.
struct RunCache {
  std::unordered_map<uint64_t, uint32_t> by_first, by_last;  // into `runs`
  std::vector<std::vector<Point>> runs;
};

/// The outline of the cells having one of `bits`, traced with kEight and simplified, as the
/// chains of the chunk (cx, cy) of a grid of `chunk_size`-cell chunks. An edge belongs to the
/// chunk of the cell it bounds, so neighbouring chunks' chains meet end to end. With `cache`,
/// the runs it holds are taken from it and those traced are added to it; the chains are the same.
std::vector<Chain> ChunkChains(const MaskView& mask, uint8_t bits, int cx, int cy, int chunk_size,
                               float tolerance, RunCache* cache = nullptr);

/// The chains cut into pieces of at most `most` edges, at vertices chosen by where they are alone
/// (a hash of the lattice point, about one vertex in eight), so that where an outline changes
/// only the pieces round the change differ from before, and Box2D remakes those and keeps the
/// rest (a pile of sand settling a grain at a time under a stream). A piece's ghost vertices are
/// the vertices beside it. A closed loop with fewer than two such vertices stays whole.
std::vector<Chain> CutChains(std::vector<Chain> chains, int most = 16);

}  // namespace sandfall::bodies
