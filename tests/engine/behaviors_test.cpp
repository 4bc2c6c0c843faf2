// Named behaviours: sources pour out what touched them first; drains swallow what touches them.
#include <gtest/gtest.h>

#include "grid.h"

namespace sandfall::test {

TEST(Behaviors, SourcePoursOutTheFirstMaterialThatTouchesIt) {
  World w = Empty(40, 60);
  Walls(w);
  Fill(w, 20, 5, 20, 5, "source");
  Fill(w, 20, 4, 20, 4, "water");  // rests on it, and primes it
  w.Step(300);
  EXPECT_GT(Count(w, "water"), 100);
  EXPECT_EQ(Count(w, "sand"), 0);
  EXPECT_EQ(Count(w, "source"), 1);
}

TEST(Behaviors, UnprimedSourceDoesNothingAndSleeps) {
  World w = Empty(40, 40);
  Fill(w, 20, 20, 20, 20, "source");
  w.Step(10);
  EXPECT_EQ(w.Particles(), 1);
  EXPECT_EQ(w.LastStepStats().chunks_awake, 0);
}

TEST(Behaviors, DrainSwallowsWhatTouchesIt) {
  World w = Empty(40, 60);
  Walls(w);
  Fill(w, 1, 58, 38, 58, "drain");
  Fill(w, 5, 5, 34, 30, "sand");
  Fill(w, 5, 31, 34, 40, "water");
  w.Step(1500);
  EXPECT_EQ(Count(w, "sand"), 0);
  EXPECT_EQ(Count(w, "water"), 0);
  EXPECT_EQ(Count(w, "drain"), 38);
  EXPECT_EQ(Count(w, "wall"), 40 * 2 + 58 * 2);
}

TEST(Behaviors, SourceAndDrainNeverSettle) {
  World w = Empty(60, 60);
  Walls(w);
  Fill(w, 30, 2, 30, 2, "source");
  Fill(w, 30, 1, 30, 1, "sand");
  Fill(w, 1, 58, 58, 58, "drain");
  w.Step(600);
  const int64_t sand = Count(w, "sand");
  w.Step(300);
  EXPECT_GT(Count(w, "sand"), 10);
  EXPECT_LT(Count(w, "sand"), sand * 2 + 100) << "what pours in drains away";
  EXPECT_GT(w.LastStepStats().chunks_awake, 0);
}

}  // namespace sandfall::test
