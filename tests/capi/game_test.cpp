// The game through the C API, as the page plays it: strokes of pointer events, the brush held
// still, keys as the keymap binds them, undo steps of strokes, new worlds and opened ones, and
// one player's input giving the same world natively and as WebAssembly.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "handles.h"
#include "sandfall/sandfall.h"

namespace {

using capi_test::Empty;
using capi_test::Materials;
using capi_test::Source;

// A game freed at the end of a test, over a world of this size.
struct Game {
  sf_game* p = nullptr;
  Game(const sf_materials* m, int w, int h, uint64_t seed = 1) {
    capi_test::World world = Empty(m, w, h, seed);
    EXPECT_EQ(sf_game_create(world.p, &p), SF_OK) << sf_last_error();
    world.p = nullptr;  // the game has it
  }
  ~Game() { sf_game_free(p); }
  sf_world* world() const { return sf_game_world(p); }
};

TEST(SfGame, ADragPaintsAStrokeThatOneUndoTakesBack) {
  Materials m;
  Game g(m.p, 120, 80);
  sf_game_set_material(g.p, sf_materials_find(m.p, "wall"));
  ASSERT_EQ(sf_game_pointer_down(g.p, 10, 40, 0, 0, 0.0), SF_OK);
  sf_game_pointer_move(g.p, 60, 40, 0.1);
  sf_game_pointer_move(g.p, 100, 40, 0.2);
  sf_game_pointer_up(g.p, 100, 40, 0.3);
  EXPECT_GT(sf_world_count(g.world(), sf_materials_find(m.p, "wall")), 90 * 5);
  EXPECT_EQ(sf_game_undo_steps(g.p), 1);
  EXPECT_EQ(sf_game_undo(g.p), 1);
  EXPECT_EQ(sf_world_particles(g.world()), 0);
  EXPECT_EQ(sf_game_undo(g.p), 0);
  EXPECT_STREQ(sf_game_message(g.p), "nothing to undo");
  sf_world_free(g.world());  // the game's world goes with the game, not before
  EXPECT_EQ(sf_world_width(g.world()), 120);
  sf_world* mine = g.world();
  EXPECT_EQ(sf_game_open_world(g.p, mine, "itself"), SF_ERROR_INPUT);
}

TEST(SfGame, TheBrushHeldStillKeepsPouringAsTheWorldSteps) {
  Materials m;
  Game g(m.p, 100, 100);
  sf_game_set_material(g.p, sf_materials_find(m.p, "sand"));
  sf_game_set_density(g.p, 0.3f);
  sf_game_pointer_down(g.p, 50, 10, 0, 0, 0.0);
  const int64_t first = sf_world_particles(g.world());
  ASSERT_EQ(sf_game_step(g.p, 60), SF_OK);
  EXPECT_GT(sf_world_particles(g.world()), 10 * first);
}

TEST(SfGame, KeysDoTheGamesOwnAndNameTheRestForThePage) {
  Materials m;
  Game g(m.p, 60, 40);
  EXPECT_STREQ(sf_game_key(g.p, "w", 0), "wind");
  EXPECT_STREQ(sf_game_tool(g.p), "wind");
  EXPECT_STREQ(sf_game_key(g.p, " ", 0), "pause");
  EXPECT_EQ(sf_game_paused(g.p), 1);
  EXPECT_STREQ(sf_game_key(g.p, ".", 0), "step");
  EXPECT_EQ(sf_game_take_single_steps(g.p), 1);
  EXPECT_STREQ(sf_game_key(g.p, "h", 0), "heat");
  EXPECT_STREQ(sf_game_key(g.p, "/", 0), "search");
  EXPECT_STREQ(sf_game_key(g.p, "?", SF_KEY_SHIFT), "help");
  EXPECT_STREQ(sf_game_key(g.p, "n", SF_KEY_CTRL), "new");
  EXPECT_STREQ(sf_game_key(g.p, "m", 0), "mute");
  EXPECT_EQ(sf_game_muted(g.p), 1);
  const int second = sf_game_hotbar(g.p, 1);
  sf_game_key(g.p, "2", 0);
  EXPECT_EQ(sf_game_material(g.p), second);
  EXPECT_STREQ(sf_game_key(g.p, "F13", 0), "");
  bool help_names_undo = false;
  for (int i = 0; i < sf_keymap_count(); ++i)
    help_names_undo |= std::string(sf_keymap_label(i)) == "ctrl+z" &&
                       std::string(sf_keymap_action(i)) == "undo" && *sf_keymap_words(i);
  EXPECT_TRUE(help_names_undo);
}

TEST(SfGame, ANewWorldAndAnOpenedOneAreUndoSteps) {
  Materials m;
  Game g(m.p, 60, 40);
  sf_game_set_material(g.p, sf_materials_find(m.p, "wall"));
  sf_game_pointer_down(g.p, 10, 10, 0, 0, 0), sf_game_pointer_up(g.p, 10, 10, 0);
  const uint64_t painted = sf_world_hash(g.world());
  ASSERT_EQ(sf_game_new_world(g.p, 200, 100), SF_OK);
  EXPECT_EQ(sf_world_width(g.world()), 200);
  EXPECT_EQ(sf_game_new_world(g.p, 0, 100), SF_ERROR_INPUT);
  EXPECT_NE(std::string(sf_last_error()).find("no world size"), std::string::npos);
  capi_test::World opened = Empty(m.p, 30, 30);
  ASSERT_EQ(sf_game_open_world(g.p, opened.p, "small.sand"), SF_OK);
  opened.p = nullptr;
  EXPECT_EQ(sf_world_width(g.world()), 30);
  EXPECT_EQ(sf_game_undo(g.p), 1);
  EXPECT_EQ(sf_world_width(g.world()), 200);
  EXPECT_EQ(sf_game_undo(g.p), 1);
  EXPECT_EQ(sf_world_hash(g.world()), painted);
  EXPECT_EQ(sf_game_redo(g.p), 1);
  EXPECT_EQ(sf_world_width(g.world()), 200);
}

TEST(SfGame, EmptyInThePaletteErasesWithAFinger) {
  Materials m;
  Game g(m.p, 40, 40);
  sf_game_set_material(g.p, sf_materials_find(m.p, "wall"));
  sf_game_set_tool(g.p, "fill");
  sf_game_pointer_down(g.p, 5, 5, 0, 0, 0);
  EXPECT_EQ(sf_world_particles(g.world()), 40 * 40);
  sf_game_set_material(g.p, 0);
  sf_game_set_tool(g.p, "brush");
  sf_game_pointer_down(g.p, 20, 20, 0, 0, 0), sf_game_pointer_up(g.p, 20, 20, 0);
  EXPECT_EQ(sf_world_material_at(g.world(), 20, 20), 0);
  EXPECT_EQ(sf_game_set_tool(g.p, "hammer"), SF_ERROR_INPUT);
}

// Plays tests/data/game-input.txt into a game; returns the hash its `hash` line expects.
std::string PlayInput(const sf_materials* m, sf_game** out) {
  std::ifstream in(Source("tests/data/game-input.txt"));
  std::string line, expected;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string verb, a;
    words >> verb;
    int x = 0, y = 0, e = 0, s = 0;
    double t = 0;
    if (verb == "world") {
      int w, h;
      uint64_t seed;
      words >> w >> h >> seed;
      capi_test::World world = Empty(m, w, h, seed);
      EXPECT_EQ(sf_game_create(world.p, out), SF_OK);
      world.p = nullptr;
    } else if (verb == "material") {
      words >> a, sf_game_set_material(*out, sf_materials_find(m, a.c_str()));
    } else if (verb == "tool") {
      words >> a;
      EXPECT_EQ(sf_game_set_tool(*out, a.c_str()), SF_OK);
    } else if (verb == "brush") {
      words >> x >> s, sf_game_set_brush(*out, x, s);
    } else if (verb == "down") {
      words >> x >> y >> e >> s >> t, sf_game_pointer_down(*out, x, y, e, s, t);
    } else if (verb == "move") {
      words >> x >> y >> t, sf_game_pointer_move(*out, x, y, t);
    } else if (verb == "frame") {
      words >> t, sf_game_pointer_frame(*out, t);
    } else if (verb == "up") {
      words >> x >> y >> t, sf_game_pointer_up(*out, x, y, t);
    } else if (verb == "step") {
      words >> x, sf_game_step(*out, x);
    } else if (verb == "key") {
      words >> a;
      int mods = 0;
      for (std::string mod; words >> mod;) mods |= mod == "ctrl" ? SF_KEY_CTRL : SF_KEY_SHIFT;
      sf_game_key(*out, a.c_str(), mods);
    } else if (verb == "hash") {
      words >> expected;
    }
  }
  return expected;
}

TEST(SfGame, OnePlayersInputGivesTheSameWorldNativelyAndInTheBrowser) {
  Materials m;
  sf_game* g = nullptr;
  const std::string expected = PlayInput(m.p, &g);
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(sf_world_hash_hex(sf_game_world(g)), expected)
      << "the world of tests/data/game-input.txt (this test runs natively and as WebAssembly)";
  EXPECT_GT(sf_world_particles(sf_game_world(g)), 0);
  sf_game_free(g);
}

}  // namespace
