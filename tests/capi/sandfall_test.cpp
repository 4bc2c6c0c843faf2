// The C API as a C caller and the web page use it: worlds made, painted, stepped, drawn,
// saved, loaded and replayed, and every bad input refused with a message instead of a crash.
// The same file runs natively and, built for WebAssembly, under node (tests/web).
#include "sandfall/sandfall.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "handles.h"
#include "sandfall/engine.h"

namespace {

using capi_test::Def;
using capi_test::Empty;
using capi_test::InRow;
using capi_test::Materials;
using capi_test::ReadFile;
using capi_test::Round;
using capi_test::Seeded;
using capi_test::Source;
using capi_test::World;

}  // namespace

TEST(CApi, AnEmptyWorldHasTheSizeAndSeedAskedAndNoParticles) {
  Materials m;
  World w = Empty(m.p, 120, 80, 7);
  EXPECT_EQ(sf_world_width(w.p), 120);
  EXPECT_EQ(sf_world_height(w.p), 80);
  EXPECT_EQ(sf_world_seed(w.p), 7u);
  EXPECT_EQ(sf_world_steps(w.p), 0u);
  EXPECT_EQ(sf_world_particles(w.p), 0);
  EXPECT_EQ(sf_world_count(w.p, 0), 120 * 80);
}

TEST(CApi, ABadSizeIsRefusedWithAMessageAndNoWorld) {
  Materials m;
  sf_world* w = reinterpret_cast<sf_world*>(&m);  // must be overwritten
  sf_world_def def = Def(0, 80);
  EXPECT_EQ(sf_world_create(m.p, &def, &w), SF_ERROR_INPUT);
  EXPECT_EQ(w, nullptr);
  EXPECT_STREQ(sf_last_error(), "world: 0x80 is no world size (1 to 8192 cells a side)");
  def = Def(10, 9000);
  EXPECT_EQ(sf_world_create(m.p, &def, &w), SF_ERROR_INPUT);
  def = Def(10, 10);
  EXPECT_EQ(sf_world_create(m.p, &def, nullptr), SF_ERROR_INPUT);
}

TEST(CApi, AWorldDefBeginsAtTheEnginesDefaults) {
  const sf_world_def def = sf_default_world_def();
  const sandfall::WorldDef engine = sandfall::DefaultWorldDef();
  EXPECT_EQ(def.width, engine.width);
  EXPECT_EQ(def.height, engine.height);
  EXPECT_EQ(def.seed, engine.seed);
  EXPECT_EQ(def.bodies, engine.bodies ? 1 : 0);
  Materials m;
  World w = Empty(m.p, def);
  EXPECT_EQ(sf_world_width(w.p), 600);
  EXPECT_EQ(sf_world_seed(w.p), 1u);
  EXPECT_EQ(sf_world_bodies(w.p), def.bodies);
}

TEST(CApi, AWorldDefNotBegunFromTheDefaultsIsRefusedRatherThanRead) {
  Materials m;
  sf_world_def def{};  // zeroed, as a caller who forgot sf_default_world_def has it
  def.width = 10, def.height = 10;
  sf_world* w = reinterpret_cast<sf_world*>(&m);  // must be overwritten
  EXPECT_EQ(sf_world_create(m.p, &def, &w), SF_ERROR_INPUT);
  EXPECT_EQ(w, nullptr);
  EXPECT_STREQ(sf_last_error(),
               "world: the sf_world_def was not begun from sf_default_world_def()");
  EXPECT_EQ(sf_world_create(m.p, nullptr, &w), SF_ERROR_INPUT);
  EXPECT_STREQ(sf_last_error(), "world: no sf_world_def");
  const std::string text = "sandfall-replay 1\nsize 10 10\nend 0\n";
  sf_replay* r = nullptr;
  ASSERT_EQ(sf_replay_parse(m.p, text.data(), text.size(), "r.replay", &r), SF_OK);
  EXPECT_EQ(sf_replay_start(r, nullptr, &def, &w), SF_ERROR_INPUT);
  sf_replay_free(r);
}

TEST(CApi, TheDefSaysWhetherAWorldHasBodiesAndEachWorldKeepsItsOwn) {
  Materials m;
  sf_world_def def = Def(40, 30);
  def.bodies = 1;
  World with = Empty(m.p, def);
  def.bodies = 0;
  World without = Empty(m.p, def);
  EXPECT_EQ(sf_world_bodies(with.p), 1);
  EXPECT_EQ(sf_world_bodies(without.p), 0);
  // A save loaded, and a replay that does not say, take the def's.
  sf_buffer* save = nullptr;
  ASSERT_EQ(sf_world_save(without.p, &save), SF_OK);
  def.bodies = 1;
  World loaded;
  ASSERT_EQ(
      sf_world_load(m.p, sf_buffer_data(save), sf_buffer_size(save), "w.sand", &def, &loaded.p),
      SF_OK);
  sf_buffer_free(save);
  EXPECT_EQ(sf_world_bodies(loaded.p), 1);
  const std::string text = "sandfall-replay 1\nsize 10 10\nend 0\n";
  sf_replay* r = nullptr;
  ASSERT_EQ(sf_replay_parse(m.p, text.data(), text.size(), "r.replay", &r), SF_OK);
  for (int bodies : {0, 1}) {
    def.bodies = bodies;
    World played;
    ASSERT_EQ(sf_replay_start(r, nullptr, &def, &played.p), SF_OK) << sf_last_error();
    EXPECT_EQ(sf_world_bodies(played.p), bodies);
  }
  sf_replay_free(r);
}

TEST(CApi, TheBuiltInMaterialsAreListedWithNamesKindsAndColours) {
  Materials m;
  ASSERT_GT(sf_materials_count(m.p), 10);
  EXPECT_STREQ(sf_materials_name(m.p, 0), "empty");
  const int sand = sf_materials_find(m.p, "sand");
  ASSERT_GT(sand, 0);
  EXPECT_STREQ(sf_materials_name(m.p, sand), "sand");
  EXPECT_STREQ(sf_materials_kind(m.p, sand), "powder");
  EXPECT_STREQ(sf_materials_kind(m.p, sf_materials_find(m.p, "water")), "liquid");
  EXPECT_NE(sf_materials_color(m.p, sand), 0u);
  EXPECT_STRNE(sf_materials_description(m.p, sand), "");
  EXPECT_EQ(sf_materials_find(m.p, "gold"), -1);
  EXPECT_STREQ(sf_materials_name(m.p, 999), "");
  EXPECT_STREQ(sf_materials_kind(m.p, -1), "");
}

TEST(CApi, AStrokeOfSandFallsToTheFloorUnderIt) {
  Materials m;
  World w = Empty(m.p, 100, 60);
  const int sand = sf_materials_find(m.p, "sand");
  const sf_brush brush = Round(3, 0.6f);
  sf_world_begin_stroke(w.p);
  ASSERT_EQ(sf_world_line(w.p, 30, 8, 70, 8, sand, &brush), SF_OK) << sf_last_error();
  const int64_t painted = sf_world_count(w.p, sand);
  EXPECT_GT(painted, 40);
  EXPECT_GT(InRow(w.p, 8, sand), 0);

  sf_world_step(w.p, 240);
  EXPECT_EQ(sf_world_steps(w.p), 240u);
  EXPECT_EQ(sf_world_count(w.p, sand), painted);  // none lost
  EXPECT_EQ(InRow(w.p, 8, sand), 0);
  // The floor under the stroke is covered, and not far beyond it.
  for (int x = 32; x <= 68; ++x) EXPECT_EQ(sf_world_material_at(w.p, x, 59), sand) << x;
  EXPECT_EQ(sf_world_material_at(w.p, 2, 59), 0);
  EXPECT_EQ(sf_world_material_at(w.p, 97, 59), 0);
}

TEST(CApi, UndoTakesBackAStrokeAndRedoDoesItAgain) {
  Materials m;
  World w = Empty(m.p, 64, 64);
  const int wall = sf_materials_find(m.p, "wall");
  const sf_brush brush = Round(2);
  EXPECT_EQ(sf_world_undo(w.p), 0);  // nothing to undo yet
  sf_world_begin_stroke(w.p);
  ASSERT_EQ(sf_world_line(w.p, 10, 10, 50, 10, wall, &brush), SF_OK);
  ASSERT_EQ(sf_world_line(w.p, 50, 10, 50, 40, wall, &brush), SF_OK);
  const uint64_t painted = sf_world_hash(w.p);
  EXPECT_EQ(sf_world_undo_steps(w.p), 1);

  EXPECT_EQ(sf_world_undo(w.p), 1);  // both lines: one stroke
  EXPECT_EQ(sf_world_particles(w.p), 0);
  EXPECT_EQ(sf_world_redo_steps(w.p), 1);
  EXPECT_EQ(sf_world_redo(w.p), 1);
  EXPECT_EQ(sf_world_hash(w.p), painted);
  EXPECT_EQ(sf_world_redo(w.p), 0);
}

TEST(CApi, ClearRectAndFillAreEachOneUndoStep) {
  Materials m;
  World w = Empty(m.p, 40, 30);
  const int wall = sf_materials_find(m.p, "wall");
  const int wood = sf_materials_find(m.p, "wood");
  const sf_brush brush = Round(0);
  ASSERT_EQ(sf_world_rect(w.p, 5, 5, 14, 9, wall, &brush), SF_OK);
  EXPECT_EQ(sf_world_count(w.p, wall), 10 * 5);
  ASSERT_EQ(sf_world_fill(w.p, 7, 7, wood), SF_OK);
  EXPECT_EQ(sf_world_count(w.p, wood), 10 * 5);
  EXPECT_EQ(sf_world_count(w.p, wall), 0);
  sf_world_clear(w.p);
  EXPECT_EQ(sf_world_particles(w.p), 0);
  EXPECT_EQ(sf_world_undo_steps(w.p), 3);
  sf_world_undo(w.p);
  EXPECT_EQ(sf_world_count(w.p, wood), 50);
  sf_world_undo(w.p);
  EXPECT_EQ(sf_world_count(w.p, wall), 50);
}

TEST(CApi, PaintingWithABadMaterialOrBrushIsRefusedAndChangesNothing) {
  Materials m;
  World w = Empty(m.p, 40, 30);
  const sf_brush ok = Round(2);
  const sf_brush huge = Round(5000);
  const sf_brush thick = Round(2, 1.5f);
  EXPECT_EQ(sf_world_line(w.p, 1, 1, 9, 9, 250, &ok), SF_ERROR_INPUT);
  EXPECT_STREQ(sf_last_error(), "paint: no material 250");
  EXPECT_EQ(sf_world_line(w.p, 1, 1, 9, 9, 1, &huge), SF_ERROR_INPUT);
  EXPECT_EQ(sf_world_line(w.p, 1, 1, 9, 9, 1, &thick), SF_ERROR_INPUT);
  EXPECT_EQ(sf_world_line(w.p, 1, 1, 9, 9, 1, nullptr), SF_ERROR_INPUT);
  EXPECT_EQ(sf_world_fill(w.p, 1, 1, -3), SF_ERROR_INPUT);
  EXPECT_EQ(sf_world_particles(w.p), 0);
  // Off the world is no error: the part outside is not painted.
  EXPECT_EQ(sf_world_line(w.p, -50, -50, -40, -40, 1, &ok), SF_OK);
  EXPECT_EQ(sf_world_particles(w.p), 0);
  EXPECT_EQ(sf_world_material_at(w.p, -1, 0), -1);
}

TEST(CApi, RenderGivesTheWorldAsRgbaAndTheSceneViewItsExactColours) {
  Materials m;
  World w = Empty(m.p, 20, 10);
  const int wall = sf_materials_find(m.p, "wall");
  const sf_brush brush = Round(0);
  ASSERT_EQ(sf_world_rect(w.p, 0, 9, 19, 9, wall, &brush), SF_OK);
  const uint8_t* px = sf_world_render(w.p, SF_VIEW_MATERIALS);
  ASSERT_NE(px, nullptr);
  const uint8_t* top = px;
  const uint8_t* floor = px + (9 * 20) * 4;
  EXPECT_EQ(top[3], 255);
  EXPECT_NE(std::memcmp(top, floor, 3), 0);  // the wall is drawn, the air is not

  const uint8_t* scene = sf_world_render(w.p, SF_VIEW_SCENE);
  const uint32_t c = sf_materials_color(m.p, wall);
  EXPECT_EQ(scene[(9 * 20 + 3) * 4 + 0], (c >> 16) & 0xFF);
  EXPECT_EQ(scene[(9 * 20 + 3) * 4 + 1], (c >> 8) & 0xFF);
  EXPECT_EQ(scene[(9 * 20 + 3) * 4 + 2], c & 0xFF);
  EXPECT_NE(sf_world_render(w.p, SF_VIEW_HEAT), nullptr);
  EXPECT_EQ(sf_world_render(w.p, 7), nullptr);
  EXPECT_STREQ(sf_last_error(), "render: 7 is no view");
}

TEST(CApi, TheHeatAndAirViewsLegendsAreStripsOfTheirOwn) {
  std::vector<uint8_t> strip(200 * SF_LEGEND_ROWS * 4, 7);
  ASSERT_EQ(sf_render_legend(SF_VIEW_HEAT, 200, strip.data()), SF_OK);
  const uint8_t* cold = &strip[((SF_LEGEND_ROWS - 3) * 200 + 3) * 4];
  EXPECT_GT(cold[2], cold[0]) << "blue at the cold end";
  EXPECT_EQ(cold[3], 255);
  ASSERT_EQ(sf_render_legend(SF_VIEW_AIR, 200, strip.data()), SF_OK);
  EXPECT_EQ(sf_render_legend(SF_VIEW_MATERIALS, 200, strip.data()), SF_ERROR_INPUT);
  EXPECT_STREQ(sf_last_error(), "legend: view 0 has none");
  EXPECT_EQ(sf_render_legend(SF_VIEW_HEAT, 8, strip.data()), SF_ERROR_INPUT);
  EXPECT_EQ(sf_render_legend(SF_VIEW_HEAT, 200, nullptr), SF_ERROR_INPUT);
}

TEST(CApi, TheSparkBrushSendsAPulseTheElectricViewShowsAndTheAirViewDraws) {
  Materials m;
  World w = Empty(m.p, 60, 10);
  const sf_brush line = Round(0);
  ASSERT_EQ(sf_world_rect(w.p, 0, 5, 59, 5, sf_materials_find(m.p, "copper"), &line), SF_OK);
  sf_world_begin_stroke(w.p);
  const sf_brush spark = Round(1);
  ASSERT_EQ(sf_world_spark(w.p, 0, 5, 0, 5, &spark), SF_OK) << sf_last_error();
  sf_world_step(w.p, 30);
  const uint8_t* px = sf_world_render(w.p, SF_VIEW_ELECTRIC);
  ASSERT_NE(px, nullptr);
  // The pulse, one cell a step: bright yellow about 30 cells along, not at the start.
  int yellow_at = -1;
  for (int x = 0; x < 60; ++x) {
    const uint8_t* c = px + (5 * 60 + x) * 4;
    if (c[0] > 240 && c[1] > 220 && c[2] < 120) yellow_at = x;
  }
  EXPECT_GE(yellow_at, 28);
  EXPECT_LE(yellow_at, 33);
  EXPECT_EQ(sf_world_charge_at(w.p, yellow_at, 5), 1) << "a pulse";
  EXPECT_EQ(sf_world_charge_at(w.p, yellow_at - 5, 5), 2) << "resting behind it";
  EXPECT_EQ(sf_world_charge_at(w.p, 59, 5), 0);
  EXPECT_EQ(sf_world_charge_at(w.p, 60, 5), -1);
  EXPECT_NE(sf_world_render(w.p, SF_VIEW_AIR), nullptr);
  EXPECT_EQ(sf_world_spark(w.p, 0, 0, 1, 1, nullptr), SF_ERROR_INPUT);
}

TEST(CApi, TheWindBrushBlowsAndABadWindIsRefused) {
  Materials m;
  World w = Empty(m.p, 80, 40);
  sf_world_begin_stroke(w.p);
  ASSERT_EQ(sf_world_blow(w.p, 10, 20, 70, 20, 2.0f, 0.0f, 6), SF_OK) << sf_last_error();
  EXPECT_GT(sf_world_wind_at(w.p, 40, 20, 0), 0.5f) << "rightward";
  EXPECT_EQ(sf_world_wind_at(w.p, 40, 20, 1), 0.0f);
  EXPECT_NE(sf_world_hash(w.p), sf_world_hash(Empty(m.p, 80, 40).p)) << "the air moves";
  EXPECT_EQ(sf_world_undo(w.p), 1);
  EXPECT_EQ(sf_world_hash(w.p), sf_world_hash(Empty(m.p, 80, 40).p)) << "undone as a stroke";
  // Blown into a wall, the wind piles the air up against it.
  const sf_brush wall = Round(0);
  ASSERT_EQ(sf_world_rect(w.p, 60, 0, 63, 39, sf_materials_find(m.p, "wall"), &wall), SF_OK);
  sf_world_step(w.p, 1);
  sf_world_begin_stroke(w.p);
  ASSERT_EQ(sf_world_blow(w.p, 10, 20, 55, 20, 2.0f, 0.0f, 6), SF_OK);
  sf_world_step(w.p, 10);
  EXPECT_GT(sf_world_pressure_at(w.p, 57, 20), 0.1f);
  EXPECT_EQ(sf_world_pressure_at(w.p, 61, 20), 0.0f) << "no air in the wall";
  EXPECT_EQ(sf_world_blow(w.p, 0, 0, 1, 1, 17.0f, 0.0f, 6), SF_ERROR_INPUT);
  EXPECT_STREQ(sf_last_error(), "blow: a wind is -16 to 16 cells per step each way");
  EXPECT_EQ(sf_world_blow(w.p, 0, 0, 1, 1, 0.0f, std::nanf(""), 6), SF_ERROR_INPUT);
  EXPECT_EQ(sf_world_blow(w.p, 0, 0, 1, 1, 1.0f, 0.0f, 2000), SF_ERROR_INPUT);
}

TEST(CApi, AWorldFromItsSceneColoursHasTheSameMaterialsInTheSameCells) {
  Materials m;
  World w = Empty(m.p, 30, 20);
  const int water = sf_materials_find(m.p, "water");
  const sf_brush brush = Round(4);
  sf_world_begin_stroke(w.p);
  ASSERT_EQ(sf_world_line(w.p, 5, 5, 25, 12, water, &brush), SF_OK);
  const uint8_t* scene = sf_world_render(w.p, SF_VIEW_SCENE);
  std::vector<uint8_t> rgba(scene, scene + 30 * 20 * 4);
  World again;
  const sf_world_def def = Def(30, 20);
  ASSERT_EQ(sf_world_from_rgba(m.p, rgba.data(), "s.png", &def, &again.p), SF_OK);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 30; ++x)
      ASSERT_EQ(sf_world_material_at(again.p, x, y), sf_world_material_at(w.p, x, y));
}

TEST(CApi, ASceneWithAColourOfNoMaterialIsRefusedNamingThePixel) {
  Materials m;
  std::vector<uint8_t> rgba(8 * 4 * 4, 0);
  uint8_t* p = &rgba[(2 * 8 + 5) * 4];
  p[0] = 0x12, p[1] = 0x34, p[2] = 0x56, p[3] = 255;
  World w;
  const sf_world_def def = Def(8, 4);
  EXPECT_EQ(sf_world_from_rgba(m.p, rgba.data(), "odd.png", &def, &w.p), SF_ERROR_INPUT);
  EXPECT_EQ(w.p, nullptr);
  EXPECT_EQ(std::string(sf_last_error()).rfind("odd.png: colour #123456 at pixel (5, 2)", 0), 0u)
      << sf_last_error();
  EXPECT_EQ(sf_world_from_rgba(m.p, nullptr, "none.png", &def, &w.p), SF_ERROR_INPUT);
}

TEST(CApi, AScenePngIsReadNativelyAndLeftToTheBrowserOnTheWeb) {
  Materials m;
  const std::vector<uint8_t> png = ReadFile(Source("scenes/demo.png"));
  ASSERT_FALSE(png.empty());
  World w;
  const sf_world_def def = sf_default_world_def();
  const sf_status s = sf_world_from_png(m.p, png.data(), png.size(), "demo.png", &def, &w.p);
#ifdef __EMSCRIPTEN__
  EXPECT_EQ(s, SF_ERROR_SYSTEM);
  EXPECT_EQ(w.p, nullptr);
  EXPECT_EQ(std::string(sf_last_error()).rfind("demo.png: this build has no PNG codec", 0), 0u);
#else
  ASSERT_EQ(s, SF_OK) << sf_last_error();
  EXPECT_EQ(sf_world_width(w.p), 600);
  EXPECT_GT(sf_world_particles(w.p), 1000);
  const std::vector<uint8_t> junk = {0x89, 'P', 'N', 'G', 1, 2, 3};
  World bad;
  EXPECT_EQ(sf_world_from_png(m.p, junk.data(), junk.size(), "junk.png", &def, &bad.p),
            SF_ERROR_INPUT);
  EXPECT_EQ(std::string(sf_last_error()).rfind("junk.png", 0), 0u) << sf_last_error();
#endif
}

namespace {

/// An 80x60 world of seed 5 with a stroke of sand over one of water, 30 steps on.
World SandOverWater(const Materials& m) {
  World w = Empty(m.p, 80, 60, 5);
  const sf_brush brush = Round(5, 0.6f);
  sf_world_begin_stroke(w.p);
  sf_world_line(w.p, 10, 10, 70, 10, sf_materials_find(m.p, "sand"), &brush);
  sf_world_line(w.p, 10, 30, 70, 30, sf_materials_find(m.p, "water"), &brush);
  sf_world_step(w.p, 30);
  return w;
}

}  // namespace

TEST(CApi, ASavedWorldLoadsAndGoesOnAsTheOriginalWould) {
  Materials m;
  World w = SandOverWater(m);

  sf_buffer* save = nullptr;
  ASSERT_EQ(sf_world_save(w.p, &save), SF_OK) << sf_last_error();
  EXPECT_TRUE(sf_is_save(sf_buffer_data(save), sf_buffer_size(save)));
  World loaded;
  const sf_world_def def = Seeded(9);  // a save goes on with its own seed
  ASSERT_EQ(
      sf_world_load(m.p, sf_buffer_data(save), sf_buffer_size(save), "w.sand", &def, &loaded.p),
      SF_OK)
      << sf_last_error();
  sf_buffer_free(save);
  EXPECT_EQ(sf_world_hash(loaded.p), sf_world_hash(w.p));
  EXPECT_EQ(sf_world_steps(loaded.p), 30u);
  EXPECT_EQ(sf_world_seed(loaded.p), 5u);
  sf_world_step(w.p, 60);
  sf_world_step(loaded.p, 60);
  EXPECT_EQ(sf_world_hash(loaded.p), sf_world_hash(w.p));
  EXPECT_STREQ(sf_world_hash_hex(loaded.p), sf_world_hash_hex(w.p));
}

TEST(CApi, ADamagedSaveIsRefusedWithItsNameAndNoWorld) {
  Materials m;
  World w = Empty(m.p, 30, 30);
  sf_buffer* save = nullptr;
  ASSERT_EQ(sf_world_save(w.p, &save), SF_OK);
  std::vector<uint8_t> bytes(sf_buffer_data(save), sf_buffer_data(save) + sf_buffer_size(save));
  sf_buffer_free(save);
  bytes[bytes.size() / 2] ^= 0xFF;
  World loaded;
  const sf_world_def def = sf_default_world_def();
  EXPECT_EQ(sf_world_load(m.p, bytes.data(), bytes.size(), "hurt.sand", &def, &loaded.p),
            SF_ERROR_INPUT);
  EXPECT_EQ(loaded.p, nullptr);
  EXPECT_EQ(std::string(sf_last_error()).rfind("hurt.sand: ", 0), 0u) << sf_last_error();
  bytes.resize(10);
  EXPECT_EQ(sf_world_load(m.p, bytes.data(), bytes.size(), "short.sand", &def, &loaded.p),
            SF_ERROR_INPUT);
  EXPECT_FALSE(sf_is_save(reinterpret_cast<const uint8_t*>("\x89PNG\r\n\x1a\n"), 8));
}

TEST(CApi, ACreationOpensAsTheWorldWithTheSameHash) {
  Materials m;
  const sf_world_def def = sf_default_world_def();
  World w = SandOverWater(m);
  // Any PNG is a creation's picture: the page gives its own encoding of the world's pixels.
  const std::vector<uint8_t> picture = ReadFile(Source("scenes/campfire.png"));
  sf_buffer* made = nullptr;
  ASSERT_EQ(sf_world_creation(w.p, picture.data(), picture.size(), "sand", &made), SF_OK)
      << sf_last_error();
  EXPECT_TRUE(sf_is_creation(sf_buffer_data(made), sf_buffer_size(made)));
  EXPECT_FALSE(sf_is_save(sf_buffer_data(made), sf_buffer_size(made)));
  World opened;
  ASSERT_EQ(sf_world_from_creation(m.p, sf_buffer_data(made), sf_buffer_size(made), "c.png", &def,
                                   &opened.p),
            SF_OK)
      << sf_last_error();
  sf_buffer_free(made);
  EXPECT_EQ(sf_world_hash(opened.p), sf_world_hash(w.p));
  EXPECT_EQ(sf_world_steps(opened.p), 30u);
  sf_buffer* drawn = nullptr;
#ifdef __EMSCRIPTEN__
  EXPECT_EQ(sf_world_creation(w.p, nullptr, 0, nullptr, &drawn), SF_ERROR_SYSTEM);
  EXPECT_EQ(drawn, nullptr);
#else
  ASSERT_EQ(sf_world_creation(w.p, nullptr, 0, nullptr, &drawn), SF_OK) << sf_last_error();
  World again;
  ASSERT_EQ(sf_world_from_creation(m.p, sf_buffer_data(drawn), sf_buffer_size(drawn), "d.png", &def,
                                   &again.p),
            SF_OK)
      << sf_last_error();
  sf_buffer_free(drawn);
  EXPECT_EQ(sf_world_hash(again.p), sf_world_hash(w.p));
#endif
}

TEST(CApi, APngWithNoWorldOrADamagedOneIsRefusedSayingSo) {
  Materials m;
  const sf_world_def def = sf_default_world_def();
  const std::vector<uint8_t> scene = ReadFile(Source("scenes/demo.png"));
  EXPECT_FALSE(sf_is_creation(scene.data(), scene.size())) << "a scene PNG opens as a scene";
  World none;
  EXPECT_EQ(sf_world_from_creation(m.p, scene.data(), scene.size(), "demo.png", &def, &none.p),
            SF_ERROR_INPUT);
  EXPECT_EQ(none.p, nullptr);
  EXPECT_EQ(std::string(sf_last_error()).rfind("demo.png: a picture with no sandfall world", 0), 0u)
      << sf_last_error();
  World w = Empty(m.p, 30, 30);
  sf_buffer* made = nullptr;
  ASSERT_EQ(sf_world_creation(w.p, scene.data(), scene.size(), "t", &made), SF_OK);
  std::vector<uint8_t> bytes(sf_buffer_data(made), sf_buffer_data(made) + sf_buffer_size(made));
  sf_buffer_free(made);
  bytes[120] ^= 0xff;  // inside the world's chunk, past the header, what it is and its title
  EXPECT_TRUE(sf_is_creation(bytes.data(), bytes.size())) << "a damaged one is still one";
  EXPECT_EQ(sf_world_from_creation(m.p, bytes.data(), bytes.size(), "hurt.png", &def, &none.p),
            SF_ERROR_INPUT);
  EXPECT_NE(std::string(sf_last_error()).find("CRC"), std::string::npos) << sf_last_error();
  EXPECT_EQ(sf_world_creation(nullptr, nullptr, 0, nullptr, &made), SF_ERROR_INPUT);
  EXPECT_EQ(sf_world_creation(w.p, nullptr, 5, nullptr, &made), SF_ERROR_INPUT);
}

TEST(CApi, ALinkOpensAsTheWorldWithTheSameHashAndADamagedOneSaysSo) {
  Materials m;
  const sf_world_def def = sf_default_world_def();
  World w = SandOverWater(m);
  sf_buffer* made = nullptr;
  ASSERT_EQ(sf_world_link(w.p, &made), SF_OK) << sf_last_error();
  std::string text(reinterpret_cast<const char*>(sf_buffer_data(made)), sf_buffer_size(made));
  sf_buffer_free(made);
  World opened;
  ASSERT_EQ(sf_world_from_link(m.p, text.data(), text.size(), "link", &def, &opened.p), SF_OK)
      << sf_last_error();
  EXPECT_EQ(sf_world_hash(opened.p), sf_world_hash(w.p));
  World none;
  text.resize(text.size() / 2);
  EXPECT_EQ(sf_world_from_link(m.p, text.data(), text.size(), "cut", &def, &none.p),
            SF_ERROR_INPUT);
  EXPECT_EQ(none.p, nullptr);
  EXPECT_EQ(std::string(sf_last_error()).rfind("cut: the link is cut short", 0), 0u)
      << sf_last_error();
  EXPECT_EQ(sf_world_from_link(m.p, nullptr, 5, "none", &def, &none.p), SF_ERROR_INPUT);
  EXPECT_EQ(sf_world_link(nullptr, &made), SF_ERROR_INPUT);
}

TEST(CApi, AMaterialsFilesTextMakesTheTableAndABrokenOneNamesLineAndKey) {
  const std::vector<uint8_t> text = ReadFile(Source("data/materials.toml"));
  ASSERT_FALSE(text.empty());
  sf_materials* m = nullptr;
  ASSERT_EQ(sf_materials_parse(reinterpret_cast<const char*>(text.data()), text.size(),
                               "materials.toml", &m),
            SF_OK)
      << sf_last_error();
  Materials builtin;
  EXPECT_EQ(sf_materials_count(m), sf_materials_count(builtin.p));
  World w = Empty(m, 10, 10);
  sf_materials_free(m);  // the world keeps its own reference
  EXPECT_EQ(sf_materials_count(sf_world_materials(w.p)), sf_materials_count(builtin.p));

  const std::string broken = "[[material]]\nname = \"empty\"\nkind = \"empty\"\ncolor = 42\n";
  sf_materials* bad = nullptr;
  EXPECT_EQ(sf_materials_parse(broken.data(), broken.size(), "mine.toml", &bad), SF_ERROR_INPUT);
  EXPECT_EQ(bad, nullptr);
  EXPECT_EQ(std::string(sf_last_error()).rfind("mine.toml:", 0), 0u) << sf_last_error();
}

TEST(CApi, AReplayStepsItsEventsInAtTheirSteps) {
  Materials m;
  const std::string text =
      "sandfall-replay 1\nsize 120 80\nseed 3\n"
      "0 begin\n0 line sand 20 10 100 10 4 round 0.6 any\n"
      "50 rect wall 0 70 119 72 1 any\n"
      "90 begin\n90 line water 60 5 60 5 6 round 1 any\n"
      "end 200\n";
  sf_replay* r = nullptr;
  ASSERT_EQ(sf_replay_parse(m.p, text.data(), text.size(), "r.replay", &r), SF_OK)
      << sf_last_error();
  EXPECT_STREQ(sf_replay_scene(r), "");
  EXPECT_EQ(sf_replay_width(r), 120);
  EXPECT_EQ(sf_replay_end(r), 200u);
  World w;
  ASSERT_EQ(sf_replay_start(r, nullptr, &capi_test::kDefaults, &w.p), SF_OK) << sf_last_error();
  EXPECT_EQ(sf_world_seed(w.p), 3u);
  const int wall = sf_materials_find(m.p, "wall");
  EXPECT_GT(sf_world_count(w.p, sf_materials_find(m.p, "sand")), 0);  // due at step 0
  sf_world_step(w.p, 49);
  EXPECT_EQ(sf_world_count(w.p, wall), 0);
  sf_world_step(w.p, 1);
  EXPECT_EQ(sf_world_count(w.p, wall), 120 * 3);  // due at 50, shown as 50 is reached
  EXPECT_FALSE(sf_world_replay_done(w.p));
  EXPECT_EQ(sf_world_replay_finish(w.p), 150u);
  EXPECT_TRUE(sf_world_replay_done(w.p));
  EXPECT_GT(sf_world_count(w.p, sf_materials_find(m.p, "water")), 0);

  // The same replay played again gives the same world.
  World again;
  ASSERT_EQ(sf_replay_start(r, nullptr, &capi_test::kDefaults, &again.p), SF_OK);
  sf_world_replay_finish(again.p);
  EXPECT_EQ(sf_world_hash(again.p), sf_world_hash(w.p));
  sf_replay_free(r);
}

TEST(CApi, AReplayOfASceneNeedsTheSceneMadeWithItsSeed) {
  Materials m;
  const std::string text = "sandfall-replay 1\nscene tiny.png\nseed 9\nend 10\n";
  sf_replay* r = nullptr;
  ASSERT_EQ(sf_replay_parse(m.p, text.data(), text.size(), "s.replay", &r), SF_OK)
      << sf_last_error();
  EXPECT_STREQ(sf_replay_scene(r), "tiny.png");
  World w;
  EXPECT_EQ(sf_replay_start(r, nullptr, &capi_test::kDefaults, &w.p), SF_ERROR_INPUT);
  EXPECT_STREQ(sf_last_error(), "the replay begins from the scene tiny.png: open it too");
  World wrong = Empty(m.p, 10, 10, 1);
  EXPECT_EQ(sf_replay_start(r, wrong.p, &capi_test::kDefaults, &w.p), SF_ERROR_INPUT);
  World scene = Empty(m.p, 10, 10, 9);
  const sf_brush brush = Round(1);
  sf_world_line(scene.p, 5, 1, 5, 1, sf_materials_find(m.p, "sand"), &brush);
  ASSERT_EQ(sf_replay_start(r, scene.p, &capi_test::kDefaults, &w.p), SF_OK) << sf_last_error();
  EXPECT_EQ(sf_world_hash(w.p), sf_world_hash(scene.p));
  sf_world_replay_finish(w.p);
  sf_world_step(scene.p, 10);
  EXPECT_EQ(sf_world_hash(w.p), sf_world_hash(scene.p));
  sf_replay_free(r);
}

TEST(CApi, ABrokenReplayIsRefusedWithItsNameAndLine) {
  Materials m;
  const std::string text =
      "sandfall-replay 1\nsize 50 50\nseed 1\n0 line gold 1 1 2 2 1 round 1 any\nend 5\n";
  sf_replay* r = nullptr;
  EXPECT_EQ(sf_replay_parse(m.p, text.data(), text.size(), "rec.replay", &r), SF_ERROR_INPUT);
  EXPECT_EQ(r, nullptr);
  EXPECT_EQ(std::string(sf_last_error()).rfind("rec.replay:4:", 0), 0u) << sf_last_error();
}

TEST(CApi, StatsAreTheCommandLinesJson) {
  Materials m;
  World w = Empty(m.p, 12, 8, 4);
  const std::string json = sf_world_stats_json(w.p);
  EXPECT_EQ(json.rfind("{\"width\":12,\"height\":8,\"steps\":0,\"seed\":4,\"hash\":\"", 0), 0u)
      << json;
  EXPECT_NE(json.find(sf_world_hash_hex(w.p)), std::string::npos);
  EXPECT_NE(json.find("\"empty\":96"), std::string::npos);
}

TEST(CApi, AWorldUnderANewMaterialsTableKeepsWhatItStillHasByName) {
  Materials m;
  World w = Empty(m.p, 20, 20);
  const sf_brush brush = Round(0);
  sf_world_rect(w.p, 0, 19, 19, 19, sf_materials_find(m.p, "wall"), &brush);
  sf_world_rect(w.p, 0, 0, 4, 0, sf_materials_find(m.p, "sand"), &brush);
  // A table of empty and wall only: the wall stays, the sand goes.
  const std::string text =
      "[[material]]\nname = \"empty\"\nkind = \"empty\"\ncolor = \"#000000\"\n"
      "[[material]]\nname = \"wall\"\nkind = \"static\"\ncolor = \"#808080\"\n";
  sf_materials* small = nullptr;
  ASSERT_EQ(sf_materials_parse(text.data(), text.size(), "small.toml", &small), SF_OK)
      << sf_last_error();
  int64_t dropped = -1;
  World moved;
  ASSERT_EQ(sf_world_with_materials(w.p, small, &dropped, &moved.p), SF_OK) << sf_last_error();
  sf_materials_free(small);
  EXPECT_EQ(dropped, 5);
  EXPECT_EQ(sf_materials_count(sf_world_materials(moved.p)), 2);
  EXPECT_EQ(sf_world_count(moved.p, 1), 20);
  EXPECT_EQ(sf_world_particles(moved.p), 20);
}

TEST(CApi, WithBodiesOnTheBodyBrushDropsOnePieceThatFalls) {
  Materials m;
  sf_world_def def = Def(100, 60);
  def.bodies = 1;
  World w = Empty(m.p, def);
  EXPECT_EQ(sf_world_bodies(w.p), 1);
  const int wood = sf_materials_find(m.p, "wood");
  const sf_brush brush = Round(2);
  sf_world_begin_stroke(w.p);
  ASSERT_EQ(sf_world_body(w.p, 20, 10, 60, 10, wood, &brush), SF_OK) << sf_last_error();
  ASSERT_EQ(sf_world_body(w.p, 60, 10, 60, 20, wood, &brush), SF_OK);
  EXPECT_EQ(InRow(w.p, 10, wood), 45) << "painted at once";
  sf_world_step(w.p, 1);
  EXPECT_EQ(sf_world_body_count(w.p), 1) << "two calls before a step, one body";
  sf_world_step(w.p, 200);
  EXPECT_EQ(InRow(w.p, 10, wood), 0) << "it fell";
  EXPECT_GT(InRow(w.p, 59, wood), 0) << "onto the floor";
  EXPECT_EQ(sf_world_undo(w.p), 1);
  EXPECT_EQ(sf_world_count(w.p, wood), 0) << "the stroke is one undo step";
  EXPECT_EQ(sf_world_body(w.p, 0, 0, 1, 1, 999, &brush), SF_ERROR_INPUT);
  EXPECT_EQ(sf_world_body(w.p, 0, 0, 1, 1, wood, nullptr), SF_ERROR_INPUT);

  // Without bodies the same stroke stays where it was painted.
  def.bodies = 0;
  World still = Empty(m.p, def);
  EXPECT_EQ(sf_world_bodies(still.p), 0);
  sf_world_begin_stroke(still.p);
  ASSERT_EQ(sf_world_body(still.p, 20, 10, 60, 10, wood, &brush), SF_OK);
  sf_world_step(still.p, 200);
  EXPECT_EQ(InRow(still.p, 10, wood), 45) << "it hangs where it was painted";
  EXPECT_EQ(sf_world_body_count(still.p), 0);
}

TEST(CApi, AReplaySaysWhetherItsWorldHasBodies) {
  Materials m;
  for (const char* on : {"on", "off"}) {
    const std::string text = std::string("sandfall-replay 1\nsize 40 30\nbodies ") + on +
                             "\n0 begin\n0 body ice 10 5 20 5 2 round 1 any\nend 60\n";
    sf_replay* r = nullptr;
    ASSERT_EQ(sf_replay_parse(m.p, text.data(), text.size(), "b.replay", &r), SF_OK)
        << sf_last_error();
    World w;
    ASSERT_EQ(sf_replay_start(r, nullptr, &capi_test::kDefaults, &w.p), SF_OK) << sf_last_error();
    sf_replay_free(r);
    EXPECT_EQ(sf_world_bodies(w.p), std::string(on) == "on" ? 1 : 0) << on;
    sf_world_replay_finish(w.p);
    EXPECT_EQ(sf_world_body_count(w.p), std::string(on) == "on" ? 1 : 0) << on;
  }
}

TEST(CApi, NullHandlesAreRefusedRatherThanFollowed) {
  const sf_brush brush = Round(1);
  sf_world* out = nullptr;
  EXPECT_EQ(sf_world_line(nullptr, 0, 0, 1, 1, 1, &brush), SF_ERROR_INPUT);
  EXPECT_STREQ(sf_last_error(), "no world");
  EXPECT_EQ(sf_world_save(nullptr, nullptr), SF_ERROR_INPUT);
  EXPECT_EQ(sf_replay_start(nullptr, nullptr, &capi_test::kDefaults, &out), SF_ERROR_INPUT);
  EXPECT_EQ(out, nullptr);
  sf_world_step(nullptr, 10);
  sf_world_clear(nullptr);
  EXPECT_EQ(sf_world_undo(nullptr), 0);
  EXPECT_EQ(sf_world_width(nullptr), 0);
  EXPECT_EQ(sf_world_bodies(nullptr), 0);
  EXPECT_EQ(sf_world_body_count(nullptr), 0);
  EXPECT_EQ(sf_world_body(nullptr, 0, 0, 1, 1, 1, &brush), SF_ERROR_INPUT);
  EXPECT_EQ(sf_world_material_at(nullptr, 0, 0), -1);
  EXPECT_EQ(sf_world_render(nullptr, SF_VIEW_MATERIALS), nullptr);
  EXPECT_STREQ(sf_world_hash_hex(nullptr), "");
  EXPECT_EQ(sf_buffer_size(nullptr), 0u);
  EXPECT_STREQ(sf_replay_scene(nullptr), "");
  EXPECT_EQ(sf_materials_count(nullptr), 0);
  sf_world_free(nullptr);
  sf_materials_free(nullptr);
}
