// Hostile input through the C API (the page's way in): each hole a probe found, met as a C
// caller or the page meets it. Bad input is a status and one line in sf_last_error(), never a
// crash, an abort or a hang. The inputs are made here. Runs natively and under node (tests/web).
#include <gtest/gtest.h>

#include <string>

#include "handles.h"
#include "sandfall/sandfall.h"

namespace {

using capi_test::Empty;
using capi_test::Materials;
using capi_test::World;

TEST(CApiHostile, ABodyStrokeTooBigForABodyStaysAndTheStepSaysWhy) {
  Materials m;
  sf_set_bodies(1);
  World w = Empty(m.p, 400, 300);
  const int wood = sf_materials_find(m.p, "wood");
  const sf_brush brush{150, 1, 0.5f, -1};  // 301 cells a side, sprinkled at half density
  sf_world_begin_stroke(w.p);
  ASSERT_EQ(sf_world_body(w.p, 200, 150, 200, 150, wood, &brush), SF_OK) << sf_last_error();
  EXPECT_EQ(sf_world_count(w.p, wood), 301 * 300) << "laid down whole, to the world's bottom";
  sf_world_step(w.p, 2);
  EXPECT_EQ(sf_world_body_count(w.p), 0);
  EXPECT_EQ(std::string(sf_world_step_note(w.p)),
            "a body is at most 4096 cells and 128 a side: this piece stays put, static");
  sf_world_step(w.p, 1);
  EXPECT_EQ(std::string(sf_world_step_note(w.p)), "") << "said once";
  EXPECT_EQ(sf_world_material_at(w.p, 200, 150), wood) << "it stays where it was painted";
}

}  // namespace

namespace {

/// A replay parsed under `m`; its handle freed at the end of the test.
struct Replay {
  sf_replay* p = nullptr;
  Replay(const sf_materials* m, const std::string& text) {
    EXPECT_EQ(sf_replay_parse(m, text.data(), text.size(), "r.replay", &p), SF_OK)
        << sf_last_error();
  }
  ~Replay() { sf_replay_free(p); }
};

std::string Repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

TEST(CApiHostile, AReplayThatAsksForTooMuchWorkIsRefusedAtItsLineAsTheCommandLineRefusesIt) {
  // 200 clears of an 8192x8192 world took 42 s inside sf_replay_start. Each clear is twice the
  // world's 2^26 cells of work: the 65th passes 2^33, on line 67.
  Materials m;
  Replay r(m.p, "sandfall-replay 1\nsize 8192 8192\n" + Repeat("0 clear\n", 200) + "end 0\n");
  ASSERT_NE(r.p, nullptr);
  sf_world* w = nullptr;
  EXPECT_EQ(sf_replay_start(r.p, nullptr, &w), SF_ERROR_INPUT);
  EXPECT_EQ(w, nullptr);
  const std::string e = sf_last_error();
  EXPECT_EQ(e.rfind("r.replay:67: the replay asks for too much work", 0), 0u) << e;
  // Of a scene, in the scene's size: a rectangle over a 1000x1000 world is 2 million cells of
  // work (painted, and kept for undo), so the 4295th passes 2^33, on line 4297.
  World scene = Empty(m.p, 1000, 1000);
  Replay of(m.p, "sandfall-replay 1\nscene big.png\n" +
                     Repeat("0 rect sand 0 0 999 999 1 any\n", 5000) + "end 0\n");
  EXPECT_EQ(sf_replay_start(of.p, scene.p, &w), SF_ERROR_INPUT);
  EXPECT_EQ(w, nullptr);
  const std::string s = sf_last_error();
  EXPECT_EQ(s.rfind("r.replay:4297: the replay asks for too much work", 0), 0u) << s;
}

}  // namespace
