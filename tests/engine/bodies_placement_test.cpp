// Placement: a body's cells land in the grid one to one at any position and angle, near where
// the body's shape puts them.
#include "bodies/placement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <set>

namespace sandfall::bodies {
namespace {

std::vector<Point> Rectangle(int w, int h) {
  std::vector<Point> cells;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) cells.push_back({x, y});
  }
  return cells;
}

/// The pose that turns a w x h body by `angle` about its centre, held at (cx, cy).
Pose TurnedAbout(float cx, float cy, int w, int h, float angle) {
  const float c = std::cos(angle), s = std::sin(angle);
  const float hx = 0.5f * static_cast<float>(w), hy = 0.5f * static_cast<float>(h);
  return {cx - (c * hx - s * hy), cy - (s * hx + c * hy), angle};
}

size_t Distinct(const std::vector<Point>& cells) {
  std::set<std::pair<int, int>> seen;
  for (Point p : cells) seen.insert({p.x, p.y});
  return seen.size();
}

/// Empty grid cells whose four side neighbours are all taken: holes a player would see.
int Holes(const std::vector<Point>& cells) {
  std::set<std::pair<int, int>> taken;
  for (Point p : cells) taken.insert({p.x, p.y});
  std::set<std::pair<int, int>> holes;
  for (Point p : cells) {
    for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int x = p.x + dx, y = p.y + dy;
      if (taken.count({x, y})) continue;
      if (taken.count({x + 1, y}) && taken.count({x - 1, y}) && taken.count({x, y + 1}) &&
          taken.count({x, y - 1})) {
        holes.insert({x, y});
      }
    }
  }
  return static_cast<int>(holes.size());
}

TEST(BodiesPlacement, ABodyAtAWholeCellPositionLandsAsItIs) {
  const auto cells = Rectangle(5, 3);
  const auto placed = PlaceCells(cells, {10.0f, 20.0f, 0.0f});
  ASSERT_EQ(placed.size(), cells.size());
  for (size_t k = 0; k < cells.size(); ++k) {
    EXPECT_EQ(placed[k], (Point{cells[k].x + 10, cells[k].y + 20}));
  }
}

TEST(BodiesPlacement, ABodyTurnedARightAngleLandsExactlyTurned) {
  const auto cells = Rectangle(6, 2);
  // A quarter turn takes body (x, y) to (-y, x): the cell [x, x+1] x [y, y+1] to
  // [-y-1, -y] x [x, x+1].
  const auto placed = PlaceCells(cells, {30.0f, 30.0f, std::numbers::pi_v<float> / 2});
  for (size_t k = 0; k < cells.size(); ++k) {
    EXPECT_EQ(placed[k], (Point{30 - cells[k].y - 1, 30 + cells[k].x}));
  }
}

TEST(BodiesPlacement, ABeamTurningThroughAFullCircleKeepsEveryCellOnceAndNearItsPlace) {
  const int w = 20, h = 7;
  const auto cells = Rectangle(w, h);
  const int steps = 720;  // half a degree a step
  int outside = 0, far = 0, total = 0, holes = 0;
  float worst = 0.0f;
  for (int i = 0; i <= steps; ++i) {
    SCOPED_TRACE(i);
    const float angle = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / steps;
    const Pose pose = TurnedAbout(50.3f, 40.6f, w, h, angle);
    const auto placed = PlaceCells(cells, pose);
    ASSERT_EQ(placed.size(), cells.size());
    ASSERT_EQ(Distinct(placed), cells.size()) << "two cells share a grid cell";
    const float c = std::cos(angle), s = std::sin(angle);
    for (size_t k = 0; k < cells.size(); ++k) {
      float x = 0, y = 0;
      CellCentre(cells[k], pose, x, y);
      const float dx = static_cast<float>(placed[k].x) + 0.5f - x;
      const float dy = static_cast<float>(placed[k].y) + 0.5f - y;
      const float d = std::sqrt(dx * dx + dy * dy);
      worst = std::max(worst, d);
      far += d > 1.0f;
      ++total;
      // Is the grid cell's centre inside the turned beam, give or take a little over half a
      // cell? (The shears' roundings put one of the 100,940 placed here a few hundredths of a
      // cell further out.)
      const float gx = static_cast<float>(placed[k].x) + 0.5f - pose.x;
      const float gy = static_cast<float>(placed[k].y) + 0.5f - pose.y;
      const float bx = c * gx + s * gy, by = -s * gx + c * gy;
      outside += bx < -0.55f || by < -0.55f || bx > w + 0.55f || by > h + 0.55f;
    }
    holes += Holes(placed);
  }
  // The shears' roundings move about one cell in 500 more than a cell from where its centre
  // lands, none more than sqrt(5) / 2, and the beam keeps its outline with no hole in it.
  EXPECT_LE(worst, 1.119f);
  EXPECT_LE(far, total / 400);
  EXPECT_EQ(outside, 0);
  EXPECT_EQ(holes, 0);
}

TEST(BodiesPlacement, AnIrregularBodyTurningKeepsItsCellCount) {
  std::vector<Point> cells;  // an L with a hole
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 12; ++x) {
      const bool arm = x < 4 || y >= 8;
      const bool hole = x == 1 && y >= 2 && y < 6;
      if (arm && !hole) cells.push_back({x, y});
    }
  }
  for (int i = 0; i < 100; ++i) {
    const float angle = 0.063f * static_cast<float>(i);
    const auto placed = PlaceCells(cells, {7.7f + 0.31f * i, 3.2f, angle});
    ASSERT_EQ(Distinct(placed), cells.size()) << i;
    EXPECT_LE(Holes(placed), 4) << i;  // its own slot, four cells long
  }
}

TEST(BodiesPlacement, ABodyMovedWithoutTurningKeepsItsShape) {
  std::vector<Point> cells = Rectangle(9, 4);
  cells.push_back({4, 4});  // a knob below, so that the shape is not symmetric
  // Fractions of a cell from nearly none to nearly one, past the middle where each cell is as
  // near to two grid cells.
  for (const float f : {0.0f, 0.2f, 0.45f, 0.55f, 0.8f, 0.99f}) {
    for (const float g : {0.0f, 0.3f, 0.6f, 0.95f}) {
      SCOPED_TRACE(testing::Message() << f << ", " << g);
      const Pose pose{40.0f + f, 25.0f + g, 0.0f};
      const auto placed = PlaceCells(cells, pose);
      ASSERT_EQ(placed.size(), cells.size());
      const Point shift{placed[0].x - cells[0].x, placed[0].y - cells[0].y};
      EXPECT_LE(std::abs(static_cast<float>(shift.x) - pose.x), 1.0f);
      EXPECT_LE(std::abs(static_cast<float>(shift.y) - pose.y), 1.0f);
      for (size_t k = 0; k < cells.size(); ++k) {
        EXPECT_EQ(placed[k], (Point{cells[k].x + shift.x, cells[k].y + shift.y})) << k;
      }
    }
  }
}

/// Random shapes of up to 16x16 cells: full rectangles, lines, scattered cells, an L, a ring.
std::vector<Point> RandomShape(std::mt19937& rng) {
  std::uniform_int_distribution<int> side(1, 16), kind(0, 4);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const int w = side(rng), h = kind(rng) == 1 ? 1 : side(rng), k = kind(rng);
  std::vector<Point> cells;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      bool keep = true;
      if (k == 2) keep = unit(rng) < 0.7f;
      if (k == 3) keep = x < w / 3 + 1 || y >= h - h / 3 - 1;
      if (k == 4) keep = x == 0 || y == 0 || x == w - 1 || y == h - 1;
      if (keep) cells.push_back({x, y});
    }
  }
  if (cells.empty()) cells.push_back({0, 0});
  return cells;
}

/// Random poses, with many of those where cells tie: whole and half cells, right angles.
Pose RandomPose(std::mt19937& rng) {
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::uniform_int_distribution<int> kind(0, 6), quarter(-8, 8);
  Pose pose{5.0f + 200.0f * unit(rng), 5.0f + 200.0f * unit(rng), 20.0f * (unit(rng) - 0.5f)};
  switch (kind(rng)) {
    case 0:
      pose.x = std::floor(pose.x), pose.y = std::floor(pose.y);
      break;
    case 1:
      pose.x = std::floor(pose.x) + 0.5f, pose.angle = 0.0f;
      break;
    case 2:
      pose.angle = static_cast<float>(quarter(rng)) * std::numbers::pi_v<float> / 4;
      break;
    case 3:
      pose.angle = 0.0f;
      break;
    case 4:
      pose.angle = 0.01f * (unit(rng) - 0.5f);
      break;
    case 5:
      pose.x -= 5.0f, pose.y -= 5.0f;
      break;  // about the grid's corner, either side
    default:
      break;
  }
  return pose;
}

TEST(BodiesPlacement, AnyShapeAtAnyPoseLandsOneToOneNearItsPlace) {
  std::mt19937 rng(17);
  float worst = 0.0f;
  for (int i = 0; i < 3000; ++i) {
    const auto cells = RandomShape(rng);
    const Pose pose = RandomPose(rng);
    SCOPED_TRACE(testing::Message() << "case " << i << ": " << cells.size() << " cells at ("
                                    << pose.x << ", " << pose.y << "), angle " << pose.angle);
    const auto placed = PlaceCells(cells, pose);
    ASSERT_EQ(placed.size(), cells.size());
    ASSERT_EQ(Distinct(placed), cells.size());
    for (size_t k = 0; k < cells.size(); ++k) {
      float x = 0, y = 0;
      CellCentre(cells[k], pose, x, y);
      const float dx = static_cast<float>(placed[k].x) + 0.5f - x;
      const float dy = static_cast<float>(placed[k].y) + 0.5f - y;
      worst = std::max(worst, std::sqrt(dx * dx + dy * dy));
    }
  }
  // Three roundings of at most half a cell: sqrt(5) / 2 at most.
  EXPECT_LE(worst, 1.119f);
}

TEST(BodiesPlacement, APlacementDoesNotDependOnTheBodiesPlacedBeforeIt) {
  const auto beam = Rectangle(20, 7), speck = Rectangle(2, 1);
  const Pose pose{17.25f, 9.5f, 0.7f};
  const auto first = PlaceCells(beam, pose);
  PlaceCells(speck, {3.9f, 80.2f, -2.0f});
  PlaceCells(Rectangle(40, 40), {300.1f, 2.7f, 1.1f});
  EXPECT_EQ(PlaceCells(beam, pose), first);
}

TEST(BodiesPlacement, TheSamePoseAlwaysGivesTheSameCells) {
  const auto cells = Rectangle(13, 5);
  const Pose pose{17.25f, 9.5f, 0.7f};
  EXPECT_EQ(PlaceCells(cells, pose), PlaceCells(cells, pose));
}

}  // namespace
}  // namespace sandfall::bodies
