// The game without its window: undo and redo take the step counter back with the world, the
// HUD's figures (moving and static cells, averaged timings), the hotbar and the eyedropper,
// a new world of any size, the wind and spark brushes and what the HUD says of air and charge;
// the pointer's strokes (held still they pour on; undone mid-drag, the rest is a step of its
// own), new and opened worlds undone, and the keys as the one keymap (and the README) binds them.
#include "game.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "grid.h"
#include "sandfall/io.h"
#include "sandfall/keymap.h"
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

/// The same, with the player's input recorded to `file`.
PlayOptions Recorded(const std::filesystem::path& file, int w = 120, int h = 80) {
  PlayOptions o = Empty(w, h);
  o.record = file;
  return o;
}

void Steps(Game& g, int n) {
  for (int i = 0; i < n; ++i) g.Step();
}

/// The world the game's saved recording gives when played back headless to its end.
World ReplayedHeadless(const Game& g, const std::filesystem::path& file) {
  io::Replay r = io::LoadReplay(file, *g.table);
  WorldDef def = DefaultWorldDef();
  def.materials = g.table;
  World headless = io::ReplayWorld(r, file, def);
  io::History history;
  io::ReplayPlayer player(r);
  player.PlayToEnd(headless, history);
  return headless;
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

TEST(Game, ASaveOrAShareAfterUndoHoldsTheStepThePlayerSees) {
  test::TempDir dir;
  Game g(Empty());
  Steps(g, 8);
  g.Rect(10, 10, 30, 30, false);
  Steps(g, 20);
  g.Undo();
  ASSERT_EQ(g.ShownStep(), 8u);
  ASSERT_TRUE(g.Save(dir / "w.sand"));
  const std::string shared = g.Share(dir.path());
  ASSERT_NE(shared, "") << g.message;
  WorldDef def = DefaultWorldDef();
  def.materials = g.table;
  for (const std::string& path : {dir / "w.sand", shared}) {
    const World loaded = io::LoadAny(path, def);
    EXPECT_EQ(loaded.StepCount(), 8u) << path;
    EXPECT_EQ(loaded.Hash(), g.world->Hash()) << path << ": the same cells";
  }
}

TEST(Game, ShareWritesACreationThatOpensAsTheWorldShownAndSaysWhere) {
  test::TempDir dir;
  Game g(Empty());
  g.BeginStroke();
  g.StrokeTo(20, 10, 80, 10, false);
  Steps(g, 30);
  const std::string path = g.Share(dir.path());
  ASSERT_NE(path, "") << g.message;
  EXPECT_EQ(path.rfind(dir.path() + "/creation-", 0), 0u) << path;
  EXPECT_NE(g.message.find(path), std::string::npos) << g.message;
  EXPECT_EQ(io::ReadPng(path).width, 120) << "a picture any PNG reader opens";
  WorldDef def = DefaultWorldDef();
  def.materials = g.table;
  const World opened = io::LoadAny(path, def);
  EXPECT_EQ(opened.Hash(), g.world->Hash());
  EXPECT_EQ(opened.StepCount(), 30u);
  Game other(Empty(60, 40));
  ASSERT_TRUE(other.Open(path)) << other.message;
  EXPECT_EQ(other.world->Hash(), g.world->Hash()) << "the window opens it as the world";
}

TEST(Game, SharingTwiceInOneSecondKeepsBoth) {
  test::TempDir dir;
  Game g(Empty());
  const std::string first = g.Share(dir.path()), second = g.Share(dir.path());
  ASSERT_NE(first, "");
  ASSERT_NE(second, "");
  EXPECT_NE(first, second);
  EXPECT_EQ(dir.Files().size(), 2u);
}

TEST(Game, ShareIntoAFolderThatIsNotThereSaysSo) {
  test::TempDir dir;
  Game g(Empty());
  EXPECT_EQ(g.Share(dir / "gone"), "");
  EXPECT_NE(g.message.find("cannot write"), std::string::npos) << g.message;
  EXPECT_TRUE(dir.Files().empty());
}

TEST(Game, ARecordingWithUndoReplaysToTheSameWorldHeadless) {
  test::TempDir dir;
  PlayOptions o = Recorded(dir / "r.replay");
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
  const World headless = ReplayedHeadless(g, dir / "r.replay");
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

/// The x of the middle of the cells of `material` (-1 if there are none).
double MeanX(const World& w, const std::string& material) {
  const int id = w.Materials().Find(material);
  double sum = 0;
  int64_t n = 0;
  for (int y = 0; y < w.Height(); ++y)
    for (int x = 0; x < w.Width(); ++x)
      if (w.At(x, y).material == id) sum += x, ++n;
  return n > 0 ? sum / static_cast<double>(n) : -1;
}

TEST(Game, TheWindBrushBlowsSmokeTheWayItIsDragged) {
  // A cloud of smoke in a closed room; one world is left alone, in the other the wind brush is
  // dragged rightward through the cloud, quickly.
  auto room = [] {
    auto g = std::make_unique<Game>(Empty(160, 80));
    g->material = g->table->Find("wall");
    g->Rect(0, 0, 159, 0, false), g->Rect(0, 79, 159, 79, false);
    g->Rect(0, 0, 0, 79, false), g->Rect(159, 0, 159, 79, false);
    g->material = g->table->Find("smoke");
    g->density = 1.0f;
    g->Rect(60, 30, 80, 50, false);
    return g;
  };
  auto still = room(), blown = room();
  blown->tool = Tool::kWind;
  blown->brush.radius = 16;
  blown->BeginStroke();
  for (int x = 40; x < 100; x += 6) {
    float wx = 0, wy = 0;
    WindOfDrag(6, 0, 1.0 / 60, wx, wy);  // 6 cells a frame
    blown->Blow(x, 40, x + 6, 40, wx, wy);
  }
  EXPECT_GT(blown->world->AirAt(70, 40).wind_x, 0.5f) << "the air is moving rightward";
  EXPECT_LT(std::abs(blown->world->AirAt(70, 40).wind_y), 0.1f);
  Steps(*still, 40), Steps(*blown, 40);
  EXPECT_GT(MeanX(*blown->world, "smoke"), MeanX(*still->world, "smoke") + 5)
      << "the smoke went downwind";
  blown->Undo();
  EXPECT_EQ(blown->world->AirAt(70, 40).wind_x, 0.0f) << "undo takes the gust back";
}

TEST(Game, ADragsWindFollowsItsSpeedUpToAMost) {
  float wx = 0, wy = 0;
  WindOfDrag(10, 0, 10.0 / 60, wx, wy);  // a cell a step
  EXPECT_FLOAT_EQ(wx, kWindPerDrag);
  EXPECT_EQ(wy, 0.0f);
  WindOfDrag(0, -30, 10.0 / 60, wx, wy);  // three cells a step, upward
  EXPECT_FLOAT_EQ(wy, -3 * kWindPerDrag);
  WindOfDrag(3000, 4000, 1.0 / 60, wx, wy);  // far too fast: the strongest wind, the same way
  EXPECT_NEAR(std::hypot(wx, wy), kMaxBrushWind, 1e-4);
  EXPECT_NEAR(wx / wy, 0.75f, 1e-4);
  WindOfDrag(5, 0, 0.0, wx, wy);  // no time seen: counted as one step, not as infinitely fast
  EXPECT_FLOAT_EQ(wx, 5 * kWindPerDrag);
}

TEST(Game, TheSparkBrushSendsAPulseAlongAWireOnce) {
  Game g(Empty(120, 40));
  g.material = g.table->Find("copper");
  g.Rect(10, 20, 109, 20, false);  // a 100-cell wire
  Steps(g, 2);
  g.tool = Tool::kSpark;
  g.brush.radius = 1;
  g.BeginStroke();
  g.SparkAlong(10, 20, 10, 20);
  EXPECT_EQ(ChargeText(*g.world, 10, 20), "pulse") << "at once, where it was clicked";
  EXPECT_EQ(ChargeText(*g.world, 12, 20), "no charge");
  Steps(g, 50);
  EXPECT_EQ(ChargeText(*g.world, 60, 20), "pulse") << "one cell a step along the wire";
  EXPECT_EQ(ChargeText(*g.world, 10, 20), "no charge") << "rested, and no second pulse";
  EXPECT_EQ(ChargeText(*g.world, 57, 20), "resting") << "behind the pulse";
  EXPECT_EQ(ChargeText(*g.world, 5, 5), "") << "empty: nothing to say";
  g.material = g.table->Find("water");
  g.density = 1.0f;
  g.Rect(10, 30, 20, 35, false);
  ASSERT_EQ(g.world->At(15, 34).material, g.table->Find("water"));
  EXPECT_EQ(ChargeText(*g.world, 15, 34), "") << "water at rest: nothing to say";
}

TEST(Game, TheHudPutsTheAirIntoWords) {
  Game g(Empty(80, 80));
  EXPECT_EQ(AirText(*g.world, 40, 40), "pressure +0.0, wind 0.00") << "still air";
  g.BeginStroke();
  g.brush.radius = 8;
  g.Blow(36, 40, 44, 40, 2.0f, -2.0f);
  const std::string text = AirText(*g.world, 40, 40);
  EXPECT_NE(text.find("right and up"), std::string::npos) << text;
  g.material = g.table->Find("wall");
  g.Rect(0, 0, 10, 10, false);
  Steps(g, 1);  // the air learns of the wall as it steps
  EXPECT_EQ(AirText(*g.world, 5, 5), "no air (a solid)");
}

TEST(Game, ARecordedBlowAndSparkReplayToTheSameWorld) {
  test::TempDir dir;
  PlayOptions o = Recorded(dir / "r.replay");
  Game g(o);
  g.material = g.table->Find("copper");
  g.Rect(5, 60, 110, 60, false);
  g.material = g.table->Find("smoke");
  g.Rect(40, 20, 60, 40, false);
  Steps(g, 3);
  g.BeginStroke();
  float wx = 0, wy = 0;
  WindOfDrag(7, -3, 0.037, wx, wy);  // a wind with no short decimal
  g.Blow(30, 30, 37, 27, wx, wy);
  g.Blow(37, 27, 50, 27, 1.0f / 3.0f, -0.1f);
  Steps(g, 5);
  g.BeginStroke();
  g.SparkAlong(5, 60, 5, 60);
  Steps(g, 30);
  g.SaveRecording();
  const World headless = ReplayedHeadless(g, dir / "r.replay");
  EXPECT_EQ(headless.Hash(), g.world->Hash());
  EXPECT_FALSE(g.world->AirStill()) << "the blow is in both";
}

TEST(Game, ASlowDragOfTheWindBrushLeavesTheWindOfItsSpeedNotTheSumOfItsFrames) {
  Game g(Empty(120, 80));
  g.brush.radius = 8;
  g.BeginStroke();
  // Three cells a step for a second, a frame at a time: each frame's dab overlaps the last.
  float wx = 0, wy = 0;
  for (int x = 20; x < 80; x += 3) {
    WindOfDrag(3, 0, 1.0 / 60, wx, wy);
    g.Blow(x, 40, x + 3, 40, wx, wy);
  }
  EXPECT_FLOAT_EQ(wx, 1.5f) << "half a cell a step of wind for each cell a step of the drag";
  const AirSample a = g.world->AirAt(50, 40);
  EXPECT_NEAR(a.wind_x, 1.5f, 0.01f) << "not the air's most (16)";
}

TEST(Game, TheSparkAndWindBrushesHeldStillGoOnOnceAStep) {
  Game g(Empty(120, 40));
  g.material = g.table->Find("copper");
  g.Rect(10, 20, 110, 20, false);
  g.brush.radius = 0;
  g.BeginStroke();
  g.SparkAlong(10, 20, 10, 20);
  int pulses = 0;
  for (int s = 0; s < 80; ++s) {
    g.Hold(Tool::kSpark, 10, 20);
    g.Hold(Tool::kSpark, 10, 20);  // twice in one frame: once a step
    Steps(g, 1);
    pulses +=
        g.world->ChargeAt(11, 20) == Charge::kPulse && g.world->ChargeAt(12, 20) != Charge::kPulse;
  }
  EXPECT_GE(pulses, 5) << "a pulse again and again, as soon as the wire is ready for one";
  g.brush.radius = 6;
  g.BeginStroke();
  g.Hold(Tool::kWind, 60, 10);
  Steps(g, 1);
  EXPECT_TRUE(g.world->AirStill()) << "held before it moved, it has no way to blow";
  g.Blow(50, 10, 60, 10, 2.0f, 0.0f);
  for (int s = 0; s < 120; ++s) {
    g.Hold(Tool::kWind, 60, 10);
    Steps(g, 1);
  }
  EXPECT_NEAR(g.world->AirAt(60, 10).wind_x, 2.0f, 0.3f) << "held, it keeps blowing its wind";
  g.Hold(Tool::kWind, 60, 10);  // the last step's blow
  const size_t events = g.recording.events.size();
  g.Hold(Tool::kWind, 60, 10);
  g.Hold(Tool::kSpark, 10, 20);
  EXPECT_EQ(g.recording.events.size(), events) << "nothing more until the world steps again";
}

TEST(Game, FansArePaintedTheWayTheDirectionSaysAndTurnedByPaintingOver) {
  test::TempDir dir;
  PlayOptions o = Recorded(dir / "r.replay", 80, 60);
  Game g(o);
  g.material = g.table->Find("fan");
  ASSERT_TRUE(g.PaintsFan());
  g.TurnFans(2);
  EXPECT_EQ(g.fan_direction, 2);
  g.Rect(10, 20, 11, 40, false);
  EXPECT_EQ(g.world->At(10, 30).timer, 2) << "it blows right";
  Steps(g, 60);
  EXPECT_GT(g.world->AirAt(20, 30).wind_x, 0.3f) << "and the air goes right";
  g.TurnFans(-3);
  EXPECT_EQ(g.fan_direction, 7) << "up-left";
  g.Rect(10, 20, 11, 40, false);
  EXPECT_EQ(g.world->At(10, 30).timer, 7) << "painted over, it is turned";
  g.Undo();
  EXPECT_EQ(g.world->At(10, 30).timer, 2) << "undone, it blows right again";
  Steps(g, 10);
  g.SaveRecording();
  const std::vector<uint8_t> text = io::ReadFile(dir / "r.replay", 1 << 20);
  EXPECT_NE(std::string(text.begin(), text.end()).find(" right\n"), std::string::npos);
  EXPECT_EQ(ReplayedHeadless(g, dir / "r.replay").Hash(), g.world->Hash());
  g.material = g.table->Find("sand");
  EXPECT_EQ(g.StrokeBrush(g.material).direction, 0) << "only a fan takes a direction";
}

}  // namespace
}  // namespace sandfall::app

namespace sandfall::app {
namespace {

PlayOptions WithBodies(int w, int h) {
  PlayOptions o = Empty(w, h);
  o.bodies = true;
  return o;
}

TEST(Game, WhatOneStrokeOfTheBodyBrushPaintsFallsAsOneBodyAndLands) {
  Game g(WithBodies(120, 80));
  g.material = g.table->Find("wall");
  g.Rect(0, 75, 119, 79, false);  // a floor
  g.material = g.table->Find("wood");
  g.tool = Tool::kBody;
  g.brush.radius = 2;
  // An L drawn over several steps: nothing is painted while it is drawn.
  g.BodyStrokeTo(40, 20, 40, 20);
  Steps(g, 3);
  g.BodyStrokeTo(40, 20, 70, 20);
  Steps(g, 3);
  g.BodyStrokeTo(70, 20, 70, 35);
  EXPECT_EQ(test::Count(*g.world, "wood"), 0) << "drawn, not yet painted";
  g.DropBody();
  EXPECT_TRUE(g.body_stroke.empty());
  const int64_t wood = test::Count(*g.world, "wood");
  EXPECT_GT(wood, 150);
  Steps(g, 1);
  ASSERT_EQ(g.world->Bodies().size(), 1u) << "one stroke, one body";
  EXPECT_EQ(CountCells(*g.world).bodies, 1);
  Steps(g, 300);
  const std::vector<BodyInfo> bodies = g.world->Bodies();
  ASSERT_EQ(bodies.size(), 1u);
  int lowest = 0, highest = 80;
  for (const BodyCell& c : bodies[0].cells)
    lowest = std::max(lowest, c.y), highest = std::min(highest, c.y);
  EXPECT_EQ(lowest, 74) << "it fell and lies on the floor";
  EXPECT_GT(highest, 40) << "all of it came down";
  EXPECT_FALSE(bodies[0].awake) << "at rest";
  EXPECT_EQ(test::Count(*g.world, "wood"), wood) << "no cell lost or doubled";
  g.Undo();
  EXPECT_EQ(test::Count(*g.world, "wood"), 0) << "the stroke is one undo step";
}

TEST(Game, TheBodyBrushWithBodiesOffPaintsAPieceThatStaysAndSaysWhy) {
  PlayOptions o = Empty(80, 60);
  o.bodies = false;
  Game g(o);
  g.material = g.table->Find("ice");
  g.brush.radius = 3;
  g.BodyStrokeTo(20, 10, 50, 10);
  g.DropBody();
  EXPECT_NE(g.message.find("--bodies"), std::string::npos) << g.message;
  Steps(g, 60);
  EXPECT_EQ(g.world->At(35, 10).material, g.table->Find("ice")) << "it hangs where it was painted";
  EXPECT_TRUE(g.world->Bodies().empty());
}

TEST(Game, ABodyStrokeTooBigForABodyStaysAndSaysWhy) {
  Game g(WithBodies(300, 200));
  g.material = g.table->Find("wood");
  g.brush.radius = 20;
  g.BodyStrokeTo(20, 50, 280, 50);  // 41 rows of 301 cells: a body is at most 8192 cells
  g.DropBody();
  Steps(g, 1);
  EXPECT_TRUE(g.world->Bodies().empty());
  EXPECT_NE(g.message.find("at most 8192 cells and 1024 a side"), std::string::npos) << g.message;
  Steps(g, 30);
  EXPECT_EQ(g.world->At(150, 50).material, g.table->Find("wood")) << "it stays where it is";
}

TEST(Game, ABodyStrokePastTheWorldsBoundStaysAndSaysWhy) {
  Game g(WithBodies(600, 200));
  g.material = g.table->Find("wood");
  g.brush.radius = 1;
  for (int i = 0; i < 70; ++i) g.BodyStrokeTo(8 + i * 8, 20, 8 + i * 8, 20);  // 70 dots
  g.DropBody();
  Steps(g, 1);
  EXPECT_EQ(g.world->Bodies().size(), size_t{kMaxBodies});
  EXPECT_NE(g.message.find("at most 64 bodies: 6 pieces of it stay put"), std::string::npos)
      << g.message;
}

TEST(Game, ARecordedBodyStrokeReplaysToTheSameWorldWithBodiesOn) {
  test::TempDir dir;
  PlayOptions o = WithBodies(120, 80);
  o.record = dir / "b.replay";
  Game g(o);
  g.material = g.table->Find("wall");
  g.Rect(0, 70, 119, 79, false);
  g.material = g.table->Find("water");
  g.density = 1.0f;
  g.Rect(10, 50, 109, 69, false);
  Steps(g, 4);
  g.material = g.table->Find("ice");
  g.brush.radius = 3;
  g.BodyStrokeTo(30, 20, 30, 20);
  g.BodyStrokeTo(30, 20, 60, 25);
  Steps(g, 2);  // the frames of a drag
  g.BodyStrokeTo(60, 25, 80, 20);
  g.DropBody();
  Steps(g, 120);
  g.SaveRecording();
  const World headless = ReplayedHeadless(g, dir / "b.replay");  // without bodies, but for the file
  EXPECT_EQ(headless.Bodies().size(), 1u);
  EXPECT_EQ(headless.Hash(), g.world->Hash());
}

}  // namespace
}  // namespace sandfall::app

namespace sandfall::app {
namespace {

TEST(Game, TheBodiesButtonTurnsBodiesOnForTheWorldAsItIs) {
  PlayOptions o = Empty(100, 60);
  o.bodies = false;
  Game g(o);
  g.material = g.table->Find("sand");
  g.density = 1.0f;
  g.Rect(10, 50, 90, 59, false);
  Steps(g, 5);
  const uint64_t hash = g.world->Hash(), steps = g.ShownStep();
  g.SetBodies(true);
  EXPECT_TRUE(g.options.bodies);
  EXPECT_EQ(g.world->Hash(), hash) << "the same world goes on";
  EXPECT_EQ(g.ShownStep(), steps);
  g.material = g.table->Find("metal");
  g.brush.radius = 2;
  g.BodyStrokeTo(30, 10, 60, 10);
  g.DropBody();
  Steps(g, 1);
  EXPECT_EQ(g.world->Bodies().size(), 1u) << "the body brush now drops a body";
  Steps(g, 30);
  g.SetBodies(false);
  EXPECT_TRUE(g.world->Bodies().empty()) << "off: the piece stays where it is";
  const int64_t metal = test::Count(*g.world, "metal");
  Steps(g, 30);
  EXPECT_EQ(test::Count(*g.world, "metal"), metal);

  test::TempDir dir;
  PlayOptions r = Empty(60, 40);
  r.bodies = false;
  r.record = dir / "r.replay";
  Game recorded(r);
  recorded.SetBodies(true);
  EXPECT_FALSE(recorded.options.bodies) << "a recording keeps the bodies it began with";
  EXPECT_NE(recorded.message.find("--bodies"), std::string::npos) << recorded.message;
}

}  // namespace
TEST(Game, UndoMidDragTakesTheStrokeSoFarAndTheRestOfTheDragIsAStepOfItsOwn) {
  Game g(Empty());
  g.material = g.table->Find("wall");
  g.brush.radius = 1;
  g.Rect(0, 70, 119, 70, false);  // a step before the stroke
  const int64_t floor = g.world->Particles();
  g.PointerDown(10, 20, false, false, 0.0);
  g.PointerMove(30, 20, 0.1);
  g.Undo();  // mid-drag: the stroke so far goes
  EXPECT_EQ(g.world->Particles(), floor);
  g.PointerMove(30, 40, 0.2);
  g.PointerMove(50, 40, 0.3);
  g.PointerUp(50, 40, 0.4);
  const int64_t rest = g.world->Particles();
  EXPECT_GT(rest, floor) << "the rest of the drag is painted";
  g.Undo();
  EXPECT_EQ(g.world->Particles(), floor) << "one undo takes the rest of the drag, and only it";
  g.Undo();
  EXPECT_EQ(g.world->Particles(), 0) << "the next takes the step before the stroke";
  g.Redo();
  EXPECT_EQ(g.world->Particles(), floor);
  g.Redo();
  EXPECT_EQ(g.world->Particles(), rest) << "redo goes forward in order";
  EXPECT_EQ(g.RedoSteps(), 0);
}

TEST(Game, TheBrushHeldStillKeepsPouringAtItsDensityEachStep) {
  Game g(Empty(120, 120));
  g.material = g.table->Find("sand");
  g.brush.radius = 4;
  g.density = 0.3f;
  g.PointerDown(60, 10, false, false, 0.0);
  const int64_t first = g.world->Particles();
  EXPECT_GT(first, 0);
  EXPECT_LT(first, 81 * 6 / 10) << "a stamp pours at the brush's density, not whole";
  Steps(g, 60);  // a second held still
  const int64_t held = g.world->Particles();
  EXPECT_GT(held, 10 * first) << "it keeps pouring while held";
  g.PointerUp(60, 10, 1.0);
  Steps(g, 30);
  EXPECT_EQ(g.world->Particles(), held) << "let go, it stops";
  g.Undo();
  EXPECT_EQ(g.world->Particles(), 0) << "what one press poured is one undo step";
}

TEST(Game, TheBrushHeldStillPoursTheSameInAReplay) {
  test::TempDir dir;
  PlayOptions o = Recorded(dir / "held.replay", 100, 100);
  Game g(o);
  g.material = g.table->Find("water");
  g.PointerDown(50, 10, false, false, 0.0);
  Steps(g, 25);
  g.PointerUp(50, 10, 0.5);
  Steps(g, 10);
  g.SaveRecording();
  EXPECT_EQ(ReplayedHeadless(g, o.record).Hash(), g.world->Hash());
}

TEST(Game, ANewWorldOfAnotherSizeAndAnOpenedOneAreUndoneAndRedone) {
  test::TempDir dir;
  Game g(Empty(120, 80));
  g.material = g.table->Find("wall");
  g.Rect(0, 0, 9, 9, false);
  Steps(g, 5);
  const uint64_t before = g.world->Hash();
  g.NewWorld(200, 50);
  EXPECT_EQ(g.world->Width(), 200);
  g.Rect(0, 0, 4, 4, false);
  const uint64_t made = g.world->Hash();
  // A scene of another size, opened in its place.
  ASSERT_TRUE(g.Save(dir / "other.sand"));
  g.NewWorld(30, 30);
  ASSERT_TRUE(g.Open(dir / "other.sand"));
  EXPECT_EQ(g.world->Width(), 200);
  g.Undo();
  EXPECT_EQ(g.world->Width(), 30) << "undo takes the open back";
  g.Undo();
  EXPECT_EQ(g.world->Hash(), made) << "and the new world";
  g.Undo();
  g.Undo();
  EXPECT_EQ(g.world->Width(), 120);
  EXPECT_EQ(g.world->Hash(), before) << "back to the world before ctrl+n, its step and all";
  EXPECT_EQ(g.ShownStep(), 5u);
  g.Undo();
  EXPECT_EQ(g.world->Particles(), 0) << "and its own undo steps go on";
  g.Redo(), g.Redo(), g.Redo();
  EXPECT_EQ(g.world->Hash(), made) << "redo comes forward again";
  g.Clear();
  g.Redo();
  EXPECT_EQ(g.world->Width(), 200) << "an edit forgets the worlds ahead";
  EXPECT_EQ(g.world->Particles(), 0);
}

TEST(Game, KeysDoWhatTheKeymapSaysForTheWindowAndThePageAlike) {
  Game g(Empty());
  EXPECT_EQ(g.Key("l", false, false), "line");
  EXPECT_EQ(g.tool, Tool::kLine);
  EXPECT_EQ(g.Key("space", false, false), "pause");
  EXPECT_TRUE(g.paused);
  g.Select(g.table->Find("salt"));
  const int salt = g.material;
  g.Key("1", false, false);
  EXPECT_NE(g.material, salt);
  g.Key("9", false, false);
  EXPECT_EQ(g.material, salt) << "the last used is on a key of its own";
  EXPECT_EQ(g.Key("/", false, false), "search") << "the front end opens its search";
  EXPECT_EQ(g.Key("/", false, true), "help");
  EXPECT_EQ(g.Key("+", false, true), "zoom-in") << "shift+= is +, which zooms";
  EXPECT_EQ(g.Key("T", false, true), "turn-fans-back");
  EXPECT_EQ(g.fan_direction, 7);
  EXPECT_EQ(g.Key("n", true, false), "new");
  g.Key("m", false, false);
  EXPECT_TRUE(g.muted);
  g.material = g.table->Find("wall");
  g.Rect(5, 5, 6, 6, false);
  g.PointerMove(5, 5, 0);
  g.Key("1", false, false);
  EXPECT_EQ(g.Key("i", false, false), "pick");
  EXPECT_EQ(g.material, g.table->Find("wall")) << "the eyedropper takes what is under the pointer";
  EXPECT_EQ(g.Key("z", true, false), "undo");
  EXPECT_EQ(g.world->Particles(), 0);
  EXPECT_EQ(g.Key("z", true, true), "redo");
  EXPECT_EQ(g.Key("x", false, false), "");
}

TEST(Game, EmptyIsAMaterialToPaintWithTheEraser) {
  Game g(Empty());
  g.material = g.table->Find("wall");
  g.Rect(0, 0, 119, 79, false);
  g.Select(0);
  EXPECT_EQ(g.material, 0);
  g.PointerDown(60, 40, false, false, 0);
  g.PointerUp(60, 40, 0);
  EXPECT_EQ(g.world->At(60, 40).material, 0) << "a finger erases with empty selected";
  EXPECT_EQ(std::count(g.hotbar.begin(), g.hotbar.end(), 0), 0) << "empty takes no key";
}

TEST(Keymap, TheReadmesTableOfKeysIsTheKeymap) {
  std::ifstream in(std::string(SANDFALL_SOURCE_DIR) + "/README.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string readme = text.str();
  const std::string begin = "<!-- keys: scripts/keys-table.sh -->\n", end = "<!-- /keys -->";
  const size_t a = readme.find(begin), b = readme.find(end);
  ASSERT_NE(a, std::string::npos) << "README.md marks its table of keys";
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(readme.substr(a + begin.size(), b - a - begin.size()), KeymapMarkdown())
      << "scripts/keys-table.sh prints the table again from the keymap";
}

TEST(Keymap, EveryKeyIsBoundOnceForEachModifier) {
  std::set<std::string> seen;
  for (const KeyBinding& b : Keymap()) {
    std::istringstream keys(b.keys);
    for (std::string k; keys >> k;)
      EXPECT_TRUE(seen.insert(k + "/" + std::to_string(b.mods)).second) << k << " twice";
  }
}

}  // namespace sandfall::app
