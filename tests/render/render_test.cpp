// The renderer: each world drawn in its own table's colours, whatever was drawn before it and
// wherever its table lies in memory; the light of fire, lava and charge; and a fixed world drawn
// to the same pixels, whatever the renderer does to be fast and on however many threads.
#include "sandfall/render.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <new>
#include <thread>
#include <vector>

#include "grid.h"
#include "sandfall/io.h"

namespace sandfall::render {
namespace {

/// The built-in materials with the wall's colour set to `rgb`.
std::vector<MaterialDef> WallOf(uint32_t rgb) {
  const auto builtin = io::DefaultMaterials();
  std::vector<MaterialDef> defs(builtin->Defs().begin(), builtin->Defs().end());
  defs[static_cast<size_t>(builtin->Find("wall"))].color = rgb;
  return defs;
}

/// A 4x4 world of wall of `table`'s colours, drawn.
std::vector<uint8_t> DrawnWall(std::shared_ptr<const MaterialTable> table) {
  WorldDef def = DefaultWorldDef();
  def.width = def.height = 4;
  def.materials = std::move(table);
  World world(def);
  test::Fill(world, 0, 0, 3, 3, "wall");
  std::vector<uint8_t> rgba(4 * 4 * 4);
  Render(world, rgba);
  return rgba;
}

/// The same, drawn on a thread that has drawn nothing before.
std::vector<uint8_t> DrawnWallAfresh(std::shared_ptr<const MaterialTable> table) {
  std::vector<uint8_t> rgba;
  std::thread([&] { rgba = DrawnWall(table); }).join();
  return rgba;
}

TEST(Render, ATableMadeWhereAFreedOneLayIsDrawnInItsOwnColours) {
  // Two tables, the second made in the very memory the first was freed from (as a reloaded
  // materials file may be), their walls red and blue.
  const auto reactions = io::DefaultMaterials()->Reactions();
  alignas(MaterialTable) unsigned char memory[sizeof(MaterialTable)];
  auto in_memory = [&](uint32_t wall) {
    const auto* t = new (memory)
        MaterialTable(WallOf(wall), std::vector<ReactionDef>(reactions.begin(), reactions.end()));
    return std::shared_ptr<const MaterialTable>(
        t, [](const MaterialTable* m) { m->~MaterialTable(); });
  };
  std::vector<uint8_t> red;
  {
    auto table = in_memory(0xc03020);
    red = DrawnWall(table);
  }
  auto blue = in_memory(0x2040c0);
  ASSERT_EQ(static_cast<const void*>(blue.get()), static_cast<const void*>(memory));
  const std::vector<uint8_t> drawn = DrawnWall(blue);
  EXPECT_EQ(drawn, DrawnWallAfresh(blue)) << "the blue table's walls, not the red one's";
  EXPECT_NE(drawn, red);
  EXPECT_GT(drawn[2], drawn[0]) << "blue";
}

TEST(Render, WorldsOfTwoTablesDrawnInTurnEachHaveTheirOwnColours) {
  const auto reactions = io::DefaultMaterials()->Reactions();
  const std::vector<ReactionDef> rs(reactions.begin(), reactions.end());
  auto red = std::make_shared<const MaterialTable>(WallOf(0xc03020), rs);
  auto blue = std::make_shared<const MaterialTable>(WallOf(0x2040c0), rs);
  const std::vector<uint8_t> red_alone = DrawnWallAfresh(red), blue_alone = DrawnWallAfresh(blue);
  ASSERT_NE(red_alone, blue_alone);
  for (int frame = 0; frame < 3; ++frame) {
    EXPECT_EQ(DrawnWall(red), red_alone);
    EXPECT_EQ(DrawnWall(blue), blue_alone);
  }
}

/// FNV-1a over the picture's bytes.
uint64_t PictureHash(const std::vector<uint8_t>& rgba) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (uint8_t b : rgba) h = (h ^ b) * 0x100000001b3ULL;
  return h;
}

std::vector<uint8_t> Drawn(const World& world, RenderOptions options = {}) {
  std::vector<uint8_t> rgba(static_cast<size_t>(world.Width()) * world.Height() * 4);
  Render(world, rgba, options);
  return rgba;
}

/// One pixel's red, green and blue.
std::array<int, 3> PixelAt(const std::vector<uint8_t>& rgba, const World& world, int x, int y) {
  const size_t i = (static_cast<size_t>(y) * world.Width() + x) * 4;
  return {rgba[i], rgba[i + 1], rgba[i + 2]};
}

/// A world of everything that is drawn more than its colour, made without a step: flames of
/// every age, burning wood, lava and red-hot stone, methane and smoke over the sky, a copper
/// wire carrying a pulse and one that carries none, water (which conducts), sand; its size is no
/// multiple of the glow's blocks, and a flame sits in each corner. `threads`: the world's, which
/// the picture is drawn on.
World Lights(int threads = 1) {
  World world = test::Empty(203, 121, 1, true, threads);
  test::Fill(world, 0, 100, 202, 120, "water");
  test::Fill(world, 20, 80, 60, 99, "sand");
  test::Fill(world, 70, 90, 110, 99, "lava");
  test::Fill(world, 120, 70, 140, 99, "stone");
  for (int y = 70; y < 100; ++y)
    for (int x = 120; x <= 140; ++x) world.SetTemperature(x, y, 400.0f + 30.0f * (y - 70));
  test::Fill(world, 150, 40, 154, 99, "wood");
  for (int y = 40; y < 70; ++y)
    for (int x = 150; x <= 154; ++x) {
      Cell c = world.At(x, y);
      c.state |= Cell::kBurning;
      c.timer = static_cast<uint8_t>(y);
      world.SetCell(x, y, c);
    }
  const int fire = test::Id("fire");
  for (int i = 0; i < 60; ++i) {
    world.Set(160 + i % 20, 50 + i / 20, fire);
    Cell c = world.At(160 + i % 20, 50 + i / 20);
    c.timer = static_cast<uint8_t>(4 * i), c.shade = static_cast<uint8_t>(17 * i);
    world.SetCell(160 + i % 20, 50 + i / 20, c);
  }
  for (const auto& [x, y] : {std::pair{0, 0}, {202, 0}, {0, 120}, {202, 120}})
    world.Set(x, y, fire);
  test::Fill(world, 10, 10, 40, 30, "methane");
  test::Fill(world, 50, 10, 80, 30, "smoke");
  test::Fill(world, 90, 20, 190, 20, "copper");
  test::Fill(world, 90, 25, 190, 25, "copper");
  Brush dab;
  dab.radius = 0;
  world.Spark(90, 20, dab);
  return world;
}

TEST(Render, AFixedWorldOfLightsIsDrawnToTheSamePixels) {
  // The hashes of the pictures this world has always been drawn as: a change of the renderer
  // that changes one pixel of them changes what the player sees, and says so in its commit.
  const World world = Lights();
  EXPECT_EQ(PictureHash(Drawn(world)), 0x3d43ea29261b956cULL);
  RenderOptions flat;
  flat.glow = false;
  EXPECT_EQ(PictureHash(Drawn(world, flat)), 0xef5bdc9580563da7ULL);
}

TEST(Render, APictureIsTheSameDrawnOnAnyNumberOfThreads) {
  // Drawn in bands of rows on the world's threads (the glow's blocks summed, blurred and added
  // band by band), or on the calling thread alone: the same pixels.
  for (int threads = 1; threads <= 5; ++threads) {
    const World world = Lights(threads);
    EXPECT_EQ(PictureHash(Drawn(world)), 0x3d43ea29261b956cULL) << threads << " threads";
    RenderOptions alone;
    alone.threads = false;
    EXPECT_EQ(PictureHash(Drawn(world, alone)), 0x3d43ea29261b956cULL) << threads << " threads";
  }
  // A taller world ablaze in many bands: lava under trunks of wood it sets alight.
  std::vector<uint64_t> hashes;
  for (int threads : {1, 2, 3}) {
    World world = test::Empty(257, 450, 7, true, threads);
    test::Fill(world, 0, 380, 256, 449, "lava");
    for (int x = 3; x < 257; x += 11) test::Fill(world, x, 60, x + 4, 379, "wood");
    world.Step(90);
    RenderOptions alone;
    alone.threads = false;
    hashes.push_back(PictureHash(Drawn(world)));
    EXPECT_EQ(hashes.back(), PictureHash(Drawn(world, alone))) << threads << " threads";
  }
  EXPECT_EQ(hashes[0], hashes[1]);
  EXPECT_EQ(hashes[0], hashes[2]);
}

TEST(Render, AFireLightsTheDarkNearItAndNotFarAway) {
  World world = test::Empty(300, 100);
  test::Fill(world, 10, 45, 14, 55, "fire");
  RenderOptions flat;
  flat.glow = false;
  const std::vector<uint8_t> lit = Drawn(world), dark = Drawn(world, flat);
  const auto near_lit = PixelAt(lit, world, 30, 50), near_dark = PixelAt(dark, world, 30, 50);
  EXPECT_GT(near_lit[0], near_dark[0] + 10) << "red light 16 cells from the flames";
  EXPECT_EQ(PixelAt(lit, world, 250, 50), PixelAt(dark, world, 250, 50)) << "none 236 cells off";
}

TEST(Render, ACopperWireShowsAPulseOnlyWhereItIs) {
  World world = test::Empty(60, 20);
  test::Fill(world, 5, 10, 54, 10, "copper");
  const std::vector<uint8_t> before = Drawn(world);
  Brush dab;
  dab.radius = 0;
  ASSERT_EQ(world.Spark(5, 10, dab), 1);
  const std::vector<uint8_t> after = Drawn(world);
  const auto pulse = PixelAt(after, world, 5, 10);
  EXPECT_GT(pulse[0], 200) << "bright yellow where the pulse is";
  EXPECT_GT(pulse[1], 180);
  EXPECT_EQ(PixelAt(after, world, 50, 10), PixelAt(before, world, 50, 10))
      << "the wire far from the pulse as it was";
}

/// The pixel (x, y) of an RGBA picture `w` wide, as 0xRRGGBB.
uint32_t Pixel(const std::vector<uint8_t>& rgba, int w, int x, int y) {
  const uint8_t* p = &rgba[(static_cast<size_t>(y) * w + x) * 4];
  return (uint32_t{p[0]} << 16) | (uint32_t{p[1]} << 8) | p[2];
}

TEST(Render, TheHeatAndAirViewsDrawTheWorldAloneWithNoLegendOverIt) {
  // An empty world at room temperature and no wind is dark in both views, its bottom rows too:
  // no bar of colours, no white ticks or digits.
  WorldDef def = DefaultWorldDef();
  def.width = 240, def.height = 120;
  def.materials = io::DefaultMaterials();
  World world(def);
  for (View view : {View::kHeat, View::kAir}) {
    std::vector<uint8_t> rgba(240 * 120 * 4);
    Render(world, rgba, RenderOptions{.view = view});
    for (int y = 100; y < 120; ++y)
      for (int x = 0; x < 240; ++x) {
        const uint32_t p = Pixel(rgba, 240, x, y);
        ASSERT_TRUE((p >> 16) < 100 && ((p >> 8) & 255) < 100 && (p & 255) < 100)
            << "(" << x << ", " << y << ") is #" << std::hex << p;
      }
  }
}

TEST(Render, TheHeatLegendRunsFromColdToHotUnderItsLabels) {
  ASSERT_TRUE(HasLegend(View::kHeat));
  const int w = 300;
  std::vector<uint8_t> strip(w * kLegendRows * 4);
  RenderLegend(View::kHeat, w, strip);
  const int bar = kLegendRows - 3;  // a row inside the bar
  auto near = [](uint32_t a, uint32_t b) {
    for (int shift : {0, 8, 16})
      if (std::abs(static_cast<int>((a >> shift) & 255) - static_cast<int>((b >> shift) & 255)) >
          16)
        return false;
    return true;
  };
  EXPECT_TRUE(near(Pixel(strip, w, 2, bar), HeatLegend().front().rgb)) << "coldest at the left";
  EXPECT_TRUE(near(Pixel(strip, w, w - 3, bar), HeatLegend().back().rgb)) << "hottest at the right";
  int label = 0;
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < w; ++x) label += Pixel(strip, w, x, y) == 0xffffff;
  EXPECT_GT(label, 7 * 8) << "each stop's temperature, in white digits above the bar";
}

TEST(Render, TheAirLegendRunsFromSuctionToPressure) {
  ASSERT_TRUE(HasLegend(View::kAir));
  EXPECT_FALSE(HasLegend(View::kMaterials));
  const int w = 200;
  std::vector<uint8_t> strip(w * kLegendRows * 4);
  RenderLegend(View::kAir, w, strip);
  const uint32_t low = Pixel(strip, w, 3, kLegendRows - 3),
                 high = Pixel(strip, w, w - 4, kLegendRows - 3);
  EXPECT_GT(low & 0xff, low >> 16) << "blue at the left";
  EXPECT_GT(high >> 16, high & 0xff) << "red at the right";
}

}  // namespace
}  // namespace sandfall::render
