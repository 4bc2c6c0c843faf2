// Hostile input through the C API (the page's way in): each hole a probe found, met as a C
// caller or the page meets it. Bad input is a status and one line in sf_last_error(), never a
// crash, an abort or a hang. The inputs are made here. Runs natively and under node (tests/web).
#include <gtest/gtest.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#if !defined(__EMSCRIPTEN__)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#endif

#include "handles.h"
#include "sandfall/sandfall.h"

namespace {

using capi_test::Empty;
using capi_test::Materials;
using capi_test::World;

TEST(CApiHostile, ABodyStrokeTooBigForABodyStaysAndTheStepSaysWhy) {
  Materials m;
  sf_world_def def = capi_test::Def(400, 300);
  def.bodies = 1;
  World w = Empty(m.p, def);
  const int wood = sf_materials_find(m.p, "wood");
  const sf_brush brush{150, 1, 0.5f, -1, 0};  // 301 cells a side, sprinkled at half density
  sf_world_begin_stroke(w.p);
  ASSERT_EQ(sf_world_body(w.p, 200, 150, 200, 150, wood, &brush), SF_OK) << sf_last_error();
  EXPECT_EQ(sf_world_count(w.p, wood), 301 * 300) << "laid down whole, to the world's bottom";
  sf_world_step(w.p, 2);
  EXPECT_EQ(sf_world_body_count(w.p), 0);
  EXPECT_EQ(std::string(sf_world_step_note(w.p)),
            "a body is at most 8192 cells and 1024 a side: this piece stays put, static");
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
  EXPECT_EQ(sf_replay_start(r.p, nullptr, &capi_test::kDefaults, &w), SF_ERROR_INPUT);
  EXPECT_EQ(w, nullptr);
  const std::string e = sf_last_error();
  EXPECT_EQ(e.rfind("r.replay:67: the replay asks for too much work", 0), 0u) << e;
  // Of a scene, in the scene's size: a rectangle over a 1000x1000 world is 2 million cells of
  // work (painted, and kept for undo), so the 4295th passes 2^33, on line 4297.
  World scene = Empty(m.p, 1000, 1000);
  Replay of(m.p, "sandfall-replay 1\nscene big.png\n" +
                     Repeat("0 rect sand 0 0 999 999 1 any\n", 5000) + "end 0\n");
  EXPECT_EQ(sf_replay_start(of.p, scene.p, &capi_test::kDefaults, &w), SF_ERROR_INPUT);
  EXPECT_EQ(w, nullptr);
  const std::string s = sf_last_error();
  EXPECT_EQ(s.rfind("r.replay:4297: the replay asks for too much work", 0), 0u) << s;
}

}  // namespace

namespace {

TEST(CApiHostile, AWorldWithABodyOfAMaterialNoLongerRigidTakesTheNewMaterials) {
  // The page's reload of a materials file: "body 0's cell ... is not of a rigid material".
  Materials m;
  World w = Empty(m.p, 100, 80);
  const sf_brush dab{3, 0, 1.0f, -1, 0};
  sf_world_begin_stroke(w.p);
  ASSERT_EQ(sf_world_body(w.p, 50, 20, 50, 20, sf_materials_find(m.p, "wood"), &dab), SF_OK);
  ASSERT_EQ(sf_world_step(w.p, 3), SF_OK);
  ASSERT_EQ(sf_world_body_count(w.p), 1);
  const std::vector<uint8_t> file = capi_test::ReadFile(capi_test::Source("data/materials.toml"));
  std::string text(file.begin(), file.end());
  const size_t wood = text.find("name = \"wood\"");
  const size_t rigid = text.find("rigid = true", wood);
  ASSERT_NE(rigid, std::string::npos);
  text.replace(rigid, 12, "rigid = false");
  sf_materials* plain = nullptr;
  ASSERT_EQ(sf_materials_parse(text.data(), text.size(), "m.toml", &plain), SF_OK)
      << sf_last_error();
  World reloaded;
  int64_t dropped = -1;
  EXPECT_EQ(sf_world_with_materials(w.p, plain, &dropped, &reloaded.p), SF_OK) << sf_last_error();
  sf_materials_free(plain);
  EXPECT_EQ(dropped, 0);
  EXPECT_EQ(sf_world_body_count(reloaded.p), 0);
  EXPECT_EQ(sf_world_count(reloaded.p, sf_materials_find(m.p, "wood")),
            sf_world_count(w.p, sf_materials_find(m.p, "wood")))
      << "its cells stay, static wood";
}

}  // namespace

namespace {

TEST(CApiHostile, AReplayOfAnEmptyWorldStartsUnderTheMaterialsItWasReadWith) {
  // The page's openReplay after a materials file was loaded: the replay says sand2, and the
  // world was made under the built-in table, where that id is another material.
  const std::vector<uint8_t> file = capi_test::ReadFile(capi_test::Source("data/materials.toml"));
  std::string text(file.begin(), file.end());
  for (size_t at = text.find("\"sand\""); at != std::string::npos; at = text.find("\"sand\"", at))
    text.replace(at, 6, "\"sand2\"");
  sf_materials* renamed = nullptr;
  ASSERT_EQ(sf_materials_parse(text.data(), text.size(), "m.toml", &renamed), SF_OK)
      << sf_last_error();
  const int sand2 = sf_materials_find(renamed, "sand2");
  ASSERT_GT(sand2, 0);
  Replay r(renamed,
           "sandfall-replay 1\nsize 60 40\n0 begin\n0 line sand2 10 5 50 5 2 round 1 any\n"
           "end 5\n");
  sf_materials_free(renamed);  // the replay keeps its own reference
  World w;
  ASSERT_EQ(sf_replay_start(r.p, nullptr, &capi_test::kDefaults, &w.p), SF_OK) << sf_last_error();
  sf_world_replay_finish(w.p);
  EXPECT_EQ(sf_materials_find(sf_world_materials(w.p), "sand2"), sand2);
  EXPECT_GT(sf_world_count(w.p, sand2), 100);
  EXPECT_EQ(std::string(sf_materials_name(sf_world_materials(w.p), sand2)), "sand2");
}

}  // namespace

namespace {

TEST(CApiHostile, EditsFarOutsideTheWorldAreRefusedAsAReplayRefusesThem) {
  // sf_world_spark(w, INT_MAX, INT_MAX, INT_MAX, INT_MAX, 1024) overflowed in the engine, and
  // from INT_MIN to INT_MAX with radius 0 took 21 s (a dab a cell along the stroke).
  Materials m;
  World w = Empty(m.p, 60, 40);
  const int copper = sf_materials_find(m.p, "copper");
  const sf_brush dot{0, 0, 1.0f, -1, 0}, wide{1024, 0, 1.0f, -1, 0};
  ASSERT_EQ(sf_world_line(w.p, 0, 20, 59, 20, copper, &dot), SF_OK);
  EXPECT_EQ(sf_world_spark(w.p, INT_MAX, INT_MAX, INT_MAX, INT_MAX, &wide), SF_ERROR_INPUT);
  EXPECT_EQ(std::string(sf_last_error()),
            "x 2147483647 is not within -100000 to 100000 cells (as far as a replay goes)");
  EXPECT_EQ(sf_world_spark(w.p, INT_MIN, INT_MIN, INT_MAX, INT_MAX, &dot), SF_ERROR_INPUT);
  EXPECT_EQ(sf_world_line(w.p, 0, 0, 0, 100001, copper, &dot), SF_ERROR_INPUT);
  EXPECT_EQ(std::string(sf_last_error()).rfind("y 100001 is not within", 0), 0u);
  EXPECT_EQ(sf_world_body(w.p, -100001, 0, 0, 0, copper, &dot), SF_ERROR_INPUT);
  EXPECT_EQ(sf_world_rect(w.p, 0, 0, 200000, 5, copper, &dot), SF_ERROR_INPUT);
  EXPECT_EQ(sf_world_fill(w.p, 0, -300000, copper), SF_ERROR_INPUT);
  EXPECT_EQ(sf_world_blow(w.p, 0, 0, 1000000, 0, 1.0f, 0.0f, 3), SF_ERROR_INPUT);
  // As far as a replay goes is taken: the part in the world is sparked.
  EXPECT_EQ(sf_world_spark(w.p, -100000, 20, 100000, 20, &dot), SF_OK) << sf_last_error();
  EXPECT_EQ(sf_world_charge_at(w.p, 30, 20), 1);
}

}  // namespace

namespace {

TEST(CApiHostile, AReplayOfASaveMayNameOnlyTheSavesSeedAsOnTheCommandLine) {
  Materials m;
  World original = Empty(m.p, 80, 60, 5);
  const sf_brush brush{3, 0, 1.0f, -1, 0};
  ASSERT_EQ(sf_world_line(original.p, 10, 5, 70, 5, sf_materials_find(m.p, "sand"), &brush), SF_OK);
  ASSERT_EQ(sf_world_step(original.p, 10), SF_OK);
  sf_buffer* bytes = nullptr;
  ASSERT_EQ(sf_world_save(original.p, &bytes), SF_OK);
  World scene;
  ASSERT_EQ(sf_world_load(m.p, sf_buffer_data(bytes), sf_buffer_size(bytes), "s.sand",
                          &capi_test::kDefaults, &scene.p),
            SF_OK);
  sf_buffer_free(bytes);
  const std::string tail = "10 begin\n10 line water 30 10 50 10 2 round 1 any\nend 40\n";
  Replay other(m.p, "sandfall-replay 1\nscene s.sand\nseed 7\n" + tail);
  World w;
  EXPECT_EQ(sf_replay_start(other.p, scene.p, &capi_test::kDefaults, &w.p), SF_ERROR_INPUT);
  EXPECT_EQ(std::string(sf_last_error()),
            "r.replay:3: seed 7 is not the seed of its scene s.sand (5): a replay of a save goes "
            "on with the save's seed");
  // Its own seed, or none: and the save's step count is where it begins (not 0).
  for (const std::string seed : {"seed 5\n", ""}) {
    Replay own(m.p, "sandfall-replay 1\nscene s.sand\n" + seed + tail);
    World played;
    ASSERT_EQ(sf_replay_start(own.p, scene.p, &capi_test::kDefaults, &played.p), SF_OK)
        << sf_last_error();
    EXPECT_EQ(sf_world_replay_finish(played.p), 30u);
    EXPECT_EQ(sf_world_seed(played.p), 5u);
  }
  ASSERT_EQ(sf_world_step(scene.p, 1), SF_OK);
  Replay own(m.p, "sandfall-replay 1\nscene s.sand\nseed 5\n" + tail);
  EXPECT_EQ(sf_replay_start(own.p, scene.p, &capi_test::kDefaults, &w.p), SF_ERROR_INPUT)
      << "stepped since it was loaded";
}

}  // namespace

// Under a limit on memory: forked children, natively and without the sanitizers (which reserve
// terabytes of address space of their own), never on the web (no fork).
#if !defined(__EMSCRIPTEN__) && !defined(SANDFALL_SANITIZED)

namespace {

/// Runs `call` in a child process held to the address space it has now and `room` bytes more;
/// with `room` 0, also with its heap used up. Gives the child's exit code, or 128 and the
/// signal that ended it (an abort is 134).
int UnderLimit(size_t room, const std::function<int()>& call) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    long pages = 0;
    if (FILE* f = std::fopen("/proc/self/statm", "r")) {
      if (std::fscanf(f, "%ld", &pages) != 1) pages = 0;
      std::fclose(f);
    }
    const rlim_t now = static_cast<rlim_t>(pages) * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE));
    const rlimit limit{now + room, now + room};
    if (pages == 0 || ::setrlimit(RLIMIT_AS, &limit) != 0) ::_exit(100);
    // What the heap still has free, taken (and held to the end: the child exits): in blocks
    // of halving size, then of every size of small block the allocator keeps lists of. (Kept
    // in a volatile, so that the compiler cannot take the calls away.)
    void* volatile taken = nullptr;
    auto take = [&](size_t size) {
      taken = std::malloc(size);
      return taken != nullptr;
    };
    for (size_t size = 1 << 20; room == 0 && size > 1024; size /= 2)
      while (take(size)) {
      }
    for (size_t size = 1024; room == 0 && size >= 8; size -= 8)
      while (take(size)) {
      }
    ::_exit(call());
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/// 0 if `failed` and the last error says memory ran out, else 1.
int OutOfMemory(bool failed) {
  return failed && std::string(sf_last_error()) == "out of memory" ? 0 : 1;
}

TEST(CApiHostile, RenderingAndSteppingWithoutTheMemoryForItFailsWithAMessageNotAnAbort) {
  Materials m;
  World big = Empty(m.p, 4096, 4096);  // its pixels are 64 MB
  EXPECT_EQ(
      UnderLimit(16 << 20,
                 [&] { return OutOfMemory(sf_world_render(big.p, SF_VIEW_MATERIALS) == nullptr); }),
      0);
  // The first body of a world makes room for the bodies' table of every cell (64 MB here).
  const sf_brush dab{3, 0, 1.0f, -1, 0};
  ASSERT_EQ(sf_world_body(big.p, 100, 100, 100, 100, sf_materials_find(m.p, "wood"), &dab), SF_OK);
  EXPECT_EQ(UnderLimit(16 << 20, [&] { return OutOfMemory(sf_world_step(big.p, 1) != SF_OK); }), 0);
}

TEST(CApiHostile, FiguresAndTextWithoutTheMemoryForThemFailWithAMessageNotAnAbort) {
  Materials m;
  World w = Empty(m.p, 200, 100);
  const int sand = sf_materials_find(m.p, "sand");
  EXPECT_EQ(
      UnderLimit(0, [&] { return OutOfMemory(std::string(sf_world_stats_json(w.p)).empty()); }), 0);
  EXPECT_EQ(UnderLimit(0, [&] { return OutOfMemory(sf_world_count(w.p, sand) == -1); }), 0);
  const sf_brush dab{3, 0, 1.0f, -1, 0};
  ASSERT_EQ(sf_world_body(w.p, 50, 20, 50, 20, sf_materials_find(m.p, "wood"), &dab), SF_OK);
  ASSERT_EQ(sf_world_step(w.p, 1), SF_OK);
  ASSERT_EQ(sf_world_body_count(w.p), 1);
  EXPECT_EQ(UnderLimit(0, [&] { return OutOfMemory(sf_world_body_count(w.p) == -1); }), 0);
  // With room, each gives its figure.
  EXPECT_EQ(sf_world_count(w.p, sand), 0);
  EXPECT_EQ(std::string(sf_world_hash_hex(w.p)).size(), 16u);
}

}  // namespace

#endif
