// Test support: text grids <-> worlds.
#include "grid.h"

#include <gtest/gtest.h>

#include "sandfall/io.h"

namespace sandfall::test {
namespace {

constexpr std::pair<char, const char*> kAlphabet[] = {
    {'.', "empty"}, {'#', "wall"}, {'s', "sand"},   {'r', "stone"},
    {'w', "water"}, {'o', "oil"},  {'c', "cement"}, {'C', "concrete"},
    {'W', "wood"},  {'f', "fire"}, {'k', "smoke"},  {'v', "steam"}};

}  // namespace

std::shared_ptr<const MaterialTable> Materials() {
  return io::DefaultMaterials();
}

int Id(const std::string& name) {
  int id = Materials()->Find(name);
  EXPECT_GE(id, 0) << "no material " << name;
  return id;
}

World Empty(int w, int h, uint64_t seed, bool sleep, int threads) {
  WorldDef def = DefaultWorldDef();
  def.width = w, def.height = h, def.seed = seed, def.sleep = sleep, def.threads = threads;
  def.materials = Materials();
  return World(def);
}

World EmptyWithBodies(int w, int h) {
  WorldDef def = DefaultWorldDef();
  def.width = w, def.height = h, def.bodies = true;
  def.materials = Materials();
  return World(def);
}

World FromGrid(const std::vector<std::string>& rows, uint64_t seed, bool sleep, int threads) {
  World world =
      Empty(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()), seed, sleep, threads);
  for (int y = 0; y < static_cast<int>(rows.size()); ++y) {
    for (int x = 0; x < static_cast<int>(rows[static_cast<size_t>(y)].size()); ++x) {
      char ch = rows[static_cast<size_t>(y)][static_cast<size_t>(x)];
      bool found = false;
      for (auto [c, name] : kAlphabet) {
        if (c != ch) continue;
        if (c != '.') world.Set(x, y, Id(name));
        found = true;
      }
      EXPECT_TRUE(found) << "unknown grid character '" << ch << "'";
    }
  }
  return world;
}

std::vector<std::string> ToGrid(const World& world) {
  std::vector<std::string> rows;
  CellView cells = world.Cells();
  for (int y = 0; y < cells.height; ++y) {
    std::string row;
    for (int x = 0; x < cells.width; ++x) {
      const std::string& name = world.Materials().Def(cells.At(x, y).material).name;
      char ch = '?';
      for (auto [c, n] : kAlphabet)
        if (name == n) ch = c;
      row += ch;
    }
    rows.push_back(row);
  }
  return rows;
}

void Fill(World& world, int x0, int y0, int x1, int y1, const std::string& material) {
  int id = Id(material);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) world.Set(x, y, id);
}

void Walls(World& world) {
  const int w = world.Width(), h = world.Height();
  Fill(world, 0, 0, w - 1, 0, "wall");
  Fill(world, 0, h - 1, w - 1, h - 1, "wall");
  Fill(world, 0, 0, 0, h - 1, "wall");
  Fill(world, w - 1, 0, w - 1, h - 1, "wall");
}

int64_t Count(const World& world, const std::string& material) {
  return world.Counts()[static_cast<size_t>(world.Materials().Find(material))];
}

int64_t Burning(const World& world) {
  int64_t n = 0;
  CellView cells = world.Cells();
  for (int y = 0; y < cells.height; ++y)
    for (int x = 0; x < cells.width; ++x) n += cells.At(x, y).Burning() ? 1 : 0;
  return n;
}

std::string Show(const std::vector<std::string>& rows) {
  std::string s = "\n";
  for (const std::string& r : rows) s += r + "\n";
  return s;
}

}  // namespace sandfall::test
