// The undo history: exact restores, bodies and all, within its bounds of steps and memory.
#include "sandfall/history.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "grid.h"

namespace sandfall::test {
namespace {

/// A world no compressor can shrink: every cell a random material and shade.
World Noise(int w, int h, uint32_t seed) {
  World world = Empty(w, h);
  std::mt19937 rng(seed);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      Cell c{static_cast<uint8_t>(1 + rng() % 3), static_cast<uint8_t>(rng()), 0, 0};
      world.SetCell(x, y, c);
    }
  return world;
}

}  // namespace

TEST(History, UndoAndRedoRestoreTheWorldExactly) {
  World w = Empty(80, 60);
  Fill(w, 10, 10, 30, 20, "sand");
  w.Step(20);
  io::History h;
  const uint64_t before = w.Hash();
  h.Push(w);
  Brush b;
  b.radius = 8;
  w.Paint(40, 30, Id("water"), b);
  const uint64_t after = w.Hash();
  ASSERT_NE(before, after);
  EXPECT_TRUE(h.Undo(w));
  EXPECT_EQ(w.Hash(), before);
  EXPECT_TRUE(h.Redo(w));
  EXPECT_EQ(w.Hash(), after);
  EXPECT_FALSE(h.Redo(w));
}

TEST(History, UndoBringsBackTheBodiesAsTheyWere) {
  World w = EmptyWithBodies(80, 60);
  Walls(w);
  Fill(w, 20, 20, 40, 23, "wood");  // a plank on a stalk from the ceiling...
  Fill(w, 30, 1, 30, 19, "wood");
  Fill(w, 30, 10, 30, 10, "empty");  // ... cut
  w.Step(10);                        // falling
  const std::vector<BodyInfo> falling = w.Bodies();
  ASSERT_EQ(falling.size(), 1u);
  const uint64_t before = w.Hash();
  io::History h;
  h.Push(w);
  Brush b;
  b.radius = 3;
  w.Paint(60, 10, Id("sand"), b);
  w.Step(200);  // landed
  ASSERT_TRUE(h.Undo(w));
  EXPECT_EQ(w.Hash(), before);
  EXPECT_EQ(w.Bodies(), falling);
  w.Step(200);  // and it falls again
  EXPECT_GT(w.Bodies()[0].y, falling[0].y + 20.0f);
}

TEST(History, KeepsAtLeastFiftyStepsWithinItsBound) {
  World w = Empty(200, 200);
  io::History h(100, 64u << 20);
  Brush b;
  b.radius = 3;
  uint64_t after_twenty = 0;
  for (int i = 0; i < 120; ++i) {
    if (i == 20) after_twenty = w.Hash();
    h.Push(w);
    w.Paint(i, i, Id("wall"), b);
  }
  EXPECT_EQ(h.UndoSteps(), 100);
  EXPECT_LT(h.Bytes(), size_t{64} << 20);
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(h.Undo(w));
  EXPECT_FALSE(h.Undo(w)) << "the oldest steps were let go";
  EXPECT_EQ(w.Hash(), after_twenty) << "100 undos go back to just after the 20th stroke";
}

TEST(History, TheBoundCountsTheMemorySnapshotsHold) {
  // 256x256 noise packs to about 2 bytes a cell: a 2 MiB bound holds a few snapshots, and what
  // the history holds, counted as the memory its buffers take, stays within it.
  World w = Noise(256, 256, 1);
  io::History h(100, 2u << 20);
  std::vector<uint64_t> hashes;
  for (int i = 0; i < 30; ++i) {
    hashes.push_back(w.Hash());
    h.Push(w);
    w = Noise(256, 256, static_cast<uint32_t>(i + 2));
    ASSERT_LE(h.Bytes(), size_t{2} << 20) << "after " << i + 1 << " pushes";
  }
  ASSERT_GE(h.UndoSteps(), 1);
  ASSERT_LT(h.UndoSteps(), 30) << "the bound let old steps go";
  const int kept = h.UndoSteps();
  for (int i = 0; i < kept; ++i) {
    ASSERT_TRUE(h.Undo(w));
    EXPECT_EQ(w.Hash(), hashes[hashes.size() - 1 - static_cast<size_t>(i)]) << i;
    EXPECT_LE(h.Bytes(), size_t{2} << 20) << "redo steps count too";
  }
  EXPECT_FALSE(h.Undo(w));
  while (h.Redo(w)) EXPECT_LE(h.Bytes(), size_t{2} << 20);
}

TEST(History, ASnapshotOfAnEmptyWorldIsSmall) {
  // A snapshot's buffer is the size of what it packs to, not zstd's worst case (32 MiB here).
  World w = Empty(2048, 2048);
  io::History h;
  for (int i = 0; i < 10; ++i) h.Push(w);
  EXPECT_LT(h.Bytes(), size_t{10} << 20);
  EXPECT_EQ(h.UndoSteps(), 10);
  EXPECT_TRUE(h.Undo(w));
  EXPECT_EQ(Count(w, "empty"), 2048 * 2048);
}

}  // namespace sandfall::test
