// Soak: random painting of random materials with random brushes, over worlds from 1x1 up to
// a few chunks, for thousands of steps each, in runs of a thousand. After every step every cell
// must be a valid particle, the materials that nothing creates or destroys must keep their counts,
// and two worlds with the same seed (one on one thread with sleeping chunks, one on two threads
// without) must agree. Now and then one of them goes through a save and a load.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>

#include "grid.h"
#include "sandfall/save.h"

namespace sandfall::test {
namespace {

struct Size {
  int w, h;
};

/// What a cell may hold; the empty string if it is a valid particle.
std::string CheckCell(const MaterialTable& table, const Cell& c) {
  if (c.material >= table.Size()) return "unknown material " + std::to_string(c.material);
  const MaterialDef& def = table.Def(c.material);
  if (def.kind == Kind::kEmpty && !(c == Cell{})) return "an empty cell with state";
  if (c.Burning() && def.flammability <= 0.0f) return def.name + " burning";
  if (def.kind == Kind::kStatic && c.Speed() != 0) return def.name + " moving";
  if (def.behavior == "source" && c.timer >= table.Size()) return "source of an unknown material";
  return "";
}

void ExpectValid(const World& world, uint64_t step) {
  const MaterialTable& table = world.Materials();
  CellView v = world.Cells();
  for (int y = 0; y < v.height; ++y)
    for (int x = 0; x < v.width; ++x) {
      std::string bad = CheckCell(table, v.At(x, y));
      ASSERT_EQ(bad, "") << "cell (" << x << ", " << y << ") after step " << step;
      const float t = world.Temperature(x, y);
      ASSERT_TRUE(t >= kMinTemperature && t <= kMaxTemperature)
          << table.Def(v.At(x, y).material).name << " at " << t << " C, cell (" << x << ", " << y
          << ") after step " << step;
    }
  std::vector<int64_t> counts = world.Counts();
  int64_t total = 0;
  for (int64_t n : counts) total += n;
  ASSERT_EQ(total, int64_t{world.Width()} * world.Height());
  ASSERT_EQ(world.Particles(), total - counts[0]);
}

/// Where two worlds of the same size first differ, for a failure message.
std::string FirstDifference(const World& a, const World& b) {
  for (int y = 0; y < a.Height(); ++y)
    for (int x = 0; x < a.Width(); ++x) {
      const Cell &ca = a.At(x, y), &cb = b.At(x, y);
      if (ca == cb && a.Temperature(x, y) == b.Temperature(x, y)) continue;
      auto show = [&](const World& w, const Cell& c) {
        return w.Materials().Def(c.material).name + " " + std::to_string(c.shade) + "/" +
               std::to_string(c.timer) + "/" + std::to_string(c.state) + " at " +
               std::to_string(w.Temperature(x, y)) + " C";
      };
      return "(" + std::to_string(x) + ", " + std::to_string(y) + "): " + show(a, ca) + " vs " +
             show(b, cb);
    }
  return "no cell differs";
}

/// Random edits, the same for both worlds of a run.
class Painter {
 public:
  Painter(uint64_t seed, std::vector<int> materials)
      : rng_(seed), materials_(std::move(materials)) {}

  int Below(int n) { return static_cast<int>(rng_() % static_cast<uint64_t>(n)); }

  /// One edit, applied to both worlds.
  void Edit(World& a, World& b) {
    const int w = a.Width(), h = a.Height();
    // Coordinates reach a little outside the world: painting there must clip.
    auto x = [&] { return Below(w + 8) - 4; };
    auto y = [&] { return Below(h + 8) - 4; };
    const int material =
        materials_[static_cast<size_t>(Below(static_cast<int>(materials_.size())))];
    Brush brush;
    brush.radius = Below(4) == 0 ? 0 : Below(14);
    brush.square = Below(2) == 0;
    brush.density = std::array{1.0f, 0.5f, 0.08f}[static_cast<size_t>(Below(3))];
    brush.only_over = Below(4) == 0 ? Below(2) - 1 : -1;
    const int tool = Below(10);
    if (tool < 5) {
      const int cx = x(), cy = y();
      a.Paint(cx, cy, material, brush);
      b.Paint(cx, cy, material, brush);
    } else if (tool < 7) {
      const int x0 = x(), y0 = y(), x1 = x(), y1 = y();
      a.PaintLine(x0, y0, x1, y1, material, brush);
      b.PaintLine(x0, y0, x1, y1, material, brush);
    } else if (tool < 8) {
      const int x0 = x(), y0 = y(), x1 = x(), y1 = y();
      a.PaintRect(x0, y0, x1, y1, material, brush);
      b.PaintRect(x0, y0, x1, y1, material, brush);
    } else if (tool < 9) {
      const int fx = Below(w), fy = Below(h);
      a.Fill(fx, fy, material);
      b.Fill(fx, fy, material);
    } else {
      const int sx = Below(w), sy = Below(h);
      a.Set(sx, sy, material);
      b.Set(sx, sy, material);
    }
  }

 private:
  std::mt19937_64 rng_;
  std::vector<int> materials_;
};

/// An empty world for the soak, with rigid bodies or without.
World SoakWorld(Size size, uint64_t seed, bool bodies, bool sleep, int threads) {
  WorldDef def = DefaultWorldDef();
  def.width = size.w, def.height = size.h, def.seed = seed, def.sleep = sleep;
  def.threads = threads, def.bodies = bodies, def.materials = Materials();
  return World(def);
}

/// Runs `steps` steps of random painting; `conserved` says whether the materials used are ones
/// that no step creates or destroys, so their counts must hold across every step. `most` is set
/// to the most rigid bodies seen in one world at once (looked at every 50th step).
void RunSoak(Size size, const std::vector<std::string>& names, int steps, uint64_t seed,
             bool conserved, bool bodies, size_t* most = nullptr) {
  std::vector<int> ids;
  for (const std::string& n : names) ids.push_back(Id(n));
  World a = SoakWorld(size, seed, bodies, /*sleep=*/true, /*threads=*/1);
  World b = SoakWorld(size, seed, bodies, /*sleep=*/false, /*threads=*/2);
  Painter painter(seed * 7919 + static_cast<uint64_t>(size.w) * 131 + size.h, ids);
  for (int i = 0; i < steps; ++i) {
    // Bursts of painting, then quiet stretches in which chunks fall asleep.
    const bool painting = (i / 200) % 3 != 2;
    if (painting && painter.Below(6) == 0) painter.Edit(a, b);
    if (painter.Below(1500) == 0) {
      a.Clear();
      b.Clear();
    }
    if (i % 997 == 500) {
      // Both through a save: a rigid body moving when saved goes on from the save as every load
      // of it does, not exactly as the run that saved it (Box2D's contacts are not saved).
      WorldDef def = DefaultWorldDef();
      def.materials = Materials(), def.threads = 1, def.sleep = true, def.bodies = bodies;
      a = io::DecodeWorld(io::EncodeWorld(a), "soak.sand", def);
      def.threads = 2, def.sleep = false;
      b = io::DecodeWorld(io::EncodeWorld(b), "soak.sand", def);
    }
    const std::vector<int64_t> before = a.Counts();
    a.Step();
    b.Step();
    ASSERT_NO_FATAL_FAILURE(ExpectValid(a, a.StepCount()));
    if (conserved) {
      ASSERT_EQ(a.Counts(), before) << "counts changed in step " << a.StepCount();
    }
    ASSERT_EQ(a.Hash(), b.Hash()) << "the two runs parted in step " << a.StepCount() << " at "
                                  << size.w << "x" << size.h << ": " << FirstDifference(a, b);
    if (most != nullptr && i % 50 == 0) *most = std::max(*most, a.Bodies().size());
  }
  ASSERT_NO_FATAL_FAILURE(ExpectValid(b, b.StepCount()));
}

// Sizes that are a single cell, a single row or column, thinner than a chunk, and across
// chunk and stripe boundaries (chunks are 64x64, stripes 128 wide).
const Size kSizes[] = {{1, 1}, {1, 40},   {40, 1},   {2, 150},  {150, 2},
                       {3, 3}, {67, 129}, {130, 65}, {257, 190}};

const std::vector<std::string> kConserved = {"empty", "wall", "wet_sand", "stone",
                                             "water", "oil",  "wood"};

// Each size soaks in kParts runs of kPartSteps steps, each its own test with its own seed: as
// many edits as one long run, in tests short enough to stay well within their time limit under
// the sanitizers of a busy machine. A long run is no more thorough: the world is cleared every
// 1500 steps or so, and every run has its save and load and its quiet stretch.
constexpr int kParts = 3;
constexpr int kPartSteps = 1000;

struct Part {
  Size size;
  int part;  // 0 .. kParts - 1
};
void PrintTo(const Part& p, std::ostream* os) {
  *os << p.size.w << "x" << p.size.h << " part " << p.part;
}

std::vector<Part> Parts() {
  std::vector<Part> parts;
  for (const Size& size : kSizes)
    for (int part = 0; part < kParts; ++part) parts.push_back({size, part});
  return parts;
}

// The sizes soak without rigid bodies (the soak of each size would take several times as long
// with them, under the sanitizers of the full CI too long); the soak below has them.
class Soak : public ::testing::TestWithParam<Part> {};

TEST_P(Soak, ConservedMaterialsKeepTheirCountsAndBothRunsAgree) {
  const uint64_t seed = 11 + 100 * static_cast<uint64_t>(GetParam().part);
  RunSoak(GetParam().size, kConserved, kPartSteps, seed, true, /*bodies=*/false);
}

TEST_P(Soak, EveryMaterialLeavesValidCellsAndBothRunsAgree) {
  std::vector<std::string> all;
  for (const MaterialDef& m : Materials()->Defs()) all.push_back(m.name);
  const uint64_t seed = 12 + 100 * static_cast<uint64_t>(GetParam().part);
  RunSoak(GetParam().size, all, kPartSteps, seed, false, /*bodies=*/false);
}

// Wood painted into water, oil, wet sand and stone, with rigid bodies: the pieces that come
// loose float, sink and jostle, and no cell is lost or made, on one thread or two, through saves.
// Across a stripe boundary (128 cells) and two chunks.
TEST(SoakWithBodies, ConservedMaterialsKeepTheirCountsAndBothRunsAgree) {
  size_t most = 0;
  RunSoak({130, 65}, kConserved, 3000, 11, true, /*bodies=*/true, &most);
  EXPECT_GT(most, 0u) << "no piece came loose";
}

INSTANTIATE_TEST_SUITE_P(Sizes, Soak, ::testing::ValuesIn(Parts()),
                         [](const ::testing::TestParamInfo<Part>& info) {
                           const Part& p = info.param;
                           return std::to_string(p.size.w) + "x" + std::to_string(p.size.h) +
                                  "_part" + std::to_string(p.part);
                         });

}  // namespace
}  // namespace sandfall::test
