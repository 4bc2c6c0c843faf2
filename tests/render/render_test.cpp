// The renderer's palettes: each world is drawn in its own table's colours, whatever was drawn
// before it and wherever its table lies in memory.
#include "sandfall/render.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace sandfall::render
