// Replays: the text format, its table of events, its errors, and playing it back.
#include "sandfall/replay.h"

#include <gtest/gtest.h>

#include <span>
#include <string>
#include <utility>

#include "grid.h"
#include "replay_events.h"
#include "sandfall/io.h"

namespace sandfall::test {
namespace {

io::ReplayEvent Line(uint64_t step, int material, int x0, int y0, int x1, int y1, int radius) {
  io::ReplayEvent e;
  e.step = step;
  e.type = io::ReplayEvent::Type::kLine;
  e.material = material;
  e.x0 = x0, e.y0 = y0, e.x1 = x1, e.y1 = y1;
  e.brush.radius = radius;
  e.brush.density = 0.5f;
  return e;
}

io::ReplayEvent Of(uint64_t step, io::ReplayEvent::Type type) {
  io::ReplayEvent e;
  e.step = step;
  e.type = type;
  return e;
}

}  // namespace

TEST(Replay, FormatsAndParsesBackTheSame) {
  io::Replay r;
  r.width = 120, r.height = 80, r.seed = 9, r.end = 500;
  r.events = {Of(0, io::ReplayEvent::Type::kBegin), Line(0, Id("sand"), 10, 10, 100, 20, 4),
              Of(30, io::ReplayEvent::Type::kUndo), Of(31, io::ReplayEvent::Type::kRedo),
              Of(60, io::ReplayEvent::Type::kClear)};
  io::ReplayEvent rect;
  rect.step = 70, rect.type = io::ReplayEvent::Type::kRect, rect.material = Id("wall");
  rect.x0 = 1, rect.y0 = 70, rect.x1 = 118, rect.y1 = 75, rect.brush.only_over = 0;
  r.events.push_back(rect);
  io::ReplayEvent fill;
  fill.step = 80, fill.type = io::ReplayEvent::Type::kFill, fill.material = Id("water");
  fill.x0 = 5, fill.y0 = 5;
  r.events.push_back(fill);
  const std::string text = io::FormatReplay(r, *Materials());
  const io::Replay back = io::ParseReplay(text, "r.replay", *Materials());
  EXPECT_EQ(back.width, 120);
  EXPECT_EQ(back.seed, 9u);
  EXPECT_EQ(back.end, 500u);
  ASSERT_EQ(back.events.size(), r.events.size());
  for (size_t i = 0; i < r.events.size(); ++i) EXPECT_TRUE(back.events[i] == r.events[i]) << i;
  EXPECT_EQ(io::FormatReplay(back, *Materials()), text);
}

TEST(Replay, BadReplaysNameTheLine) {
  const std::pair<const char*, const char*> cases[] = {
      {"", "empty replay"},
      {"hello\n", "r.replay:1: not a sandfall replay"},
      {"sandfall-replay 2\n", "r.replay:1: unknown replay version 2"},
      {"sandfall-replay 1\nsize 0 10\nend 1\n", "r.replay:2: width 0 is out of range"},
      {"sandfall-replay 1\n5 line unobtainium 1 1 2 2 3 round 1 any\nend 9\n",
       "r.replay:2: unknown material \"unobtainium\""},
      {"sandfall-replay 1\n5 line sand 1 1 2 2 3 oval 1 any\nend 9\n",
       "r.replay:2: the shape must be round or square"},
      {"sandfall-replay 1\n5 line sand 1 1 2 2 3 round 2 any\nend 9\n",
       "r.replay:2: density \"2\" must be a number from 0 to 1"},
      {"sandfall-replay 1\n9 clear\n5 clear\nend 9\n",
       "r.replay:3: events must come in the order of their steps"},
      {"sandfall-replay 1\n5 dance\nend 9\n", "r.replay:2: unknown event \"dance\""},
      {"sandfall-replay 1\n5 fill sand 1\nend 9\n", "r.replay:2: the line ends too soon"},
      {"sandfall-replay 1\n5 clear\n", "r.replay: the replay has no \"end\" line"},
      {"sandfall-replay 1\nend 3\n5 clear\n", "r.replay:3: nothing may follow \"end\""},
      {"sandfall-replay 1\n5 line sand 1 1 2 2 9999 round 1 any\nend 9\n",
       "r.replay:2: radius 9999 is out of range"},
  };
  for (const auto& [text, message] : cases) {
    try {
      io::ParseReplay(text, "r.replay", *Materials());
      ADD_FAILURE() << "accepted: " << text;
    } catch (const io::Error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos)
          << "got: " << e.what() << "\nwanted: " << message;
    }
  }
}

TEST(Replay, PlayingItGivesTheSameWorldAsDoingItByHand) {
  io::Replay r;
  r.width = 100, r.height = 80, r.seed = 4, r.end = 200;
  r.events = {Of(0, io::ReplayEvent::Type::kBegin),   Line(0, Id("sand"), 10, 5, 90, 10, 3),
              Line(0, Id("sand"), 90, 10, 90, 20, 3), Of(50, io::ReplayEvent::Type::kBegin),
              Line(50, Id("water"), 20, 5, 60, 5, 5), Of(90, io::ReplayEvent::Type::kUndo)};
  WorldDef def = DefaultWorldDef();
  def.materials = Materials();
  World played = io::ReplayWorld(r, "", def);
  io::History h;
  io::ReplayPlayer player(r);
  player.PlayToEnd(played, h);

  World by_hand = Empty(100, 80, 4);
  io::History h2;
  for (int s = 0; s < 200; ++s) {
    for (const io::ReplayEvent& e : r.events)
      if (e.step == static_cast<uint64_t>(s)) io::Apply(by_hand, h2, e);
    by_hand.Step();
  }
  EXPECT_EQ(played.Hash(), by_hand.Hash());
  EXPECT_EQ(played.StepCount(), 200u);
  EXPECT_EQ(Count(played, "water"), 0) << "the water stroke was undone";
  EXPECT_GT(Count(played, "sand"), 100);
}

}  // namespace sandfall::test

namespace sandfall::test {
namespace {

std::string ParseError(const std::string& text) {
  try {
    io::ParseReplay(text, "r.replay", *Materials());
  } catch (const io::Error& e) {
    return e.what();
  }
  return "";
}

/// Each replay body (after its header line, before `end`) fails to parse with an error that
/// holds its message.
void ExpectErrors(std::span<const std::pair<const char*, const char*>> cases,
                  const char* end = "end 1\n") {
  for (const auto& [body, message] : cases) {
    const std::string e = ParseError(std::string("sandfall-replay 1\n") + body + end);
    EXPECT_NE(e.find(message), std::string::npos) << "got: " << e << "\nwanted: " << message;
  }
}

}  // namespace

TEST(Replay, StepCountsAndSeedsAreDecimalAndWithinTheirLimits) {
  EXPECT_EQ(ParseError("sandfall-replay 1\nend 100000000\n"), "");
  EXPECT_EQ(io::ParseReplay("sandfall-replay 1\nseed 18446744073709551615\nend 0\n", "r.replay",
                            *Materials())
                .seed,
            18446744073709551615ull);
  const std::pair<const char*, const char*> cases[] = {
      {"end 100000001\n", "r.replay:2: end 100000001 is more than 100000000 steps"},
      {"end 4294967396\n", "r.replay:2: end 4294967396 is more than 100000000 steps"},
      {"4294967396 clear\nend 4294967396\n", "r.replay:2: step 4294967396 is more than"},
      {"end 0x10\n", "r.replay:2: end \"0x10\" is not a step count"},
      {"seed -1\nend 0\n", "r.replay:2: seed \"-1\" is not a whole number"},
      {"seed 18446744073709551616\nend 0\n", "r.replay:2: seed 18446744073709551616 is more"},
      {"0 line sand 1 1 2 2 3 round 0x1p-1 any\nend 0\n", "r.replay:2: density \"0x1p-1\""},
      {"0 line sand 1 1 2 2 3 round -0 any\nend 0\n", "r.replay:2: density \"-0\""},
      {"0 line sand 1 1 2 2 0x3 round 1 any\nend 0\n", "r.replay:2: radius \"0x3\" is not"},
  };
  ExpectErrors(cases, "");
}

TEST(Replay, EventsKnowTheirLines) {
  const io::Replay r = io::ParseReplay(
      "sandfall-replay 1\n# a comment\nscene a.png\n\n3 clear\n4 undo # again\nend 5\n", "r.replay",
      *Materials());
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_EQ(r.scene_line, 3);
  EXPECT_EQ(r.events[0].line, 5);
  EXPECT_EQ(r.events[1].line, 6);
}

TEST(Replay, WorkIsCountedInCellsAndBounded) {
  io::ReplayEvent line = Line(0, Id("sand"), 0, 0, 8191, 8191, 0);
  // A thin diagonal across the largest world costs its length, not the box around it.
  EXPECT_LT(io::ReplayWork(line, 8192, 8192), uint64_t{40000});
  line.brush.radius = 1024;
  EXPECT_LT(io::ReplayWork(line, 8192, 8192), uint64_t{40} << 20);
  // Far outside the world: only the part inside counts.
  io::ReplayEvent outside = Line(0, Id("sand"), -90000, -90000, -80000, 90000, 1024);
  EXPECT_LE(io::ReplayWork(outside, 100, 100), uint64_t{200});
  // 128 undoable steps of 2^26 cells are 2^33: allowed; one more is not.
  io::Replay r;
  r.width = r.height = 8192;
  for (int i = 0; i < 129; ++i) {
    io::ReplayEvent e = Of(0, io::ReplayEvent::Type::kBegin);
    e.line = 10 + i;
    r.events.push_back(e);
  }
  try {
    io::CheckReplayWork(r, 8192, 8192, "big.replay");
    ADD_FAILURE() << "129 snapshots of 8192x8192 were allowed";
  } catch (const io::Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("big.replay:138: the replay asks for too much work", 0),
              0u)
        << e.what();
  }
  r.events.pop_back();
  EXPECT_NO_THROW(io::CheckReplayWork(r, 8192, 8192, "big.replay"));
}

TEST(Replay, AMissingSceneNamesTheReplayAndItsLine) {
  const io::Replay r = io::ParseReplay("sandfall-replay 1\n\nscene /no/such/scene.png\nend 0\n",
                                       "r.replay", *Materials());
  WorldDef def = DefaultWorldDef();
  def.materials = Materials();
  try {
    io::ReplayWorld(r, "dir/r.replay", def);
    ADD_FAILURE() << "no error";
  } catch (const io::Error& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("dir/r.replay:3: scene: /no/such/scene.png: cannot open", 0),
        0u)
        << e.what();
    EXPECT_EQ(e.kind, io::Error::Kind::kInput);
  }
}

}  // namespace sandfall::test

namespace sandfall::test {

TEST(Replay, BlowAndSparkEventsFormatAndParseBackExactly) {
  io::Replay r;
  r.width = 120, r.height = 80, r.end = 40;
  io::ReplayEvent blow = Of(3, io::ReplayEvent::Type::kBlow);
  blow.x0 = 10, blow.y0 = 20, blow.x1 = -4, blow.y1 = 30, blow.brush.radius = 12;
  blow.wind_x = -1.0f / 3.0f, blow.wind_y = 0.1f;  // no short decimal is exactly either
  io::ReplayEvent spark = Of(9, io::ReplayEvent::Type::kSpark);
  spark.x0 = 50, spark.y0 = 60, spark.x1 = 70, spark.y1 = 60, spark.brush.radius = 2;
  spark.brush.square = true;
  r.events = {Of(3, io::ReplayEvent::Type::kBegin), blow, Of(9, io::ReplayEvent::Type::kBegin),
              spark};
  const std::string text = io::FormatReplay(r, *Materials());
  EXPECT_NE(text.find("\n3 blow 10 20 -4 30 -0.333"), std::string::npos) << text;
  EXPECT_NE(text.find("\n9 spark 50 60 70 60 2 square\n"), std::string::npos) << text;
  const io::Replay back = io::ParseReplay(text, "r.replay", *Materials());
  ASSERT_EQ(back.events.size(), r.events.size());
  for (size_t i = 0; i < r.events.size(); ++i) EXPECT_TRUE(back.events[i] == r.events[i]) << i;
  EXPECT_EQ(back.events[1].wind_x, -1.0f / 3.0f) << "the very same float";
}

TEST(Replay, BadBlowAndSparkFieldsNameTheLineAndTheField) {
  const std::pair<const char*, const char*> cases[] = {
      {"0 blow 1 1 2 2 1 0 3 4\n", "r.replay:2: unexpected \"4\" at the end of the line"},
      {"0 blow 1 1 2 2 1 0\n", "r.replay:2: the line ends too soon"},
      {"0 blow 1 1 2 2 17 0 3\n", "r.replay:2: wind_x \"17\" must be a number from -16 to 16"},
      {"0 blow 1 1 2 2 0 -16.5 3\n", "r.replay:2: wind_y \"-16.5\" must be a number from -16"},
      {"0 blow 1 1 2 2 1e1 0 3\n", "r.replay:2: wind_x \"1e1\" must be a number"},
      {"0 blow 1 1 2 2 +1 0 3\n", "r.replay:2: wind_x \"+1\" must be a number"},
      {"0 blow 1 1 2 2 nan 0 3\n", "r.replay:2: wind_x \"nan\" must be a number"},
      {"0 blow 1 1 2 2 1 0 1025\n", "r.replay:2: radius 1025 is out of range"},
      {"0 blow 1 1 200000 2 1 0 3\n", "r.replay:2: x 200000 is out of range"},
      {"0 spark 1 1 2 2 3 oval\n", "r.replay:2: the shape must be round or square"},
      {"0 spark 1 1 2 2 -3 round\n", "r.replay:2: radius -3 is out of range"},
      {"0 spark sand 1 1 2 2 3 round\n", "r.replay:2: x \"sand\" is not a whole number"},
  };
  ExpectErrors(cases);
  EXPECT_EQ(ParseError("sandfall-replay 1\n0 blow 1 1 2 2 -16 16 0\n0 spark 1 1 1 1 0 round\n"
                       "end 1\n"),
            "")
      << "the limits themselves are allowed";
}

TEST(Replay, ABlowMovesTheAirAlongItsStrokeAndNotPastItsRadius) {
  World w = Empty(200, 100);
  io::History h;
  io::ReplayEvent blow = Of(0, io::ReplayEvent::Type::kBlow);
  blow.x0 = 40, blow.y0 = 50, blow.x1 = 160, blow.y1 = 50, blow.brush.radius = 8;
  blow.wind_x = 2.0f;
  io::Apply(w, h, blow);
  for (int x : {40, 100, 160}) EXPECT_GT(w.AirAt(x, 50).wind_x, 0.5f) << "along it, at " << x;
  EXPECT_EQ(w.AirAt(100, 80).wind_x, 0.0f) << "30 cells off the stroke: still";
  EXPECT_EQ(w.AirAt(10, 50).wind_x, 0.0f) << "30 cells before its start: still";
  World walled = Empty(200, 100);
  Fill(walled, 96, 40, 104, 60, "wall");
  walled.Step();  // the air learns of the wall as it steps
  io::Apply(walled, h, blow);
  EXPECT_EQ(walled.AirAt(100, 50).wind_x, 0.0f) << "a wall takes no wind";
  EXPECT_GT(walled.AirAt(140, 50).wind_x, 0.5f);
}

TEST(Replay, ASparkEventSendsOnePulseDownAWire) {
  World w = Empty(120, 20);
  Fill(w, 0, 10, 119, 10, "copper");
  io::History h;
  io::ReplayEvent spark = Of(0, io::ReplayEvent::Type::kSpark);
  spark.x0 = 0, spark.y0 = 10, spark.x1 = 3, spark.y1 = 10, spark.brush.radius = 0;
  io::Apply(w, h, spark);
  w.Step(60);
  EXPECT_EQ(w.ChargeAt(60, 10), Charge::kPulse) << "the pulse, one cell a step";
  EXPECT_EQ(w.ChargeAt(2, 10), Charge::kNone) << "nothing follows it";
  EXPECT_EQ(w.ChargeAt(30, 10), Charge::kNone);
}

TEST(Replay, BlowAndSparkWorkIsBoundedByTheWorld) {
  io::ReplayEvent blow = Of(0, io::ReplayEvent::Type::kBlow);
  blow.x0 = -100000, blow.y0 = -100000, blow.x1 = 100000, blow.y1 = 100000;
  blow.brush.radius = 1024;
  EXPECT_LE(io::ReplayWork(blow, 100, 100), uint64_t{100 * 100 / 16 + 1}) << "its air cells";
  io::ReplayEvent spark = Of(0, io::ReplayEvent::Type::kSpark);
  spark.x0 = 0, spark.y0 = 0, spark.x1 = 8191, spark.y1 = 0, spark.brush.radius = 2;
  EXPECT_LE(io::ReplayWork(spark, 8192, 8192), uint64_t{8192 * 26}) << "dabs of 5x5";
  EXPECT_GT(io::ReplayWork(spark, 8192, 8192), uint64_t{8192});
}

}  // namespace sandfall::test

namespace sandfall::test {

TEST(Replay, BodyEventsAndTheBodiesLineFormatAndParseBackExactly) {
  io::Replay r;
  r.width = 120, r.height = 80, r.end = 40, r.bodies = true;
  io::ReplayEvent body = Line(5, Id("wood"), 10, 20, 30, 22, 3);
  body.type = io::ReplayEvent::Type::kBody;
  body.brush.density = 1.0f, body.brush.square = true;
  r.events = {Of(5, io::ReplayEvent::Type::kBegin), body};
  const std::string text = io::FormatReplay(r, *Materials());
  EXPECT_NE(text.find("\nbodies on\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n5 body wood 10 20 30 22 3 square 1 any\n"), std::string::npos) << text;
  const io::Replay back = io::ParseReplay(text, "r.replay", *Materials());
  ASSERT_TRUE(back.bodies.has_value());
  EXPECT_TRUE(*back.bodies);
  ASSERT_EQ(back.events.size(), r.events.size());
  for (size_t i = 0; i < r.events.size(); ++i) EXPECT_TRUE(back.events[i] == r.events[i]) << i;
  EXPECT_EQ(io::FormatReplay(back, *Materials()), text);
  r.bodies = false;
  EXPECT_NE(io::FormatReplay(r, *Materials()).find("\nbodies off\n"), std::string::npos);
  r.bodies.reset();
  EXPECT_EQ(io::FormatReplay(r, *Materials()).find("bodies"), std::string::npos)
      << "unsaid, as in replays from before bodies";
  EXPECT_FALSE(io::ParseReplay("sandfall-replay 1\nend 1\n", "r", *Materials()).bodies);
}

TEST(Replay, BadBodyFieldsNameTheLineAndTheField) {
  const std::pair<const char*, const char*> cases[] = {
      {"bodies maybe\n", "r.replay:2: bodies must be on or off, not \"maybe\""},
      {"bodies\n", "r.replay:2: the line ends too soon"},
      {"bodies on off\n", "r.replay:2: unexpected \"off\" at the end of the line"},
      {"0 body gold 1 1 2 2 3 round 1 any\n", "r.replay:2: unknown material \"gold\""},
      {"0 body wood 1 1 2 2 3 round 1\n", "r.replay:2: the line ends too soon"},
      {"0 body wood 1 1 2 2 3 round 1 any 7\n", "r.replay:2: the direction \"7\" must be up, "},
      {"0 body wood 1 1 2 2 3 round 1 any up 7\n", "r.replay:2: unexpected \"7\" at the end"},
      {"0 body wood 1 1 2 2 1025 round 1 any\n", "r.replay:2: radius 1025 is out of range"},
      {"0 body wood 1 1 2 2 3 blob 1 any\n", "r.replay:2: the shape must be round or square"},
      {"0 body wood 1 1 2 2 3 round -1 any\n", "r.replay:2: density \"-1\" must be a number"},
      {"0 body wood 1 -200000 2 2 3 round 1 any\n", "r.replay:2: y -200000 is out of range"},
  };
  ExpectErrors(cases);
}

TEST(Replay, WhatTheWorldIsIsSaidOnceAndBeforeTheEvents) {
  // A second `bodies` line, or one after the events, was taken without a word: the world the
  // events were made in was not the one they were played in.
  const std::pair<const char*, const char*> cases[] = {
      {"bodies on\nbodies off\n", "r.replay:3: \"bodies\" is said twice"},
      {"0 begin\nbodies off\n", "r.replay:3: \"bodies\" must come before the events (line 2 is"},
      {"seed 1\nsize 9 9\nseed 2\n", "r.replay:4: \"seed\" is said twice"},
      {"size 9 9\n0 clear\nseed 2\n", "r.replay:4: \"seed\" must come before the events"},
      {"size 9 9\nscene a.png\n", "r.replay:3: the world's scene or size is said twice"},
      {"0 clear\nsize 9 9\n", "r.replay:3: \"size\" must come before the events"},
  };
  ExpectErrors(cases);
  EXPECT_EQ(ParseError("sandfall-replay 1\nbodies off\nseed 3\nsize 9 9\n0 clear\nend 1\n"), "");
}

TEST(Replay, TheBodyEventsOfOneStepPaintOneLoosePieceThatFalls) {
  io::Replay r;
  r.width = 100, r.height = 80, r.end = 200, r.bodies = true;
  io::ReplayEvent floor;
  floor.type = io::ReplayEvent::Type::kRect, floor.material = Id("wall");
  floor.x0 = 0, floor.y0 = 75, floor.x1 = 99, floor.y1 = 79;
  io::ReplayEvent part1 = Line(0, Id("wood"), 30, 20, 60, 20, 2);
  io::ReplayEvent part2 = Line(0, Id("wood"), 60, 20, 60, 35, 2);
  part1.type = part2.type = io::ReplayEvent::Type::kBody;
  part1.brush.density = part2.brush.density = 1.0f;
  r.events = {floor, Of(0, io::ReplayEvent::Type::kBegin), part1, part2};
  WorldDef def = DefaultWorldDef();
  def.materials = Materials();
  def.bodies = false;  // the replay's own line turns them on
  World w = io::ReplayWorld(r, "r.replay", def);
  io::History h;
  io::ReplayPlayer player(r);
  player.ApplyDue(w, h);
  const int64_t wood = Count(w, "wood");
  EXPECT_GT(wood, 100);
  w.Step();
  ASSERT_EQ(w.Bodies().size(), 1u) << "both parts are one piece";
  player.PlayToEnd(w, h);
  const std::vector<BodyInfo> bodies = w.Bodies();
  ASSERT_EQ(bodies.size(), 1u);
  int lowest = 0;
  for (const BodyCell& c : bodies[0].cells) lowest = std::max(lowest, c.y);
  EXPECT_EQ(lowest, 74) << "it fell onto the floor";
  EXPECT_EQ(Count(w, "wood"), wood) << "no cell lost or doubled";
  // The same without bodies: it stays where it was painted.
  r.bodies = false;
  World still = io::ReplayWorld(r, "r.replay", def);
  io::ReplayPlayer again(r);
  again.PlayToEnd(still, h);
  EXPECT_EQ(still.At(45, 20).material, Id("wood"));
  EXPECT_TRUE(still.Bodies().empty());
}

}  // namespace sandfall::test

namespace sandfall::test {
namespace {

/// An event of `type` with every field set, none to its default.
io::ReplayEvent Everything(io::ReplayEvent::Type type) {
  io::ReplayEvent e;
  e.step = 5, e.type = type, e.material = Id("sand");
  e.x0 = -3, e.y0 = 4, e.x1 = 100, e.y1 = -20;
  e.brush.radius = 7, e.brush.square = true, e.brush.density = 0.25f;
  e.brush.only_over = Id("water"), e.brush.direction = 3;
  e.wind_x = 1.5f, e.wind_y = -0.25f;
  return e;
}

/// The line `FormatReplay` writes for one event.
std::string LineOf(const io::ReplayEvent& e) {
  io::Replay r;
  r.events = {e};
  r.end = e.step;
  const std::string text = io::FormatReplay(r, *Materials());
  const size_t from = text.find("\n5 ") + 1;
  return text.substr(from, text.find('\n', from) - from);
}

}  // namespace

TEST(ReplayEvents, EveryEventHasOneFormFoundByItsTypeAndByItsWord) {
  const auto forms = io::detail::ReplayEventForms();
  ASSERT_EQ(forms.size(), static_cast<size_t>(io::ReplayEvent::Type::kBody) + 1);
  for (size_t i = 0; i < forms.size(); ++i) {
    const auto type = static_cast<io::ReplayEvent::Type>(i);
    EXPECT_EQ(forms[i].type, type) << forms[i].word;
    EXPECT_EQ(&io::detail::ReplayEventFormOf(type), &forms[i]) << forms[i].word;
    EXPECT_EQ(io::detail::FindReplayEventForm(forms[i].word), &forms[i]) << forms[i].word;
  }
  EXPECT_EQ(io::detail::FindReplayEventForm("dance"), nullptr);
}

TEST(ReplayEvents, EveryEventReadsBackAsItIsWritten) {
  for (const io::detail::ReplayEventForm& form : io::detail::ReplayEventForms()) {
    io::Replay r;
    r.events = {Everything(form.type)};
    r.end = 9;
    const std::string text = io::FormatReplay(r, *Materials());
    const io::Replay back = io::ParseReplay(text, "r.replay", *Materials());
    ASSERT_EQ(back.events.size(), 1u) << form.word;
    EXPECT_EQ(back.events[0].type, form.type) << form.word;
    EXPECT_EQ(io::FormatReplay(back, *Materials()), text) << "every field read back";
    const io::Replay again =
        io::ParseReplay(io::FormatReplay(back, *Materials()), "r.replay", *Materials());
    EXPECT_TRUE(again.events[0] == back.events[0]) << form.word;
  }
}

TEST(ReplayEvents, EachEventIsWrittenAsItsWordAndItsFieldsInOrder) {
  using Type = io::ReplayEvent::Type;
  const std::pair<Type, const char*> lines[] = {
      {Type::kBegin, "5 begin"},
      {Type::kLine, "5 line sand -3 4 100 -20 7 square 0.25 water down-right"},
      {Type::kRect, "5 rect sand -3 4 100 -20 0.25 water down-right"},
      {Type::kFill, "5 fill sand -3 4"},
      {Type::kClear, "5 clear"},
      {Type::kUndo, "5 undo"},
      {Type::kRedo, "5 redo"},
      {Type::kBlow, "5 blow -3 4 100 -20 1.5 -0.25 7"},
      {Type::kSpark, "5 spark -3 4 100 -20 7 square"},
      {Type::kBody, "5 body sand -3 4 100 -20 7 square 0.25 water down-right"},
  };
  for (const auto& [type, line] : lines) EXPECT_EQ(LineOf(Everything(type)), line);
  io::ReplayEvent up = Everything(Type::kLine);
  up.brush.direction = 0;
  EXPECT_EQ(LineOf(up), "5 line sand -3 4 100 -20 7 square 0.25 water") << "up goes unsaid";
}

}  // namespace sandfall::test
