// The catalogue of experiments itself (tools/experiments.h): its files, its sizes, and the
// experiments that show things as they always were (gas, acid, sand and the layers of a jar).
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "experiments.h"
#include "grid.h"
#include "sandfall/io.h"

namespace sandfall::test {
namespace {

using experiments::Lab;
using Variant = experiments::Setup;  // (gtest's Test has a Setup of its own)

TEST(Catalogue, HasSixteenExperimentsOrMoreEachNamedOnce) {
  std::set<std::string_view> names;
  for (const experiments::Experiment& e : experiments::Catalogue())
    EXPECT_TRUE(names.insert(e.name).second) << e.name;
  EXPECT_GE(names.size(), 16u);
}

TEST(Catalogue, TheCommittedReplaysAreWhatTheCatalogueBuilds) {
  // make_experiments writes them; run it (or scripts/experiments-sheet.sh) after a change.
  for (const experiments::Experiment& e : experiments::Catalogue()) {
    const std::string path =
        std::string(SANDFALL_SOURCE_DIR) + "/scenes/experiments/" + std::string(e.name) + ".replay";
    std::ifstream in(path);
    ASSERT_TRUE(in) << path << " is missing";
    std::stringstream file;
    file << in.rdbuf();
    EXPECT_EQ(file.str(), io::FormatReplay(experiments::Build(e), *Materials())) << path;
  }
}

TEST(Catalogue, EveryExperimentPlaysAtAnotherSizeAndSeed) {
  for (const experiments::Experiment& e : experiments::Catalogue()) {
    Lab lab(e.name, Variant{e.width * 5 / 4, e.height * 5 / 4, 0, 3});
    lab.Seconds(2);
    EXPECT_GT(lab.world.Particles(), 0) << e.name;
  }
}

TEST(MethaneInASealedRoom, RisesToTheCeilingAndBurnsInOneFlash) {
  Lab lab("methane_in_a_sealed_room");
  lab.Seconds(5);
  const int64_t gas = Count(lab.world, "methane");
  ASSERT_GT(gas, 200);
  lab.Seconds(6);  // lit at 5 s
  EXPECT_LT(Count(lab.world, "methane"), gas / 10) << "gone within a second";
  EXPECT_GT(Count(lab.world, "smoke"), gas / 4);
}

TEST(AcidInAGlassJar, EatsTheStoneButNotTheJar) {
  Lab lab("acid_in_a_glass_jar");
  const int64_t glass = Count(lab.world, "glass"), stone = Count(lab.world, "stone");
  lab.Seconds(60);
  EXPECT_LT(Count(lab.world, "stone"), stone / 10);
  EXPECT_EQ(Count(lab.world, "glass"), glass);
}

TEST(BeachUnderALake, TheSandTheLakeTouchesIsWetAndTheLakeStays) {
  Lab lab("beach_under_a_lake");
  const int64_t water = Count(lab.world, "water");
  lab.Seconds(60);
  EXPECT_GT(Count(lab.world, "wet_sand"), 20);
  EXPECT_GT(Count(lab.world, "water"), water * 9 / 10);
}

TEST(LayersSettle, SandWaterAndOilSettleByDensity) {
  Lab lab("layers_settle");
  lab.Seconds(60);
  // Down the jar's middle column: oil over water over sand (dry or wet).
  const int cx = lab.setup().width / 2;
  auto mean_row = [&](std::initializer_list<const char*> materials) {
    double sum = 0;
    int n = 0;
    for (int y = 0; y < lab.world.Height(); ++y)
      for (int x = cx - 30; x <= cx + 30; ++x)
        for (const char* m : materials)
          if (lab.world.At(x, y).material == Id(m)) sum += y, ++n;
    return n > 0 ? sum / n : -1.0;
  };
  const double oil = mean_row({"oil"}), water = mean_row({"water"});
  const double sand = mean_row({"sand", "wet_sand"});
  EXPECT_LT(oil, water);
  EXPECT_LT(water, sand);
}

}  // namespace
}  // namespace sandfall::test
