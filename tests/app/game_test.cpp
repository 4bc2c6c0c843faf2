// The game without its window: undo and redo take the step counter back with the world, the
// HUD's figures (moving and static cells, averaged timings), the hotbar and the eyedropper,
// and a new world of any size.
#include "game.h"

#include <gtest/gtest.h>

#include "grid.h"
#include "sandfall/io.h"
#include "sandfall/save.h"
#include "temp_dir.h"

namespace sandfall::app {
namespace {

PlayOptions Empty(int w = 120, int h = 80) {
  PlayOptions o;
  o.width = w, o.height = h;
  o.threads = 1;
  return o;
}

void Steps(Game& g, int n) {
  for (int i = 0; i < n; ++i) g.Step();
}

TEST(Game, UndoAndRedoTakeTheStepCounterBackWithTheWorld) {
  Game g(Empty());
  Steps(g, 10);
  ASSERT_EQ(g.ShownStep(), 10u);
  g.BeginStroke();
  g.StrokeTo(20, 10, 80, 10, false);
  Steps(g, 25);
  ASSERT_EQ(g.ShownStep(), 35u);
  ASSERT_GT(test::Count(*g.world, "sand"), 0);
  g.Undo();
  EXPECT_EQ(g.ShownStep(), 10u) << "the world as it was before the stroke, at its step";
  EXPECT_EQ(test::Count(*g.world, "sand"), 0);
  Steps(g, 5);
  EXPECT_EQ(g.ShownStep(), 15u) << "and it counts on from there";
  g.Redo();
  EXPECT_EQ(g.ShownStep(), 35u) << "redo brings back the world as it was undone, at its step";
  EXPECT_GT(test::Count(*g.world, "sand"), 0);
  g.Undo();
  EXPECT_EQ(g.ShownStep(), 15u) << "undoing the redo: back to where it was redone";
  EXPECT_EQ(test::Count(*g.world, "sand"), 0);
}

TEST(Game, UndoingSeveralEditsWalksBackThroughTheirSteps) {
  Game g(Empty());
  Steps(g, 3);
  g.Rect(0, 70, 119, 79, false);  // at step 3
  Steps(g, 4);
  g.FloodFill(5, 5, false);  // at step 7
  Steps(g, 6);
  g.Clear();  // at step 13
  Steps(g, 2);
  g.Undo();
  EXPECT_EQ(g.ShownStep(), 13u);
  g.Undo();
  EXPECT_EQ(g.ShownStep(), 7u);
  g.Undo();
  EXPECT_EQ(g.ShownStep(), 3u);
  g.Undo();  // nothing left: says so, changes nothing
  EXPECT_EQ(g.ShownStep(), 3u);
  g.Redo();
  g.Redo();
  EXPECT_EQ(g.ShownStep(), 13u);
}

TEST(Game, ASaveAfterUndoHoldsTheStepThePlayerSees) {
  test::TempDir dir;
  Game g(Empty());
  Steps(g, 8);
  g.Rect(10, 10, 30, 30, false);
  Steps(g, 20);
  g.Undo();
  ASSERT_EQ(g.ShownStep(), 8u);
  ASSERT_TRUE(g.Save(dir / "w.sand"));
  WorldDef def = DefaultWorldDef();
  def.materials = g.table;
  const World loaded = io::LoadWorld(dir / "w.sand", def);
  EXPECT_EQ(loaded.StepCount(), 8u);
  EXPECT_EQ(loaded.Hash(), g.world->Hash()) << "the same cells";
}

TEST(Game, ARecordingWithUndoReplaysToTheSameWorldHeadless) {
  test::TempDir dir;
  PlayOptions o = Empty();
  o.record = dir / "r.replay";
  Game g(o);
  Steps(g, 5);
  g.BeginStroke();
  g.StrokeTo(10, 5, 100, 5, false);
  Steps(g, 30);
  g.Undo();
  Steps(g, 10);
  g.Redo();
  Steps(g, 10);
  g.SaveRecording();
  io::Replay r = io::LoadReplay(dir / "r.replay", *g.table);
  WorldDef def = DefaultWorldDef();
  def.materials = g.table;
  World headless = io::ReplayWorld(r, dir / "r.replay", def);
  io::History history;
  io::ReplayPlayer player(r);
  while (!player.Done(headless)) {
    player.ApplyDue(headless, history);
    headless.Step();
  }
  player.ApplyDue(headless, history);
  EXPECT_EQ(headless.Hash(), g.world->Hash());
}

TEST(Game, ParticlesCountWhatMovesAndStaticCellsApart) {
  Game g(Empty());
  g.Rect(0, 70, 119, 79, false);  // the selected material: sand, a powder
  const int64_t sand = test::Count(*g.world, "sand");
  g.material = g.table->Find("wall");
  g.Rect(0, 0, 9, 9, false);
  g.material = g.table->Find("water");
  g.density = 1.0f;
  g.Rect(50, 0, 59, 9, false);
  g.material = g.table->Find("steam");
  g.Rect(70, 0, 74, 3, false);
  const Census c = CountCells(*g.world);
  EXPECT_EQ(c.fixed, 100) << "the wall";
  EXPECT_EQ(c.moving, sand + 100 + 20) << "sand, water and steam";
}

TEST(Game, TimingsAreAveragedOverHalfASecond) {
  Average a(0.5);
  a.Add(10, 0.0);
  EXPECT_EQ(a.value(), 10) << "the first samples show at once";
  a.Add(20, 0.1);
  a.Add(30, 0.2);
  EXPECT_EQ(a.value(), 20);
  a.Add(40, 0.5);  // the span is over: the mean of the four is published
  EXPECT_EQ(a.value(), 25);
  a.Add(1000, 0.6);  // one slow frame does not show until its span is over
  EXPECT_EQ(a.value(), 25);
  a.Add(0, 0.9);
  a.Add(0, 1.0);
  EXPECT_NEAR(a.value(), 1000.0 / 3, 1e-9);
}

TEST(Game, TheHotbarHoldsTheLastNineMaterialsOnFixedKeys) {
  Game g(Empty());
  const MaterialTable& t = *g.table;
  EXPECT_EQ(g.hotbar[0], t.Find("sand"));
  EXPECT_EQ(g.hotbar[1], t.Find("water"));
  // Using the keys in turn, then a material from the palette: it takes the place of the one
  // used longest ago (key 1's sand), and the others keep their keys.
  for (int k = 8; k >= 0; --k) g.SelectSlot(k);  // key 1 used last
  for (int k = 1; k < 9; ++k) g.SelectSlot(k);   // now key 1 is the oldest
  g.Select(t.Find("acid"));
  EXPECT_EQ(g.hotbar[0], t.Find("acid"));
  EXPECT_EQ(g.hotbar[1], t.Find("water"));
  EXPECT_EQ(g.material, t.Find("acid"));
  g.SelectSlot(1);
  EXPECT_EQ(g.material, t.Find("water"));
  // All thirty materials can be reached: each taken from the palette lands on a key.
  for (int id : PaletteOrder(t)) {
    g.Select(id);
    EXPECT_NE(std::find(g.hotbar.begin(), g.hotbar.end(), id), g.hotbar.end());
  }
}

TEST(Game, TheEyedropperTakesTheMaterialUnderTheMouse) {
  Game g(Empty());
  g.material = g.table->Find("lava");
  g.density = 1.0f;
  g.Rect(30, 30, 40, 40, false);
  g.material = g.table->Find("sand");
  g.Pick(35, 35);
  EXPECT_EQ(g.material, g.table->Find("lava"));
  EXPECT_NE(std::find(g.hotbar.begin(), g.hotbar.end(), g.material), g.hotbar.end())
      << "and puts it on a key";
  g.Pick(5, 5);  // empty: keeps what it had
  EXPECT_EQ(g.material, g.table->Find("lava"));
  g.Pick(-3, 500);
  EXPECT_EQ(g.material, g.table->Find("lava"));
}

TEST(Game, ANewWorldHasTheSizeAskedAndClearKeepsIt) {
  Game g(Empty(300, 200));
  Steps(g, 12);
  g.NewWorld(640, 360);
  EXPECT_EQ(g.world->Width(), 640);
  EXPECT_EQ(g.world->Height(), 360);
  EXPECT_EQ(g.ShownStep(), 0u);
  EXPECT_EQ(g.recording.width, 640);
  g.Rect(0, 0, 100, 100, false);
  g.Clear();
  EXPECT_EQ(g.world->Width(), 640);
  EXPECT_EQ(g.world->Height(), 360);
  EXPECT_EQ(g.world->Particles(), 0);
  g.NewWorld(0, 10);  // refused, with a message; the world stays
  EXPECT_EQ(g.world->Width(), 640);
  EXPECT_FALSE(g.message.empty());
}

TEST(Game, ANewWorldOfTheSameSizeCanBeUndone) {
  Game g(Empty());
  g.Rect(0, 0, 10, 10, false);
  Steps(g, 4);
  g.NewWorld(120, 80);
  EXPECT_EQ(g.world->Particles(), 0);
  g.Undo();
  EXPECT_GT(g.world->Particles(), 0);
  EXPECT_EQ(g.ShownStep(), 4u);
}

}  // namespace
}  // namespace sandfall::app
