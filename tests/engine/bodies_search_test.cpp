// Searches of the bodies' step: where a pushed cell goes, which cells hang together, which
// bodies' reaches are written back together, and the set a flood keeps.
#include "bodies/search.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "bodies/cell_set.h"

namespace sandfall::bodies {
namespace {

/// A grid drawn as rows of text, '.' empty and anything else full, searched from its 'o'
/// (full too), inside the whole grid unless `in` is given. Returns the cell found as (x, y),
/// or (-1, -1).
Point Nearest(const std::vector<std::string>& rows, const Box* in = nullptr) {
  const int w = static_cast<int>(rows[0].size()), h = static_cast<int>(rows.size());
  std::string cells;
  int ox = -1, oy = -1;
  for (int y = 0; y < h; ++y) {
    cells += rows[static_cast<size_t>(y)];
    const size_t at = rows[static_cast<size_t>(y)].find('o');
    if (at != std::string::npos) ox = static_cast<int>(at), oy = y;
  }
  const Box all{0, 0, w - 1, h - 1};
  const std::ptrdiff_t i = NearestEmpty(ox, oy, in ? *in : all, w, [&](std::ptrdiff_t n) {
    return cells[static_cast<size_t>(n)] == '.';
  });
  if (i < 0) return {-1, -1};
  return {static_cast<int32_t>(i % w), static_cast<int32_t>(i / w)};
}

TEST(BodiesSearch, APushedCellGoesToAnEmptyNeighbourBeforeAFartherCell) {
  EXPECT_EQ(Nearest({
                "......",
                ".####.",
                ".#o#..",
                ".##.#.",
                ".####.",
            }),
            (Point{3, 3}));  // the one empty cell of the first ring, at its bottom right
}

TEST(BodiesSearch, WithinARingTheTopRowComesFirstThenTheSidesLeftBeforeRightThenTheBottom) {
  // Every cell of the first ring empty: its top-left corner.
  EXPECT_EQ(Nearest({"...", ".o.", "..."}), (Point{0, 0}));
  // The top row full: the left side, then the right, before the bottom row.
  EXPECT_EQ(Nearest({"###", ".o.", "..."}), (Point{0, 1}));
  EXPECT_EQ(Nearest({"###", "#o.", "..."}), (Point{2, 1}));
  EXPECT_EQ(Nearest({"###", "#o#", "#.."}), (Point{1, 2}));
}

TEST(BodiesSearch, APushedCellLooksOnlyInsideItsBox) {
  const std::vector<std::string> row = {"..#o##.."};
  EXPECT_EQ(Nearest(row), (Point{1, 0}));
  // Kept to a box on its right, it finds the empty cell nearest it there; kept to the full
  // cells round it, none.
  const Box right{3, 0, 7, 0};
  EXPECT_EQ(Nearest(row, &right), (Point{6, 0}));
  const Box tight{2, 0, 5, 0};
  EXPECT_EQ(Nearest(row, &tight), (Point{-1, -1}));
}

TEST(BodiesSearch, AFullGridHasNoEmptyCell) {
  EXPECT_EQ(Nearest({"###", "#o#", "###"}), (Point{-1, -1}));
  EXPECT_EQ(Nearest({"o"}), (Point{-1, -1}));
}

TEST(BodiesSearch, CellsSideBySideAreOnePartAndCellsTouchingAtACornerAreTwo) {
  // Given out of row order: each part comes back in row order, the parts by their first cells.
  const std::vector<Point> cells = {{5, 5}, {1, 1}, {2, 1}, {4, 4}, {1, 2}, {5, 4}};
  const auto parts = ConnectedParts(cells);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0], (std::vector<size_t>{1, 2, 4}));
  EXPECT_EQ(parts[1], (std::vector<size_t>{3, 5, 0}));
  const std::vector<Point> corner = {{0, 0}, {1, 1}};
  EXPECT_EQ(ConnectedParts(corner).size(), 2u);
}

TEST(BodiesSearch, CellsOfTwoLabelsAreNeverInOnePart) {
  // A bar of four cells cracked between its second and third: two shards, lowest label first.
  const std::vector<Point> bar = {{0, 0}, {1, 0}, {2, 0}, {3, 0}};
  const std::vector<int32_t> shard = {7, 7, 2, 2};
  const auto parts = ConnectedParts(bar, shard);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0], (std::vector<size_t>{2, 3}));
  EXPECT_EQ(parts[1], (std::vector<size_t>{0, 1}));
}

TEST(BodiesSearch, BoxesThatOverlapThroughOthersAreOneGroup) {
  const std::vector<Box> boxes = {
      {20, 0, 29, 9},    // 0: meets 2, which meets 3
      {0, 0, 9, 9},      // 1: alone
      {25, 8, 40, 12},   // 2
      {40, 12, 44, 20},  // 3: shares one corner cell with 2
      {10, 0, 19, 9},    // 4: beside 1 and 0, touching neither
  };
  const auto groups = GroupOverlapping(boxes);
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0], (std::vector<size_t>{0, 2, 3}));
  EXPECT_EQ(groups[1], (std::vector<size_t>{1}));
  EXPECT_EQ(groups[2], (std::vector<size_t>{4}));
}

TEST(BodiesSearch, BoxesAboveOneAnotherInTheSameColumnsAreApartUnlessTheyMeet) {
  const std::vector<Box> boxes = {{0, 0, 9, 9}, {0, 10, 9, 19}, {5, 19, 6, 30}};
  const auto groups = GroupOverlapping(boxes);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0], (std::vector<size_t>{0}));
  EXPECT_EQ(groups[1], (std::vector<size_t>{1, 2}));
  EXPECT_TRUE(GroupOverlapping({}).empty());
}

TEST(CellSet, HoldsWhatAnOrderedSetHoldsThroughGrowthAndClears) {
  // Many cells (past several growths), in the order a flood meets them, with repeats; cleared
  // between rounds, as a flood's set is between floods.
  CellSet cells;
  for (int round = 0; round < 3; ++round) {
    std::set<std::ptrdiff_t> want;
    uint64_t r = 12345 + static_cast<uint64_t>(round);
    for (int k = 0; k < 20000; ++k) {
      r = r * 6364136223846793005ULL + 1442695040888963407ULL;
      const auto cell = static_cast<std::ptrdiff_t>((r >> 33) % 30000);
      EXPECT_EQ(cells.Insert(cell), want.insert(cell).second) << cell;
    }
    EXPECT_EQ(cells.size(), want.size());
    for (std::ptrdiff_t c = 0; c < 30000; ++c)
      ASSERT_EQ(cells.Contains(c), want.count(c) == 1) << c;
    cells.Clear();
    EXPECT_EQ(cells.size(), 0u);
    EXPECT_FALSE(cells.Contains(*want.begin()));
  }
}

}  // namespace
}  // namespace sandfall::bodies
