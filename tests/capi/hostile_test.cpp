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
