// Pieces: which rigid cells hang together, what holds them up, and what becomes of them.
#include "bodies/pieces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "bodies_masks.h"

namespace sandfall::bodies {
namespace {

using test::MaskFrom;

TEST(BodiesPieces, CellsSideBySideAreOnePieceAndCellsTouchingAtACornerAreTwo) {
  const Mask m = MaskFrom({
      "..........",
      ".###......",
      ".###......",
      "....##....",
      "....##....",
      "..........",
  });
  const Pieces p = FindPieces(m.View());
  ASSERT_EQ(p.pieces.size(), 2u);
  EXPECT_EQ(p.pieces[0].cells.size(), 6u);
  EXPECT_EQ(p.pieces[1].cells.size(), 4u);
  EXPECT_EQ(p.label[static_cast<size_t>(1 * m.width + 1)], 0);
  EXPECT_EQ(p.label[static_cast<size_t>(3 * m.width + 4)], 1);
  EXPECT_EQ(p.label[0], -1);
}

TEST(BodiesPieces, APieceInTheAirIsLooseWithItsCellsAndBoundingBox) {
  const Mask m = MaskFrom({
      "........",
      "..####..",
      "..#.....",
      "........",
  });
  const Pieces p = FindPieces(m.View());
  ASSERT_EQ(p.pieces.size(), 1u);
  const Piece& piece = p.pieces[0];
  EXPECT_FALSE(piece.anchored);
  EXPECT_EQ(piece.fate, Fate::kLoose);
  EXPECT_EQ(piece.x0, 2);
  EXPECT_EQ(piece.y0, 1);
  EXPECT_EQ(piece.x1, 5);
  EXPECT_EQ(piece.y1, 2);
  ASSERT_EQ(piece.cells.size(), 5u);
  EXPECT_EQ(piece.cells.front(), (Point{2, 1}));  // in row order
  EXPECT_EQ(piece.cells.back(), (Point{2, 2}));
}

TEST(BodiesPieces, ABeamOnAPillarOfWallIsHeldUpAndFallsOnceThePillarIsGone) {
  std::vector<std::string> rows = {
      "............", "..########..", "......A.....", "......A.....", "............",
  };
  auto held = FindPieces(MaskFrom(rows).View());
  ASSERT_EQ(held.pieces.size(), 1u);
  EXPECT_TRUE(held.pieces[0].anchored);
  EXPECT_EQ(held.pieces[0].fate, Fate::kAnchored);

  rows[2][6] = '.';  // the top of the pillar burns away
  auto cut = FindPieces(MaskFrom(rows).View());
  ASSERT_EQ(cut.pieces.size(), 1u);
  EXPECT_FALSE(cut.pieces[0].anchored);
  EXPECT_EQ(cut.pieces[0].fate, Fate::kLoose);
}

TEST(BodiesPieces, AnAnchorTouchingOnlyAtACornerHoldsNothingUp) {
  const Mask m = MaskFrom({
      "......",
      ".###..",
      "....A.",
      "......",
  });
  EXPECT_FALSE(FindPieces(m.View()).pieces.at(0).anchored);
}

TEST(BodiesPieces, APieceOnTheFloorOrAgainstASideIsHeldUpByTheEdgeUnlessTheEdgeIsNoAnchor) {
  const Mask floor = MaskFrom({
      "......",
      "......",
      ".###..",
  });
  const Mask side = MaskFrom({
      "......",
      "###...",
      "......",
  });
  EXPECT_TRUE(FindPieces(floor.View()).pieces.at(0).anchored);
  EXPECT_TRUE(FindPieces(side.View()).pieces.at(0).anchored);
  PieceLimits free_edges;
  free_edges.edges_anchor = false;
  EXPECT_FALSE(FindPieces(floor.View(), free_edges).pieces.at(0).anchored);
  EXPECT_EQ(FindPieces(side.View(), free_edges).pieces.at(0).fate, Fate::kCrumbles);
}

TEST(BodiesPieces, TinyLoosePiecesCrumbleAndOversizedOnesStayFixed) {
  const Mask m = MaskFrom({
      "...............",
      ".##.......###..",
      "..........###..",
      ".#########.....",
      "...............",
  });
  PieceLimits limits;
  limits.min_cells = 3;
  limits.max_cells = 6;
  limits.max_side = 8;
  const Pieces p = FindPieces(m.View(), limits);
  ASSERT_EQ(p.pieces.size(), 3u);
  EXPECT_EQ(p.pieces[0].fate, Fate::kCrumbles);  // 2 cells
  EXPECT_EQ(p.pieces[1].fate, Fate::kLoose);     // 6 cells, 3 x 2
  EXPECT_EQ(p.pieces[2].fate, Fate::kTooLarge);  // 9 cells, 9 wide

  limits.max_cells = 5;
  EXPECT_EQ(FindPieces(m.View(), limits).pieces[1].fate, Fate::kTooLarge);
}

TEST(BodiesPieces, AnAnchoredPieceStaysWhateverItsSize) {
  const Mask m = MaskFrom({
      "....",
      ".#A.",
      "....",
  });
  PieceLimits limits;
  limits.min_cells = 4;
  EXPECT_EQ(FindPieces(m.View(), limits).pieces.at(0).fate, Fate::kAnchored);
}

TEST(BodiesPieces, SparsePartsFindTheSamePartsAsTheMaskHoweverFarApartTheCellsAre) {
  // Indices into a grid 8200 wide (rows with a border): a 2x2 square and an L at the top left,
  // cells touching at a corner, and a cell 8000 rows and columns away.
  const std::ptrdiff_t stride = 8200;
  auto at = [&](std::ptrdiff_t x, std::ptrdiff_t y) { return y * stride + x; };
  std::vector<std::ptrdiff_t> cells = {at(1, 1),      at(2, 1), at(1, 2), at(2, 2),  // the square
                                       at(5, 1),      at(5, 2), at(6, 2),            // the L
                                       at(8, 3),      at(9, 4),  // two cells at a corner: two parts
                                       at(8001, 8001)};
  std::sort(cells.begin(), cells.end());
  const std::vector<std::vector<size_t>> parts = SparseParts(cells, stride);
  ASSERT_EQ(parts.size(), 5u);
  auto indices = [&](const std::vector<size_t>& part) {
    std::vector<std::ptrdiff_t> out;
    for (const size_t k : part) out.push_back(cells[k]);
    return out;
  };
  EXPECT_EQ(indices(parts[0]),
            (std::vector<std::ptrdiff_t>{at(1, 1), at(2, 1), at(1, 2), at(2, 2)}));
  EXPECT_EQ(indices(parts[1]), (std::vector<std::ptrdiff_t>{at(5, 1), at(5, 2), at(6, 2)}));
  EXPECT_EQ(indices(parts[2]), (std::vector<std::ptrdiff_t>{at(8, 3)}));
  EXPECT_EQ(indices(parts[3]), (std::vector<std::ptrdiff_t>{at(9, 4)}));
  EXPECT_EQ(indices(parts[4]), (std::vector<std::ptrdiff_t>{at(8001, 8001)}));
  EXPECT_TRUE(SparseParts({}, stride).empty());
}

TEST(BodiesPieces, APieceMaskHoldsThePieceAloneInItsBoundingBox) {
  const Mask m = MaskFrom({
      ".......",
      ".##.#..",
      "..###..",
      ".......",
  });
  const Pieces p = FindPieces(m.View());
  ASSERT_EQ(p.pieces.size(), 1u);
  const Mask cut = PieceMask(p.pieces[0]);
  EXPECT_EQ(cut.width, 4);
  EXPECT_EQ(cut.height, 2);
  EXPECT_EQ(test::CountCells(cut, kRigid), 6);
  EXPECT_EQ(cut.At(0, 0), kRigid);
  EXPECT_EQ(cut.At(2, 0), 0);
  EXPECT_EQ(cut.At(3, 1), kRigid);
}

}  // namespace
}  // namespace sandfall::bodies
