// Determinism: the same scene, seed and steps give the same world, whatever the thread count
// whether chunks sleep and whether the sweep takes its fast paths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "grid.h"
#include "sandfall/io.h"

namespace sandfall::test {
namespace {

World LoadDemo(const std::string& name, uint64_t seed, int threads, bool sleep,
               bool fast_paths = true) {
  WorldDef def = DefaultWorldDef();
  def.seed = seed, def.threads = threads, def.sleep = sleep, def.fast_paths = fast_paths;
  def.materials = Materials();
  return io::LoadScene(std::string(SANDFALL_SOURCE_DIR) + "/scenes/" + name, def);
}

std::vector<std::string> SceneNames() {
  std::vector<std::string> names;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(SANDFALL_SOURCE_DIR) + "/scenes"))
    if (e.path().extension() == ".png") names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST(Determinism, SameSeedGivesTheSameHash) {
  World a = LoadDemo("demo.png", 7, 1, true), b = LoadDemo("demo.png", 7, 1, true);
  a.Step(300);
  b.Step(300);
  EXPECT_EQ(a.Hash(), b.Hash());
}

TEST(Determinism, AnotherSeedGivesAnotherWorld) {
  World a = LoadDemo("demo.png", 1, 1, true), b = LoadDemo("demo.png", 2, 1, true);
  a.Step(100);
  b.Step(100);
  EXPECT_NE(a.Hash(), b.Hash());
}

TEST(Determinism, ThreadCountNeverChangesTheResult) {
  for (const char* name : {"demo.png", "sand_and_water.png"}) {
    World one = LoadDemo(name, 3, 1, true), two = LoadDemo(name, 3, 2, true),
          three = LoadDemo(name, 3, 3, true);
    for (int i = 0; i < 300; ++i) {
      one.Step(), two.Step(), three.Step();
      ASSERT_EQ(one.Hash(), two.Hash()) << name << " step " << i;
      ASSERT_EQ(one.Hash(), three.Hash()) << name << " step " << i;
    }
  }
}

// Every scene, stepped two ways that must give the same world, compared after every step: a
// test for each scene, so that each stays well within its time limit on a busy machine. The
// release suite steps each scene 1200 steps (20 s of game time: fires burn down, piles and pools
// settle, chunks fall asleep). Under the sanitizers a step costs five to ten times as much, and
// what they look for (a read or write out of bounds, undefined arithmetic) is in the code a step
// runs, not in how long the two runs agree, which the release suite shows: there each scene takes
// its first 300 steps (5 s, when most of what moves in it moves), still compared after every one.
#ifdef SANDFALL_SANITIZED
constexpr int kSceneSteps = 300;
#else
constexpr int kSceneSteps = 1200;
#endif

class EveryScene : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryScene, SleepingChunksNeverChangeTheResult) {
  // Stepped with sleeping chunks and with every chunk updated every step.
  World lazy = LoadDemo(GetParam(), 5, 1, true), busy = LoadDemo(GetParam(), 5, 1, false);
  for (int i = 0; i < kSceneSteps; ++i) {
    lazy.Step(), busy.Step();
    ASSERT_EQ(lazy.Hash(), busy.Hash()) << GetParam() << " step " << i;
  }
}

TEST_P(EveryScene, TheRowLoopsFastPathsNeverChangeTheResult) {
  // Stepped with the sweep's fast paths and with every particle through its rule.
  World fast = LoadDemo(GetParam(), 5, 1, true, true),
        ruled = LoadDemo(GetParam(), 5, 1, true, false);
  for (int i = 0; i < kSceneSteps; ++i) {
    fast.Step(), ruled.Step();
    ASSERT_EQ(fast.Hash(), ruled.Hash()) << GetParam() << " step " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Determinism, EveryScene, ::testing::ValuesIn(SceneNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param.substr(0, info.param.find('.'));
                           std::replace_if(
                               name.begin(), name.end(),
                               [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); },
                               '_');
                           return name;
                         });

TEST(Determinism, SleepingChunksNeverChangeABlast) {
  // A blast reads and writes further than any rule's reach; what it changes must still wake,
  // here in a world that has gone to sleep around two charges.
  auto build = [](bool sleep) {
    World w = Empty(300, 160, 9, sleep, 1);
    Walls(w);
    Fill(w, 1, 130, 298, 158, "sand");
    Fill(w, 40, 115, 99, 129, "gunpowder");
    Fill(w, 103, 115, 160, 129, "gunpowder");
    Fill(w, 170, 100, 290, 129, "water");
    Fill(w, 100, 95, 160, 114, "sand");
    w.Step(300);
    return w;
  };
  World lazy = build(true), busy = build(false);
  ASSERT_EQ(lazy.Hash(), busy.Hash());
  const int64_t charge = Count(lazy, "gunpowder");
  EXPECT_LT(lazy.LastStepStats().chunks_awake, 15) << "the world has mostly gone to sleep";
  for (World* w : {&lazy, &busy}) w->SetTemperature(130, 124, 400.0f);
  for (int i = 0; i < 400; ++i) {
    lazy.Step(), busy.Step();
    ASSERT_EQ(lazy.Hash(), busy.Hash()) << "step " << i;
  }
  EXPECT_LT(Count(lazy, "gunpowder"), charge / 2) << "the charges went off";
}

TEST(Determinism, SleepingChunksCostLittleOnceSettled) {
  World w = LoadDemo("oil_on_water.png", 1, 1, true);
  w.Step(1800);  // the water has sunk through the oil and both have come to rest
  EXPECT_EQ(w.LastStepStats().chunks_awake, 0);
  EXPECT_EQ(w.LastStepStats().cells_visited, 0);
}

// The hash of a fixed run. It changes only when the rules or the materials change on purpose:
// then update it here, in the same commit.
TEST(Determinism, KnownHashOfTheHourglass) {
  World w = LoadDemo("hourglass.png", 1, 2, true);
  w.Step(300);
  EXPECT_EQ(w.Hash(), 0x547b51796d40ccbcULL) << std::hex << w.Hash();
}

}  // namespace sandfall::test
