// Shapes: outlines, simplification and convex polygons that Box2D takes, on the shapes a player
// cuts loose: squares, Ls, rings, staircases, one-cell lines and blobs.
#include "bodies/shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "bodies/pieces.h"
#include "bodies_masks.h"

namespace sandfall::bodies {
namespace {

using test::MaskFrom;

Mask Filled(int w, int h) {
  Mask m(w, h);
  for (auto& f : m.flags) f = kRigid;
  return m;
}

/// Length of the cells' outline, cells.
int Perimeter(const Mask& m) {
  int edges = 0;
  auto rigid = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < m.width && y < m.height && (m.At(x, y) & kRigid);
  };
  for (int y = 0; y < m.height; ++y) {
    for (int x = 0; x < m.width; ++x) {
      if (!rigid(x, y)) continue;
      edges += !rigid(x - 1, y) + !rigid(x + 1, y) + !rigid(x, y - 1) + !rigid(x, y + 1);
    }
  }
  return edges;
}

/// What every decomposition must be: polygons Box2D takes, whose union is the cells to within
/// the simplification's reach (tolerance times the outline's length), laid edge to edge.
void ExpectGoodPolygons(const Mask& m, const std::vector<ConvexPolygon>& polygons,
                        float tolerance = ShapeOptions{}.tolerance) {
  ASSERT_FALSE(polygons.empty());
  for (const auto& p : polygons) {
    EXPECT_TRUE(IsValidPolygon(p));
    EXPECT_LE(p.count, 8);
    EXPECT_GT(TwiceArea(p.Vertices()), 0);
  }
  const double cells = test::CountCells(m, kRigid);
  const double area = 0.5 * static_cast<double>(test::TwiceAreaOf(polygons));
  EXPECT_LE(std::abs(area - cells), tolerance * Perimeter(m)) << "area " << area;
  const test::Cover c = test::Sample(m, polygons);
  EXPECT_EQ(c.overlapped, 0);
  EXPECT_GE(c.covered_in, 0.9 * c.samples_in);
  EXPECT_LE(c.covered_out, 0.1 * c.samples_in);
}

// [SECTION] Outlines

TEST(BodiesShapes, ACellsOutlineRunsRoundItsFourCornersWithTheCellOnTheLeft) {
  const Mask m = MaskFrom({"#"});
  const auto loops = TraceLoops(m.View(), kRigid, Connectivity::kFour);
  ASSERT_EQ(loops.size(), 1u);
  ASSERT_EQ(loops[0].size(), 4u);
  EXPECT_EQ(TwiceArea(loops[0]), 2);
  for (Point p : {Point{0, 0}, Point{1, 0}, Point{1, 1}, Point{0, 1}}) {
    EXPECT_NE(std::find(loops[0].begin(), loops[0].end(), p), loops[0].end());
  }
}

TEST(BodiesShapes, ARingHasAnOuterOutlineAndAHoleOfNegativeArea) {
  const Mask m = MaskFrom({
      "#####",
      "#...#",
      "#...#",
      "#####",
  });
  const auto loops = TraceLoops(m.View(), kRigid, Connectivity::kFour);
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_EQ(TwiceArea(loops[0]), 2 * 20);
  EXPECT_EQ(TwiceArea(loops[1]), -2 * 6);
  EXPECT_EQ(TwiceArea(loops[0]) + TwiceArea(loops[1]), 2 * test::CountCells(m, kRigid));
}

TEST(BodiesShapes, CellsTouchingAtACornerAreTracedApartOrJoinedByConnectivity) {
  const Mask m = MaskFrom({
      "#.",
      ".#",
  });
  const auto apart = TraceLoops(m.View(), kRigid, Connectivity::kFour);
  EXPECT_EQ(apart.size(), 2u);
  const auto joined = TraceLoops(m.View(), kRigid, Connectivity::kEight);
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_EQ(joined[0].size(), 8u);  // passing the shared corner twice
  EXPECT_EQ(TwiceArea(joined[0]), 4);
}

TEST(BodiesShapes, APocketClosedAtACornerSplitsOffAsAHole) {
  // The empty cell at (1, 1) touches the outside only at its corner with (0, 0).
  const Mask m = MaskFrom({
      ".##",
      "#.#",
      "###",
  });
  const auto loops = TraceLoops(m.View(), kRigid, Connectivity::kFour);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_FALSE(IsSimple(loops[0]));
  const auto split = SplitPinches(loops[0]);
  ASSERT_EQ(split.size(), 2u);
  int64_t total = 0;
  int holes = 0;
  for (const Loop& l : split) {
    EXPECT_TRUE(IsSimple(RemoveCollinear(l)));
    total += TwiceArea(l);
    holes += TwiceArea(l) < 0;
  }
  EXPECT_EQ(holes, 1);
  EXPECT_EQ(total, 2 * 7);
}

// [SECTION] Simplification

TEST(BodiesShapes, DouglasPeuckerTurnsAStaircaseIntoItsDiagonalAndKeepsTheEnds) {
  std::vector<Point> stairs;
  for (int i = 0; i < 10; ++i) {
    stairs.push_back({i, i});
    stairs.push_back({i + 1, i});
  }
  stairs.push_back({10, 10});
  const auto line = SimplifyOpen(stairs, 0.9f);
  ASSERT_EQ(line.size(), 2u);
  EXPECT_EQ(line.front(), (Point{0, 0}));
  EXPECT_EQ(line.back(), (Point{10, 10}));
  // At a smaller tolerance, every corner dropped is still within it of the simplified chain.
  const auto kept = SimplifyOpen(stairs, 0.5f);
  EXPECT_GT(kept.size(), 2u);
  for (Point p : stairs) {
    double nearest = 1e9;
    for (size_t i = 0; i + 1 < kept.size(); ++i) {
      const double dx = kept[i + 1].x - kept[i].x, dy = kept[i + 1].y - kept[i].y;
      double t = ((p.x - kept[i].x) * dx + (p.y - kept[i].y) * dy) / (dx * dx + dy * dy);
      t = std::clamp(t, 0.0, 1.0);
      nearest = std::min(nearest, std::hypot(p.x - kept[i].x - t * dx, p.y - kept[i].y - t * dy));
    }
    EXPECT_LE(nearest, 0.5);
  }
}

TEST(BodiesShapes, PinnedCornersOfALoopSurviveSimplification) {
  Loop square;
  for (int i = 0; i < 8; ++i) square.push_back({i, 0});
  for (int i = 0; i < 8; ++i) square.push_back({8, i});
  for (int i = 8; i > 0; --i) square.push_back({i, 8});
  for (int i = 8; i > 0; --i) square.push_back({0, i});
  const Loop plain = RemoveCollinear(SimplifyLoop(square, 0.9f));
  EXPECT_EQ(plain.size(), 4u);
  std::vector<uint8_t> pinned(square.size(), 0);
  pinned[3] = 1;  // (3, 0), mid-edge
  const Loop kept = SimplifyLoop(square, 0.9f, pinned);
  EXPECT_NE(std::find(kept.begin(), kept.end(), Point{3, 0}), kept.end());
}

// [SECTION] Convex polygons

TEST(BodiesShapes, EarClippingCutsALoopIntoTrianglesOfItsWholeArea) {
  const Loop l = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};  // an L
  const auto triangles = Triangulate(l);
  ASSERT_EQ(triangles.size(), 4u);
  int64_t area = 0;
  for (const auto& t : triangles) {
    const Point tri[3] = {l[static_cast<size_t>(t[0])], l[static_cast<size_t>(t[1])],
                          l[static_cast<size_t>(t[2])]};
    EXPECT_GT(TwiceArea(tri), 0);
    area += TwiceArea(tri);
  }
  EXPECT_EQ(area, TwiceArea(l));
}

TEST(BodiesShapes, EarClippingRefusesALoopThatCrossesItself) {
  const Loop bow = {{0, 0}, {2, 2}, {2, 0}, {0, 2}};
  EXPECT_TRUE(Triangulate(bow).empty());
}

TEST(BodiesShapes, MergingJoinsASquaresTrianglesIntoOneQuadAndAnLIntoTwo) {
  const Loop square = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  const auto one = MergeConvex(square, Triangulate(square));
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].count, 4);
  const Loop l = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
  const auto two = MergeConvex(l, Triangulate(l));
  EXPECT_EQ(two.size(), 2u);
  for (const auto& p : two) EXPECT_TRUE(IsValidPolygon(p));
}

TEST(BodiesShapes, MergingStopsAtTheVertexLimit) {
  Loop circle;  // a 16-gon of lattice points, convex
  const Point ring[16] = {{4, 0},  {6, 1}, {7, 2},  {8, 4},  {8, 6},  {7, 8},  {6, 9}, {4, 10},
                          {2, 10}, {0, 9}, {-1, 8}, {-2, 6}, {-2, 4}, {-1, 2}, {0, 1}, {2, 0}};
  circle.assign(std::begin(ring), std::end(ring));
  ASSERT_GT(TwiceArea(circle), 0);
  for (int limit : {3, 5, 8}) {
    const auto polygons = MergeConvex(circle, Triangulate(circle), limit);
    int64_t area = 0;
    for (const auto& p : polygons) {
      EXPECT_LE(p.count, limit);
      EXPECT_TRUE(IsValidPolygon(p));
      area += TwiceArea(p.Vertices());
    }
    EXPECT_EQ(area, TwiceArea(circle));
    if (limit == 8) {
      EXPECT_LE(polygons.size(), 3u);
    }
  }
}

TEST(BodiesShapes, BoxTwoDRefusesDegenerateOrFoldedPolygons) {
  ConvexPolygon p;
  p.count = 3;
  p.v[0] = {0, 0};
  p.v[1] = {1, 0};
  p.v[2] = {2, 0};  // collinear
  EXPECT_FALSE(IsValidPolygon(p));
  p.v[2] = {0, 1};
  EXPECT_TRUE(IsValidPolygon(p));
  std::swap(p.v[1], p.v[2]);  // clockwise
  EXPECT_FALSE(IsValidPolygon(p));
}

// [SECTION] Pieces

TEST(BodiesShapes, ASquarePieceIsOneSquare) {
  const Mask m = Filled(6, 6);
  const auto polygons = Decompose(m.View());
  ASSERT_EQ(polygons.size(), 1u);
  EXPECT_EQ(polygons[0].count, 4);
  EXPECT_EQ(TwiceArea(polygons[0].Vertices()), 72);
  ExpectGoodPolygons(m, polygons);
}

TEST(BodiesShapes, AnLPieceIsTwoPolygonsOfExactlyItsArea) {
  const Mask m = MaskFrom({
      "##....",
      "##....",
      "##....",
      "##....",
      "######",
      "######",
  });
  const auto polygons = Decompose(m.View());
  EXPECT_EQ(polygons.size(), 2u);
  EXPECT_EQ(test::TwiceAreaOf(polygons), 2 * test::CountCells(m, kRigid));
  ExpectGoodPolygons(m, polygons);
}

TEST(BodiesShapes, ARingKeepsItsHole) {
  Mask m = Filled(12, 10);
  for (int y = 3; y < 7; ++y) {
    for (int x = 3; x < 9; ++x) m.At(x, y) = 0;
  }
  const auto polygons = Decompose(m.View());
  EXPECT_EQ(test::TwiceAreaOf(polygons), 2 * test::CountCells(m, kRigid));
  ExpectGoodPolygons(m, polygons);
  for (const auto& p : polygons) EXPECT_FALSE(test::Inside(p, 6.0, 5.0));  // the hole is empty
}

TEST(BodiesShapes, TwoHolesAndAPocketAreKept) {
  const Mask m = MaskFrom({
      ".#########",
      "#.##....##",
      "####....##",
      "####.#####",
      "#...######",
      "##########",
  });
  const auto polygons = Decompose(m.View());
  ExpectGoodPolygons(m, polygons);
  for (const auto& p : polygons) {
    EXPECT_FALSE(test::Inside(p, 1.5, 1.5));  // the pocket
    EXPECT_FALSE(test::Inside(p, 6.5, 1.5));
    EXPECT_FALSE(test::Inside(p, 2.5, 4.5));
  }
}

TEST(BodiesShapes, AStaircaseDiagonalBecomesAFewSlantedPolygons) {
  Mask m(24, 24);
  for (int x = 0; x < 24; ++x) {
    for (int y = x; y < std::min(24, x + 4); ++y) m.At(x, y) = kRigid;  // a band 4 cells deep
  }
  const auto polygons = Decompose(m.View());
  ExpectGoodPolygons(m, polygons);
  EXPECT_LE(polygons.size(), 4u);
}

TEST(BodiesShapes, AOneCellWideLineStaysAThinRectangle) {
  for (int length : {2, 3, 10, 40}) {
    Mask m(length, 1);
    for (auto& f : m.flags) f = kRigid;
    const auto polygons = Decompose(m.View());
    ASSERT_EQ(polygons.size(), 1u) << length;
    EXPECT_EQ(TwiceArea(polygons[0].Vertices()), 2 * length);
    ExpectGoodPolygons(m, polygons);
  }
  Mask column(1, 17);
  for (auto& f : column.flags) f = kRigid;
  ExpectGoodPolygons(column, Decompose(column.View()));
}

TEST(BodiesShapes, ACellAloneIsAUnitSquare) {
  const Mask m = MaskFrom({"#"});
  const auto polygons = Decompose(m.View());
  ASSERT_EQ(polygons.size(), 1u);
  EXPECT_EQ(TwiceArea(polygons[0].Vertices()), 2);
}

/// A blob of overlapping discs, the largest piece of it alone in its box.
Mask Blob(uint32_t seed) {
  std::mt19937 random(seed);
  Mask m(48, 48);
  for (int disc = 0; disc < 9; ++disc) {
    const int cx = 10 + static_cast<int>(random() % 28), cy = 10 + static_cast<int>(random() % 28);
    const int r = 2 + static_cast<int>(random() % 7);
    for (int y = 0; y < m.height; ++y) {
      for (int x = 0; x < m.width; ++x) {
        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) m.At(x, y) = kRigid;
      }
    }
  }
  for (int bite = 0; bite < 60; ++bite) {  // ragged edges and pinholes
    m.At(static_cast<int>(random() % 48), static_cast<int>(random() % 48)) ^= kRigid;
  }
  const Pieces pieces = FindPieces(m.View());
  const auto largest = std::max_element(
      pieces.pieces.begin(), pieces.pieces.end(),
      [](const Piece& a, const Piece& b) { return a.cells.size() < b.cells.size(); });
  return PieceMask(*largest);
}

TEST(BodiesShapes, RandomBlobsBecomeValidPolygonsCoveringTheirCells) {
  for (uint32_t seed = 1; seed <= 40; ++seed) {
    SCOPED_TRACE(seed);
    const Mask m = Blob(seed);
    const auto polygons = Decompose(m.View());
    ExpectGoodPolygons(m, polygons);
    EXPECT_LE(polygons.size(), static_cast<size_t>(test::CountCells(m, kRigid)) / 4 + 4);
  }
}

TEST(BodiesShapes, EveryPieceOfRandomNoiseBecomesValidPolygonsThatDoNotOverlap) {
  // Salt and pepper: the most ragged pieces there are, with pockets, holes and corner contacts.
  int pieces = 0;
  for (uint32_t seed = 1; seed <= 200; ++seed) {
    std::mt19937 random(seed);
    Mask m(8 + static_cast<int>(random() % 40), 8 + static_cast<int>(random() % 40));
    const uint32_t fill = 30 + random() % 50;
    for (auto& f : m.flags) f = random() % 100 < fill ? kRigid : 0;
    for (const Piece& piece : FindPieces(m.View()).pieces) {
      SCOPED_TRACE(testing::Message()
                   << "seed " << seed << " piece at " << piece.x0 << "," << piece.y0);
      const Mask cut = PieceMask(piece);
      const auto polygons = Decompose(cut.View());
      ASSERT_FALSE(polygons.empty());
      for (const auto& p : polygons) ASSERT_TRUE(IsValidPolygon(p));
      const double area = 0.5 * static_cast<double>(test::TwiceAreaOf(polygons));
      EXPECT_LE(std::abs(area - static_cast<double>(piece.cells.size())),
                ShapeOptions{}.tolerance * Perimeter(cut));
      EXPECT_EQ(test::Sample(cut, polygons).overlapped, 0);
      ++pieces;
    }
  }
  EXPECT_GT(pieces, 1000);
}

TEST(BodiesShapes, DecomposingTheSamePieceTwiceGivesTheSamePolygons) {
  const Mask m = Blob(7);
  const auto a = Decompose(m.View()), b = Decompose(m.View());
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].count, b[i].count);
    EXPECT_TRUE(std::equal(a[i].v.begin(), a[i].v.end(), b[i].v.begin()));
  }
}

// [SECTION] Static chains

TEST(BodiesShapes, AFloorAcrossTwoChunksIsTwoChainsMeetingEndToEndWithEachOthersGhosts) {
  Mask m(16, 8);
  for (int y = 5; y < 8; ++y) {
    for (int x = 0; x < 16; ++x) m.At(x, y) = kSolid;
  }
  const auto left = ChunkChains(m.View(), kSolid, 0, 0, 8, 0.9f);
  const auto right = ChunkChains(m.View(), kSolid, 1, 0, 8, 0.9f);
  ASSERT_EQ(left.size(), 1u);
  ASSERT_EQ(right.size(), 1u);
  const Chain& a = left[0];
  const Chain& b = right[0];
  EXPECT_FALSE(a.closed);
  EXPECT_FALSE(b.closed);
  // The outline runs with the solid on its left: along the top from left to right, along the
  // bottom from right to left; each chunk's chain ends where the other's begins.
  EXPECT_EQ(a.points.back(), (Point{8, 5}));
  EXPECT_EQ(b.points.front(), (Point{8, 5}));
  EXPECT_EQ(b.points.back(), (Point{8, 8}));
  EXPECT_EQ(a.points.front(), (Point{8, 8}));
  // Each ghost is a step from the end towards the neighbour's next point.
  EXPECT_EQ(b.points[1], (Point{16, 5}));
  EXPECT_EQ(a.next, (Point{9, 5}));
  EXPECT_EQ(a.points[a.points.size() - 2], (Point{0, 5}));
  EXPECT_EQ(b.prev, (Point{7, 5}));
  EXPECT_EQ(a.points[1], (Point{0, 8}));
  EXPECT_EQ(b.next, (Point{7, 8}));
  EXPECT_EQ(b.points[b.points.size() - 2], (Point{16, 8}));
  EXPECT_EQ(a.prev, (Point{9, 8}));
  // Nothing runs down the seam between them.
  for (const Chain* c : {&a, &b}) {
    for (size_t i = 0; i + 1 < c->points.size(); ++i) {
      EXPECT_FALSE(c->points[i].x == 8 && c->points[i + 1].x == 8);
    }
  }
}

TEST(BodiesShapes, ALongChainIsCutIntoPiecesThatJoinEndToEndAndChangeOnlyWhereItDoes) {
  // A ragged line 400 cells long, as a pile's top is.
  Chain line;
  for (int x = 0; x <= 400; x += 2) line.points.push_back({x, 50 + (x * 7 / 2) % 5});
  line.prev = {-1, 50}, line.next = {401, 50};
  const std::vector<Chain> pieces = CutChains({line});
  ASSERT_GT(pieces.size(), 10u);
  std::vector<Point> joined = pieces[0].points;
  for (size_t k = 0; k < pieces.size(); ++k) {
    const Chain& p = pieces[k];
    EXPECT_FALSE(p.closed);
    ASSERT_GE(p.points.size(), 2u);
    EXPECT_LE(p.points.size(), 17u) << "at most 16 edges";
    if (k == 0) continue;
    const Chain& q = pieces[k - 1];
    ASSERT_EQ(p.points.front(), q.points.back()) << "end to end";
    EXPECT_EQ(p.prev, q.points[q.points.size() - 2]) << "the ghosts are the vertices beside";
    EXPECT_EQ(q.next, p.points[1]);
    joined.insert(joined.end(), p.points.begin() + 1, p.points.end());
  }
  EXPECT_EQ(joined, line.points);
  EXPECT_EQ(pieces.front().prev, line.prev);
  EXPECT_EQ(pieces.back().next, line.next);

  // A grain more in the middle changes the pieces round it, not the others.
  Chain grown = line;
  grown.points[100].y -= 3;
  const std::vector<Chain> after = CutChains({grown});
  size_t kept = 0;
  for (const Chain& p : after) kept += std::count(pieces.begin(), pieces.end(), p);
  EXPECT_GE(kept + 3, pieces.size());
  EXPECT_LE(kept, pieces.size() - 1);

  // A loop is cut at its cut points too, and a small one stays whole.
  Chain loop;
  loop.closed = true;
  for (int x = 0; x < 100; x += 2) loop.points.push_back({x, (x * 7 / 2) % 5});
  for (int x = 100; x > 0; x -= 2) loop.points.push_back({x, 40 + (x * 7 / 2) % 5});
  const std::vector<Chain> round = CutChains({loop});
  ASSERT_GT(round.size(), 2u);
  for (size_t k = 0; k < round.size(); ++k) {
    EXPECT_FALSE(round[k].closed);
    EXPECT_EQ(round[k].points.back(), round[(k + 1) % round.size()].points.front());
  }
  Chain small;
  small.closed = true;
  small.points = {{0, 0}, {0, 4}, {4, 4}, {4, 0}};
  EXPECT_EQ(CutChains({small}), std::vector<Chain>{small});
  EXPECT_EQ(CutChains({Chain{}}), std::vector<Chain>{Chain{}}) << "an empty chain, as it was";
}

TEST(BodiesShapes, AnIslandInsideAChunkIsOneClosedChain) {
  Mask m(16, 16);
  for (int y = 2; y < 6; ++y) {
    for (int x = 2; x < 6; ++x) m.At(x, y) = kSolid;
  }
  const auto chains = ChunkChains(m.View(), kSolid, 0, 0, 8, 0.9f);
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_TRUE(chains[0].closed);
  EXPECT_EQ(chains[0].points.size(), 4u);
  EXPECT_EQ(TwiceArea(chains[0].points), 32);
  EXPECT_TRUE(ChunkChains(m.View(), kSolid, 1, 1, 8, 0.9f).empty());
}

TEST(BodiesShapes, EveryOutlineEdgeBelongsToExactlyOneChunksChains) {
  // A blob of solid over a 3x3 grid of chunks: the chains of all chunks together run the
  // whole outline, each stretch once.
  Mask m = Blob(11);
  for (auto& f : m.flags) f = f ? kSolid : 0;
  const int size = 8;
  int64_t total = 0;
  for (int cy = 0; cy * size < m.height; ++cy) {
    for (int cx = 0; cx * size < m.width; ++cx) {
      for (const Chain& c : ChunkChains(m.View(), kSolid, cx, cy, size, 0.0f)) {
        for (size_t i = 0; i + 1 < c.points.size(); ++i) {
          total += std::abs(c.points[i + 1].x - c.points[i].x) +
                   std::abs(c.points[i + 1].y - c.points[i].y);
        }
        if (c.closed) {
          total += std::abs(c.points.front().x - c.points.back().x) +
                   std::abs(c.points.front().y - c.points.back().y);
        }
      }
    }
  }
  Mask rigid = m;
  for (auto& f : rigid.flags) f = f ? kRigid : 0;
  EXPECT_EQ(total, Perimeter(rigid));
}

TEST(BodiesShapes, ChunksOfEverySizeRunEveryEdgeOfNoiseOnceWhateverElseTheCellsHold) {
  // Noise from sparse to nearly full, other flags set at random beside the solid one, and chunks
  // narrower and wider than 64 cells and not dividing the mask: the chains still run each edge
  // of the solid cells' outline once, none missed where a chunk's corners are skipped.
  std::mt19937 random(5);
  for (const int size : {5, 8, 63, 64, 65, 70}) {
    for (const int percent : {10, 50, 90}) {
      Mask m(151, 97);
      for (auto& f : m.flags) {
        f = static_cast<uint8_t>(static_cast<int>(random() % 100) < percent ? kSolid : 0);
        if (random() % 3 == 0) f |= kRigid | kAnchor;
      }
      int64_t total = 0;
      for (int cy = 0; cy * size < m.height; ++cy) {
        for (int cx = 0; cx * size < m.width; ++cx) {
          for (const Chain& c : ChunkChains(m.View(), kSolid, cx, cy, size, 0.0f)) {
            const size_t n = c.points.size();
            for (size_t i = 0; i + 1 < n + (c.closed ? 1 : 0); ++i) {
              const Point a = c.points[i], b = c.points[(i + 1) % n];
              total += std::abs(b.x - a.x) + std::abs(b.y - a.y);
            }
          }
        }
      }
      Mask solid = m;
      for (auto& f : solid.flags) f = (f & kSolid) ? kRigid : 0;
      EXPECT_EQ(total, Perimeter(solid)) << "chunks of " << size << ", " << percent << " % full";
    }
  }
}

TEST(BodiesShapes, ChunksTracedWithASharedCacheHaveTheChainsTheyHaveAlone) {
  // UpdateStatic traces a chunk's neighbours with it, and they share the runs each traces for
  // the others' ghost vertices: in any order, every chunk's chains, ghosts and all, are those it
  // has when traced alone.
  std::mt19937 random(11);
  for (const int percent : {20, 50, 80}) {
    Mask m(130, 90);
    for (auto& f : m.flags)
      f = static_cast<uint8_t>(static_cast<int>(random() % 100) < percent ? kSolid : 0);
    const int size = 16, cw = (m.width + size - 1) / size, ch = (m.height + size - 1) / size;
    std::vector<std::pair<int, int>> order;
    for (int cy = 0; cy < ch; ++cy)
      for (int cx = 0; cx < cw; ++cx) order.emplace_back(cx, cy);
    std::shuffle(order.begin(), order.end(), random);
    RunCache cache;
    int open = 0;
    for (const auto& [cx, cy] : order) {
      const auto alone = ChunkChains(m.View(), kSolid, cx, cy, size, 0.9f);
      EXPECT_EQ(ChunkChains(m.View(), kSolid, cx, cy, size, 0.9f, &cache), alone)
          << "chunk " << cx << ", " << cy << " of noise at " << percent << "%";
      for (const Chain& c : alone) open += c.closed ? 0 : 1;
    }
    EXPECT_GT(open, 0);
    EXPECT_FALSE(cache.runs.empty());
  }
}

}  // namespace
}  // namespace sandfall::bodies
