// Where the world is drawn: fitted to the window as large as it goes, zoomed in and out (below
// 1:1 too), back to the fit with 0, and window pixels mapped to the cells under them.
#include "view.h"

#include <gtest/gtest.h>

namespace sandfall::app {
namespace {

TEST(View, ASmallWorldIsFittedAtAWholeScaleAsLargeAsGoes) {
  // The 240x360 hourglass in a 1280x1024 window's canvas: twice its size, not a stamp.
  EXPECT_EQ(FitScale(1030, 940, 240, 360), 2.0f);
  EXPECT_EQ(FitScale(710, 640, 600, 600), 1.0f);
  EXPECT_EQ(FitScale(2000, 1000, 100, 100), 10.0f);
}

TEST(View, AWorldLargerThanTheWindowIsScaledDownToShowAllOfIt) {
  const float s = FitScale(734, 624, 1500, 1000);
  EXPECT_LT(s, 1.0f);
  EXPECT_LE(1500 * s, 734.0f);
  EXPECT_LE(1000 * s, 624.0f);
  EXPECT_GT(1500 * s, 730.0f) << "as large as fits";
}

TEST(View, AWorldThatFitsOneToOneIsFittedAtAWholeScaleWhateverTheWindow) {
  // 1.9x would fit: the cells stay sharp squares of one pixel rather than blurred 1.9 px ones.
  EXPECT_EQ(FitScale(1140, 1140, 600, 600), 1.0f);
  // The 600x600 world in the canvases of a 1200x860 and a 1500x950 window: one rule for both.
  EXPECT_EQ(FitScale(942, 768, 600, 600), 1.0f);
  EXPECT_EQ(FitScale(1242, 858, 600, 600), 1.0f);
  EXPECT_EQ(FitScale(1250, 1210, 600, 600), 2.0f);
}

TEST(View, ZoomingInFromTheFitGoesByWholeScales) {
  View v;
  v.Layout(Box{250, 0, 710, 640}, 600, 600);
  ASSERT_EQ(v.scale, 1.0f);
  for (float want : {2.0f, 3.0f, 4.0f, 6.0f}) {
    v.ZoomIn();
    EXPECT_EQ(v.scale, want);
  }
}

TEST(View, LayoutCentresTheFittedWorldInTheCanvas) {
  View v;
  v.Layout(Box{250, 0, 710, 640}, 300, 200);
  EXPECT_EQ(v.scale, 2.0f);
  EXPECT_EQ(v.world.w, 600);
  EXPECT_EQ(v.world.h, 400);
  EXPECT_EQ(v.world.x, 250 + (710 - 600) / 2);
  EXPECT_EQ(v.world.y, (640 - 400) / 2);
}

TEST(View, ResizingTheWindowRefitsUntilThePlayerZooms) {
  View v;
  v.Layout(Box{250, 0, 710, 640}, 300, 200);
  v.Layout(Box{250, 0, 1300, 900}, 300, 200);
  EXPECT_EQ(v.scale, 4.0f);
  v.ZoomIn();
  EXPECT_FALSE(v.fit);
  const float zoomed = v.scale;
  v.Layout(Box{250, 0, 500, 400}, 300, 200);
  EXPECT_EQ(v.scale, zoomed) << "the player's zoom stays";
  v.FitToCanvas();
  EXPECT_TRUE(v.fit);
  EXPECT_EQ(v.scale, FitScale(492, 392, 300, 200));
}

TEST(View, MinusZoomsOutBelowOneToOne) {
  View v;
  v.Layout(Box{250, 0, 710, 640}, 600, 600);
  ASSERT_EQ(v.scale, 1.0f);
  v.ZoomOut();
  EXPECT_LT(v.scale, 1.0f);
  const float half = v.scale;
  v.ZoomOut();
  EXPECT_LT(v.scale, half);
  for (int i = 0; i < 30; ++i) v.ZoomOut();
  EXPECT_GT(v.scale, 0.0f) << "it stops at the smallest level";
  for (int i = 0; i < 60; ++i) v.ZoomIn();
  EXPECT_EQ(v.scale, 32.0f) << "and at the largest";
}

TEST(View, ZoomingFromTheFitStepsThroughTheFit) {
  View v;
  v.Layout(Box{250, 0, 710, 640}, 1500, 1000);  // fits at about 0.47
  const float fit = v.scale;
  v.ZoomIn();
  v.ZoomOut();
  EXPECT_FLOAT_EQ(v.scale, fit);
}

TEST(View, ZoomAtKeepsTheCellUnderTheMouse) {
  View v;
  v.Layout(Box{250, 0, 710, 640}, 300, 200);
  int x0, y0;
  v.CellAt(400, 300, x0, y0);
  v.ZoomAt(2, 400, 300);
  int x1, y1;
  v.CellAt(400, 300, x1, y1);
  EXPECT_EQ(x0, x1);
  EXPECT_EQ(y0, y1);
}

TEST(View, CellAtIsTheInverseOfScreenPositions) {
  View v;
  v.Layout(Box{250, 0, 710, 640}, 1500, 1000);
  int x, y;
  v.CellAt(v.ScreenX(700.5f), v.ScreenY(321.5f), x, y);
  EXPECT_EQ(x, 700);
  EXPECT_EQ(y, 321);
  v.CellAt(v.world.x - 5, v.world.y - 5, x, y);
  EXPECT_LT(x, 0);
  EXPECT_LT(y, 0);
}

TEST(View, EachViewsKeyShowsItAndPressedAgainGoesBackToTheMaterials) {
  View v;
  EXPECT_EQ(v.look, Look::kMaterials);
  v.Toggle(Look::kAir);
  EXPECT_EQ(v.look, Look::kAir);
  v.Toggle(Look::kElectric);
  EXPECT_EQ(v.look, Look::kElectric) << "another view's key goes straight to it";
  v.Toggle(Look::kElectric);
  EXPECT_EQ(v.look, Look::kMaterials);
  EXPECT_STREQ(LookName(Look::kAir), "air view");
}

}  // namespace
}  // namespace sandfall::app
