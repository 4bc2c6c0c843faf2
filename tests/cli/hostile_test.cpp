// Hostile input on the command line: each hole a probe found, as the real binary
// meets it. Every bad input is one line on stderr starting `sandfall: ` that names the file
// (and line), exit 2, no crash, no hang and no file left behind. The inputs are made here.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sandfall/io.h"
#include "sandfall/save.h"
#include "temp_dir.h"

namespace sandfall {
namespace {

using nlohmann::json;
using test::TempDir;

const std::string kSource = SANDFALL_SOURCE_DIR;

std::string Scene(const std::string& name) {
  return kSource + "/scenes/" + name + ".png";
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Outcome {
  int code = -1;   // exit code, or -1 if ended by a signal
  int signal = 0;  // the signal that ended it
  long max_rss_kb = 0;
  std::string out, err;
};

struct Options {
  std::vector<std::pair<std::string, std::string>> env;  // set in the child
  bool no_display = false;                               // DISPLAY and the like unset
  /// Called with the child's pid once it has stopped itself (SANDFALL_TEST_STOP_AFTER).
  std::function<void(pid_t)> when_stopped;
};

Options NoDisplay() {
  Options o;
  o.no_display = true;
  return o;
}

/// Runs the real `sandfall` with `args` (no shell), stdin from /dev/null. A child that hangs
/// is ended by SIGALRM after two minutes, so that a hang fails the test rather than the suite.
Outcome Sandfall(const std::vector<std::string>& args, const Options& o = {}) {
  char out_name[] = "/tmp/sandfall_hostile_out_XXXXXX";
  char err_name[] = "/tmp/sandfall_hostile_err_XXXXXX";
  const int out_fd = ::mkstemp(out_name), err_fd = ::mkstemp(err_name);
  EXPECT_GE(out_fd, 0);
  EXPECT_GE(err_fd, 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int in = ::open("/dev/null", O_RDONLY);
    ::dup2(in, 0), ::dup2(out_fd, 1), ::dup2(err_fd, 2);
    for (const auto& [k, v] : o.env) ::setenv(k.c_str(), v.c_str(), 1);
    if (o.no_display)
      for (const char* k : {"DISPLAY", "WAYLAND_DISPLAY", "SDL_VIDEODRIVER"}) ::unsetenv(k);
    ::alarm(120);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(SANDFALL_BINARY));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(SANDFALL_BINARY, argv.data());
    ::_exit(127);
  }
  Outcome r;
  int status = 0;
  rusage usage{};
  for (;;) {
    if (::wait4(pid, &status, WUNTRACED, &usage) != pid) break;
    if (WIFSTOPPED(status)) {
      if (o.when_stopped) o.when_stopped(pid);
      ::kill(pid, SIGCONT);
      continue;
    }
    break;
  }
  if (WIFEXITED(status)) r.code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.max_rss_kb = usage.ru_maxrss;
  ::close(out_fd), ::close(err_fd);
  r.out = ReadText(out_name), r.err = ReadText(err_name);
  std::remove(out_name), std::remove(err_name);
  return r;
}

/// The failure every bad input must give: exit 2, one line "sandfall: ..." holding `names`.
void ExpectRefused(const Outcome& r, const std::string& names, const std::string& what = "") {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.signal, 0) << "ended by signal " << r.signal;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line:\n" << r.err;
  EXPECT_EQ(r.err.rfind("sandfall: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(names), std::string::npos) << "wanted " << names << " in: " << r.err;
  if (!what.empty()) {
    EXPECT_NE(r.err.find(what), std::string::npos) << "wanted " << what << " in: " << r.err;
  }
  EXPECT_EQ(r.out, "");
}

json Stats(const Outcome& r) {
  EXPECT_EQ(r.code, 0) << r.err;
  json j = json::parse(r.out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << r.out;
  return j;
}

std::string Repeat(const std::string& s, int n) {
  std::string out;
  out.reserve(s.size() * static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

// [SECTION] 1. A materials file nested too deep

TEST(CliHostile, DeeplyNestedMaterialsFilesAreRefusedNotACrash) {
  TempDir dir;
  const std::map<std::string, std::string> files = {
      {"dotted.toml", Repeat("a.", 40000) + "a = 1\n"},  // 80 KB of one dotted key
      {"header.toml", "# a table\n[[" + Repeat("a.", 50000) + "a]]\n"},
      {"quoted.toml", Repeat("\"a\" . ", 5000) + "b = 1\n"},
      {"arrays.toml", "x = " + Repeat("[", 50000) + Repeat("]", 50000) + "\n"},
      {"tables.toml", "x = " + Repeat("{a=", 30000) + "1" + Repeat("}", 30000) + "\n"},
  };
  for (const auto& [name, text] : files) {
    const std::string path = dir.Write(name, text);
    const std::string line = path + (name == "header.toml" ? ":2:" : ":1:");
    ExpectRefused(Sandfall({"materials", "--materials", path}), line, "nest more than 32 deep");
    ExpectRefused(Sandfall({"run", Scene("hourglass"), "--steps", "1", "--materials", path}), line,
                  "nest more than 32 deep");
  }
}

// [SECTION] 2. Undo history that holds its bound

TEST(CliHostile, ReplayUndoHistoryKeepsToItsMemory) {
  // 150 undoable strokes on a 2048x2048 world: each snapshot used to keep a buffer of zstd's
  // worst case (32 MiB), 3.4 GB in all; the snapshots of an empty world are a few KB each.
  TempDir dir;
  const std::string replay = dir.Write(
      "begins.replay", "sandfall-replay 1\nsize 2048 2048\nseed 1\n" + Repeat("0 begin\n", 150) +
                           "0 line sand 10 10 20 20 2 round 1 any\nend 1\n");
  const Outcome r = Sandfall({"run", "--replay", replay, "--stats"});
  EXPECT_EQ(Stats(r)["steps"], 1);
  // The world itself takes about 50 MB; under AddressSanitizer more. Far below 3.4 GB.
  EXPECT_LT(r.max_rss_kb, 1024 * 1024) << "peak memory, KB";
}

// [SECTION] 3. A long thick line costs what it paints

TEST(CliHostile, ALongThickLineOnTheLargestWorldIsPainted) {
  // Ran for minutes: the square brush tested 2r + 1 points for each cell of the box.
  TempDir dir;
  const std::string replay = dir.Write("line.replay",
                                       "sandfall-replay 1\nsize 8192 8192\nseed 1\n0 begin\n"
                                       "0 line sand 0 0 8191 8191 1024 square 1 any\nend 0\n");
  const json j = Stats(Sandfall({"run", "--replay", replay, "--stats"}));
  // The square's corner at each end and a band of 2049 rows' width along the diagonal.
  EXPECT_GT(j["counts"]["sand"].get<int64_t>(), int64_t{8192} * 2049);
  EXPECT_LT(j["counts"]["sand"].get<int64_t>(), int64_t{8192} * 8192);
}

/// 400 strokes of every kind at step 0, some reaching far outside the world.
std::string RandomStrokes() {
  std::mt19937 rng(14);
  const char* names[] = {"sand", "water", "wall", "oil", "empty"};
  std::string text = "sandfall-replay 1\nsize 300 200\nseed 5\n0 rect sand 0 150 299 199 1 any\n";
  for (int i = 0; i < 400; ++i) {
    auto at = [&](int side) { return std::to_string(static_cast<int>(rng() % (side + 120)) - 60); };
    const std::string x0 = at(300), y0 = at(200);
    const bool dot = rng() % 8 == 0;
    const std::string x1 = dot ? x0 : at(300), y1 = dot ? y0 : at(200);
    const std::string radius = std::to_string(rng() % 4 == 0 ? rng() % 3 : rng() % 40);
    const char* shape = rng() % 2 ? "square" : "round";
    const char* density = rng() % 3 ? "1" : "0.5";
    const char* over = rng() % 4 ? "any" : "empty";
    text += "0 line " + std::string(names[rng() % 5]) + " " + x0 + " " + y0 + " " + x1 + " " + y1 +
            " " + radius + " " + shape + " " + density + " " + over + "\n";
  }
  return text + "end 0\n";
}

TEST(CliHostile, StrokesPaintTheSameCellsAsBeforePaintingGotFaster) {
  // The hash the previous painting code (O(r) points a cell for the square brush) gave for
  // these strokes: the faster code must paint exactly the same cells.
  TempDir dir;
  const std::string replay = dir.Write("strokes.replay", RandomStrokes());
  EXPECT_EQ(Stats(Sandfall({"run", "--replay", replay, "--stats"}))["hash"], "35a502a61f07e56b");
}

TEST(CliHostile, AReplayThatAsksForTooMuchWorkIsRefusedAtItsLine) {
  TempDir dir;
  // Each begin snapshots 2^26 cells: the 129th passes 2^33 (line 3 + 129).
  const std::string begins =
      dir.Write("begins.replay", "sandfall-replay 1\nsize 8192 8192\nseed 1\n" +
                                     Repeat("0 begin\n", 200) + "end 0\n");
  ExpectRefused(Sandfall({"run", "--replay", begins, "--stats"}),
                begins + ":132:", "asks for too much work");
  const std::string lines =
      dir.Write("lines.replay", "sandfall-replay 1\nsize 8192 8192\nseed 1\n" +
                                    Repeat("0 line sand 0 0 8191 8191 1024 square 1 any\n", 1000) +
                                    "end 0\n");
  const Outcome r = Sandfall({"run", "--replay", lines, "--stats"});
  ExpectRefused(r, lines + ":", "asks for too much work");
  EXPECT_EQ(dir.Files(), (std::set<std::string>{"begins.replay", "lines.replay"}));
}

// [SECTION] 4. Step counts past what --steps takes

TEST(CliHostile, StepCountsPastTheLimitAreRefusedNotCut) {
  TempDir dir;
  for (const std::string count :
       {"4294967396", "3000000000", "100000001", "18446744073709551616"}) {
    const std::string end =
        dir.Write("end.replay", "sandfall-replay 1\nsize 10 10\nend " + count + "\n");
    ExpectRefused(Sandfall({"run", "--replay", end, "--stats"}),
                  end + ":3:", "more than 100000000");
    const std::string at = dir.Write(
        "at.replay", "sandfall-replay 1\nsize 10 10\n" + count + " clear\nend " + count + "\n");
    ExpectRefused(Sandfall({"run", "--replay", at, "--stats"}), at + ":3:", "more than 100000000");
  }
  ExpectRefused(Sandfall({"run", Scene("hourglass"), "--steps", "100000001"}), "--steps");
}

// [SECTION] 5. Named pipes and other files that are not files

TEST(CliHostile, ANamedPipeIsRefusedInsteadOfWaitedOn) {
  TempDir dir;
  const std::string fifo = dir / "pipe.png";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  ExpectRefused(Sandfall({"run", fifo, "--steps", "1"}), fifo, "not a regular file");
  ExpectRefused(Sandfall({"run", Scene("hourglass"), "--steps", "1", "--materials", fifo}), fifo,
                "not a regular file");
  ExpectRefused(Sandfall({"materials", "--materials", fifo}), fifo, "not a regular file");
  ExpectRefused(Sandfall({"run", "--replay", fifo}), fifo, "not a regular file");
  ExpectRefused(Sandfall({"play", fifo}, NoDisplay()), fifo, "not a regular file");
  ExpectRefused(Sandfall({"run", "/dev/zero", "--steps", "1"}), "/dev/zero", "not a regular file");
  ExpectRefused(Sandfall({"run", dir.path(), "--steps", "1"}), dir.path(), "not a regular file");
  ::unlink(fifo.c_str());
}

// [SECTION] 6. What a number looks like

TEST(CliHostile, NumbersAreDecimalDigitsOnly) {
  const std::string scene = Scene("hourglass");
  // Decimal digits, leading zeros meaning nothing (CLI11 alone reads 010 as octal 8).
  EXPECT_EQ(Stats(Sandfall({"run", scene, "--steps", "010", "--stats"}))["steps"], 10);
  EXPECT_EQ(Stats(Sandfall({"run", scene, "--steps", "0", "--seed", "18446744073709551615",
                            "--stats"}))["seed"],
            18446744073709551615ull);
  for (const std::string bad : {"0x10", "-1", "+5", "1e3", "5.0", " 5", "5 ", "1_000", "", "0b11"})
    ExpectRefused(Sandfall({"run", scene, "--steps", bad}), "--steps", "in decimal digits");
  for (const std::string bad : {"-1", "18446744073709551616", "100000000000000000000000", "0x1"})
    ExpectRefused(Sandfall({"run", scene, "--steps", "1", "--seed", bad}), "--seed",
                  "from 0 to 18446744073709551615");
  ExpectRefused(Sandfall({"run", scene, "--steps", "1", "--threads", "0x2"}), "--threads");
  ExpectRefused(Sandfall({"run", scene, "--steps", "4", "--gif", "/tmp/x.gif", "--every", "0x4"}),
                "--every");
  ExpectRefused(Sandfall({"play", "--rate", "0x10"}, NoDisplay()), "--rate");
  ExpectRefused(Sandfall({"play", "--seed", "-1"}, NoDisplay()), "--seed");
  ExpectRefused(Sandfall({"bench", "--steps", "0x10"}), "--steps");
  ExpectRefused(Sandfall({"bench", "--seed", "99999999999999999999"}), "--seed");
  ExpectRefused(Sandfall({"bench", "--size", "0x10x64"}), "--size");
}

TEST(CliHostile, NumbersInAReplayAreDecimalDigitsOnly) {
  TempDir dir;
  const std::pair<std::string, std::string> cases[] = {
      {"seed -1\nend 0\n", ":3: seed \"-1\" is not a whole number"},
      {"seed 0x10\nend 0\n", ":3: seed \"0x10\" is not a whole number"},
      {"seed 18446744073709551616\nend 0\n", ":3: seed 18446744073709551616 is more than"},
      {"0x5 clear\nend 9\n", ":3: step \"0x5\" is not a step count"},
      {"+5 clear\nend 9\n", ":3: step \"+5\" is not a step count"},
      {"end 1e3\n", ":3: end \"1e3\" is not a step count"},
      {"0 line sand 1 1 2 2 3 round 0x1p-1 any\nend 0\n", ":3: density \"0x1p-1\" must be"},
      {"0 line sand 0x1 1 2 2 3 round 1 any\nend 0\n", ":3: x \"0x1\" is not a whole number"},
      {"0 line sand +1 1 2 2 3 round 1 any\nend 0\n", ":3: x \"+1\" is not a whole number"},
  };
  for (const auto& [body, message] : cases) {
    const std::string path = dir.Write("n.replay", "sandfall-replay 1\nsize 10 10\n" + body);
    ExpectRefused(Sandfall({"run", "--replay", path}), path + message);
  }
  const std::string good = dir.Write("good.replay",
                                     "sandfall-replay 1\nsize 10 10\nseed 18446744073709551615\n"
                                     "0 line sand -3 1 007 2 3 round 0.5 any\nend 2\n");
  const json j = Stats(Sandfall({"run", "--replay", good, "--stats"}));
  EXPECT_EQ(j["seed"], 18446744073709551615ull);
  EXPECT_GT(j["counts"]["sand"].get<int>(), 0);
}

// [SECTION] 7. Every line of the usage text in the README works

/// The command forms of the README's usage block, each joined onto one line.
std::vector<std::string> UsageForms() {
  const std::string readme = ReadText(kSource + "/README.md");
  const size_t section = readme.find("## The command line");
  EXPECT_NE(section, std::string::npos);
  const size_t open = readme.find("```\n", section), close = readme.find("```", open + 4);
  std::istringstream block(readme.substr(open + 4, close - open - 4));
  std::vector<std::string> forms;
  std::string line;
  while (std::getline(block, line)) {
    std::istringstream words(line);
    std::string joined, word;
    while (words >> word) joined += (joined.empty() ? "" : " ") + word;
    if (joined.empty()) continue;
    if (line[0] == ' ' && !forms.empty())
      forms.back() += " " + joined;
    else
      forms.push_back(joined);
  }
  return forms;
}

TEST(CliHostile, EveryUsageLineOfTheReadmeWorks) {
  TempDir dir;
  const std::string materials = kSource + "/data/materials.toml";
  const std::string replay = dir.Write("r.replay",
                                       "sandfall-replay 1\nsize 64 48\nseed 2\n0 begin\n"
                                       "0 line sand 5 5 50 5 2 round 1 any\nend 20\n");
  const std::string rec = dir / "rec.replay";
  // A folder of one creation for the gallery; the folders are removed with what they hold.
  struct Folders {
    std::vector<std::string> paths;
    ~Folders() {
      for (const std::string& p : paths) std::filesystem::remove_all(p);
    }
  } folders{{dir / "shared", dir / "site"}};
  ::mkdir((dir / "shared").c_str(), 0755);
  ASSERT_EQ(
      Sandfall({"run", Scene("electric"), "--steps", "1", "--out-creation", dir / "shared/x.png"})
          .code,
      0);
  // What each form must do: `ok` exits 0; a window without a display says so (exit 1), which
  // shows the arguments were taken.
  std::vector<std::string> every_run_option = {"run", Scene("campfire"), "--steps", "6"};
  for (const std::vector<std::string>& more :
       {std::vector<std::string>{"--seed", "2", "--threads", "2", "--materials", materials},
        {"--out", dir / "a.png", "--out-scene", dir / "b.png"},
        {"--gif", dir / "c.gif", "--every", "3", "--save", dir / "e.sand"},
        {"--out-creation", dir / "f.png", "--title", "A campfire"},
        {"--stats", "--no-sleep", "--no-fast-paths", "--no-bodies"}})
    every_run_option.insert(every_run_option.end(), more.begin(), more.end());
  enum class Want { kOk, kNoDisplay };
  struct Example {
    std::vector<std::string> args;
    Want want;
  };
  const std::map<std::string, std::vector<Example>> examples = {
      {"sandfall [play] [SCENE] [--size WxH] [--seed S] [--threads T] [--materials FILE] "
       "[--record FILE] [--replay FILE] [--rate N] [--stats] [--quit-at-end] [--mute] "
       "[--bodies | --no-bodies]",
       {{{}, Want::kNoDisplay},
        {{"play"}, Want::kNoDisplay},
        {{Scene("demo")}, Want::kNoDisplay},
        {{"play", Scene("demo"), "--seed", "3"}, Want::kNoDisplay},
        {{"--size", "600x600"}, Want::kNoDisplay},
        {{"play", "--size", "64x48", "--seed", "3", "--threads", "2", "--materials", materials,
          "--record", rec, "--rate", "0"},
         Want::kNoDisplay},
        {{"--size", "64x48", "--threads", "1", "--rate", "240", "--mute"}, Want::kNoDisplay},
        {{"play", Scene("demo"), "--bodies"}, Want::kNoDisplay},
        {{"--size", "64x48", "--no-bodies"}, Want::kNoDisplay},
        {{"--replay", replay, "--stats", "--quit-at-end", "--rate", "30"}, Want::kNoDisplay},
        {{"play", "--replay", replay, "--materials", materials, "--stats"}, Want::kNoDisplay}}},
      {"sandfall --help | --version", {{{"--help"}, Want::kOk}, {{"--version"}, Want::kOk}}},
      {"sandfall run SCENE --steps N [--seed S] [--threads T] [--materials FILE] "
       "[--out IMAGE.png] [--out-scene SCENE.png] [--gif FILE.gif --every K] [--save FILE.sand] "
       "[--out-creation FILE.png [--title TEXT]] [--out-link FILE] [--stats] [--no-sleep] "
       "[--no-fast-paths] [--no-bodies]",
       {{{"run", Scene("campfire"), "--steps", "3"}, Want::kOk},
        {{"run", Scene("electric"), "--steps", "2", "--out-link", dir / "h.link"}, Want::kOk},
        {every_run_option, Want::kOk},
        {{"run", dir / "e.sand", "--steps", "2", "--stats"}, Want::kOk},
        {{"run", dir / "f.png", "--steps", "2", "--out-creation", dir / "g.png"}, Want::kOk}}},
      {"sandfall run --replay FILE [--steps N] [...]",
       {{{"run", "--replay", replay}, Want::kOk},
        {{"run", "--replay", replay, "--steps", "5", "--stats", "--out", dir / "d.png"},
         Want::kOk}}},
      {"sandfall gallery DIR OUT [--page URL] [--base PATH] [--thumb N]",
       {{{"gallery", dir / "shared", dir / "site"}, Want::kOk},
        {{"gallery", dir / "shared", dir / "site", "--page", "https://example.org/sandfall/",
          "--base", "gallery", "--thumb", "64"},
         Want::kOk}}},
      {"sandfall materials [--json] [--keys] [--materials FILE]",
       {{{"materials"}, Want::kOk},
        {{"materials", "--keys"}, Want::kOk},
        {{"materials", "--json", "--materials", materials}, Want::kOk}}},
      {"sandfall bench [--scene NAME|FILE] [--size WxH] [--in WxH] [--steps N] [--warmup N] "
       "[--threads T] [--seed S] [--json] [--seed-reference] [--no-fast-paths] [--no-bodies]",
       {{{"bench", "--scene", "mix", "--size", "48x48", "--steps", "2", "--warmup", "0"},
         Want::kOk},
        {{"bench", "--scene", Scene("hourglass"), "--in", "300x400", "--steps", "2", "--warmup",
          "1", "--threads", "1", "--seed", "4", "--json", "--seed-reference", "--no-fast-paths",
          "--no-bodies"},
         Want::kOk}}},
  };
  const std::vector<std::string> forms = UsageForms();
  std::set<std::string> tested;
  for (const auto& [form, _] : examples) tested.insert(form);
  EXPECT_EQ(std::set<std::string>(forms.begin(), forms.end()), tested)
      << "each line of the README's usage text has examples here, and nothing else does";
  for (const auto& [form, list] : examples) {
    for (const Example& e : list) {
      std::string shown = "sandfall";
      for (const std::string& a : e.args) shown += " " + a;
      const Outcome r = Sandfall(e.args, NoDisplay());
      if (e.want == Want::kOk) {
        EXPECT_EQ(r.code, 0) << shown << "\n" << r.err;
        EXPECT_EQ(r.err, "") << shown;
      } else {
        EXPECT_EQ(r.code, 1) << shown << "\n" << r.err;
        EXPECT_EQ(r.err.rfind("sandfall: no display", 0), 0u) << shown << "\n" << r.err;
      }
    }
  }
  for (const char* file : {"a.png", "b.png", "c.gif", "d.png", "e.sand"})
    EXPECT_GT(ReadText(dir / file).size(), 100u) << file;
}

// [SECTION] 8. Signals, and temporaries left by processes killed outright

TEST(CliHostile, ASignalDuringAWriteRemovesTheTemporaryAndKeepsTheOldFile) {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    for (const std::string flag : {"--save", "--out", "--out-scene", "--gif"}) {
      TempDir dir;
      const std::string target = dir.Write(flag == "--save" ? "w.sand" : "w.png", "old contents");
      // SANDFALL_TEST_STOP_AFTER stops the process once 1 byte of a file is written (for a
      // GIF, once its first 64 KB are), and the signal comes then: in the middle of the write.
      Options o;
      o.env = {{"SANDFALL_TEST_STOP_AFTER", "1"}};
      bool stopped = false;
      o.when_stopped = [&](pid_t pid) {
        stopped = true;
        EXPECT_EQ(dir.Files().size(), 2u) << "the temporary is there";
        ::kill(pid, sig);
      };
      std::vector<std::string> args = {"run", Scene("campfire"), "--steps", "60", flag, target};
      if (flag == "--gif") args.insert(args.end(), {"--every", "1"});
      const Outcome r = Sandfall(args, o);
      EXPECT_TRUE(stopped) << flag;
      EXPECT_EQ(r.signal, sig) << flag << ": ended by the signal, as without a handler";
      EXPECT_EQ(ReadText(target), "old contents") << flag;
      EXPECT_EQ(dir.Files(), std::set<std::string>{target.substr(target.rfind('/') + 1)})
          << flag << " " << strsignal(sig) << ": no temporary left";
    }
  }
}

TEST(CliHostile, StaleTemporariesOfOursAreRemovedAtTheNextWrite) {
  TempDir dir;
  const std::string png = ReadText(Scene("hourglass"));
  // Left by processes killed outright (an hour ago): a PNG, a save, a GIF, an empty one.
  const std::vector<std::string> stale = {".out.png.tmp.Ab12Cd", ".w.sand.tmp.XyZ789",
                                          ".c.gif.tmp.000000", ".x.png.tmp.qqqqqq"};
  dir.Write(stale[0], png.substr(0, 500));
  dir.Write(stale[1], "SANDFALL\x03");
  dir.Write(stale[2], "GIF89a....");
  dir.Write(stale[3], "");
  // Not ours, or not abandoned: someone else's file, other names, one still being written.
  const std::vector<std::string> kept = {".notes.txt.tmp.Ab12Cd", ".out.png.tmp.toolong1",
                                         ".out.png.tmp.abc",      "out.png.tmp.Ab12Cd",
                                         ".busy.png.tmp.Lock12",  ".new.png.tmp.Fresh1"};
  dir.Write(kept[0], "my notes");
  for (size_t i = 1; i < kept.size(); ++i) dir.Write(kept[i], png.substr(0, 100));
  const timespec hour_ago[2] = {{::time(nullptr) - 3600, 0}, {::time(nullptr) - 3600, 0}};
  for (const std::string& f : stale)
    ASSERT_EQ(::utimensat(AT_FDCWD, (dir / f).c_str(), hour_ago, 0), 0);
  for (size_t i = 0; i + 1 < kept.size(); ++i)
    ASSERT_EQ(::utimensat(AT_FDCWD, (dir / kept[i]).c_str(), hour_ago, 0), 0);
  const timespec later[2] = {{::time(nullptr) + 3600, 0}, {::time(nullptr) + 3600, 0}};
  ASSERT_EQ(::utimensat(AT_FDCWD, (dir / kept.back()).c_str(), later, 0), 0);
  const int busy = ::open((dir / ".busy.png.tmp.Lock12").c_str(), O_RDONLY);
  ASSERT_EQ(::flock(busy, LOCK_EX), 0) << "as a writer holds it";

  const Outcome r = Sandfall({"run", Scene("hourglass"), "--steps", "1", "--out", dir / "out.png"});
  EXPECT_EQ(r.code, 0) << r.err;
  std::set<std::string> want(kept.begin(), kept.end());
  want.insert("out.png");
  EXPECT_EQ(dir.Files(), want);
  ::close(busy);
}

// [SECTION] 9. A clip has a size limit

TEST(CliHostile, AClipPastItsLimitIsAnErrorAndNoFile) {
  TempDir dir;
  const std::string gif = dir.Write("clip.gif", "old clip");
  Options o;
  o.env = {{"SANDFALL_TEST_CLIP_LIMIT", "600000"}};  // instead of 1 GiB, for the test
  const Outcome r = Sandfall({"run", Scene("campfire"), "--steps", "400", "--gif", gif, "--every",
                              "1", "--out", dir / "after.png"},
                             o);
  ExpectRefused(r, gif, "the clip is full at frame");
  EXPECT_NE(r.err.find("of 401"), std::string::npos) << r.err;
  EXPECT_EQ(ReadText(gif), "old clip");
  EXPECT_EQ(dir.Files(), std::set<std::string>{"clip.gif"}) << "no temporary, no --out";
}

// [SECTION] 10. Control characters in messages

/// Whether `text` holds a byte a terminal would act on, other than its final newline.
bool HasControl(const std::string& text) {
  for (size_t i = 0; i + 1 < text.size(); ++i)
    if (static_cast<unsigned char>(text[i]) < 0x20 || text[i] == 0x7f) return true;
  return false;
}

TEST(CliHostile, ControlCharactersInInputAreEscapedInMessages) {
  TempDir dir;
  // A material name holding ESC [31m, a carriage return and a NUL, from a materials file.
  const std::string toml =
      dir.Write("esc.toml",
                "[[material]]\nname = \"empty\"\ncolor = \"#000000\"\nkind = \"empty\"\n"
                "[[material]]\nname = \"red\\u001b[31m\\rX\\u0000tail\"\ncolor = \"#ff0000\"\n"
                "kind = \"goo\"\n");
  Outcome r = Sandfall({"materials", "--materials", toml});
  ExpectRefused(r, toml + ":6:", "holds a control character");
  EXPECT_FALSE(HasControl(r.err)) << r.err;
  EXPECT_NE(r.err.find("red\\x1b[31m\\rX\\0tail"), std::string::npos) << r.err;

  // In a replay: the word quoted in the error.
  const std::string replay =
      dir.Write("esc.replay", std::string("sandfall-replay 1\nsize 9 9\n0 line g\x1b]0;owned\x07"
                                          "old\x9b"
                                          "1 1 2 2 3 round 1 any\nend 1\n"));
  r = Sandfall({"run", "--replay", replay});
  ExpectRefused(r, replay + ":3:", "unknown material \"g\\x1b]0;owned\\x07old\\x9b1\"");
  EXPECT_FALSE(HasControl(r.err)) << r.err;

  // In a save: the name of a material the table lacks (the engine allows no such name, but a
  // file may hold anything), and a file name.
  WorldDef def = DefaultWorldDef();
  def.width = def.height = 4;
  def.materials = io::DefaultMaterials();
  World w(def);
  w.Set(1, 1, io::DefaultMaterials()->Find("wall"));
  std::vector<uint8_t> bytes = io::EncodeWorld(w);
  const std::string wall = "\x04wall";
  auto at = std::search(bytes.begin(), bytes.end(), wall.begin(), wall.end());
  ASSERT_NE(at, bytes.end());
  std::copy_n("\x1b[2J", 4, at + 1);
  const uint64_t sum = io::SaveChecksum(std::span(bytes).first(bytes.size() - 8));
  for (int i = 0; i < 8; ++i)
    bytes[bytes.size() - 8 + static_cast<size_t>(i)] = static_cast<uint8_t>(sum >> (8 * i));
  const std::string save = dir.Write("odd\rname.sand", std::string(bytes.begin(), bytes.end()));
  r = Sandfall({"run", save, "--steps", "1"});
  ExpectRefused(r, "odd\\rname.sand", "of material \"\\x1b[2J\"");
  EXPECT_FALSE(HasControl(r.err)) << r.err;
}

// [SECTION] 11, 12. Saves, scenes and replays

TEST(CliHostile, ASaveWhoseCountersWouldWrapIsRefused) {
  TempDir dir;
  WorldDef def = DefaultWorldDef();
  def.width = def.height = 8;
  def.materials = io::DefaultMaterials();
  std::vector<uint8_t> bytes = io::EncodeWorld(World(def));
  for (int i = 0; i < 8; ++i) bytes[20 + static_cast<size_t>(i)] = 0xff;  // the step count
  const uint64_t sum = io::SaveChecksum(std::span(bytes).first(bytes.size() - 8));
  for (int i = 0; i < 8; ++i)
    bytes[bytes.size() - 8 + static_cast<size_t>(i)] = static_cast<uint8_t>(sum >> (8 * i));
  const std::string save = dir.Write("old.sand", std::string(bytes.begin(), bytes.end()));
  ExpectRefused(Sandfall({"run", save, "--steps", "2", "--stats"}), save,
                "step count 18446744073709551615 is beyond 2^63");
}

TEST(CliHostile, APngCutShortBeforeItsEndIsRefused) {
  TempDir dir;
  const std::string png = ReadText(Scene("hourglass"));
  ASSERT_EQ(png.substr(png.size() - 8, 4), "IEND");
  const std::string cut = dir.Write("cut.png", png.substr(0, png.size() - 12));
  ExpectRefused(Sandfall({"run", cut, "--steps", "1", "--out", dir / "o.png"}), cut, "no IEND");
  EXPECT_EQ(dir.Files(), std::set<std::string>{"cut.png"});
}

TEST(CliHostile, AMissingSceneOfAReplayNamesTheReplayAndItsLine) {
  TempDir dir;
  const std::string replay =
      dir.Write("r.replay", "sandfall-replay 1\n# made by hand\nscene gone.png\nend 5\n");
  ExpectRefused(Sandfall({"run", "--replay", replay, "--stats"}),
                replay + ":3: scene: ", "gone.png");
}

// [SECTION] Bodies, saves of version 6, replays

/// The bodies of the world a run saved to `save`.
size_t SavedBodies(const std::string& save) {
  WorldDef def = DefaultWorldDef();
  def.materials = io::DefaultMaterials();
  return io::LoadWorld(save, def).Bodies().size();
}

TEST(CliHostile, ABodyBrushDabSprinkledOverTheWholeWorldIsLaidDownWholeAndStaysStatic) {
  // Sprinkled, it was 23,970 bodies, one per speck, and still running after 240 s.
  TempDir dir;
  const std::string replay = dir.Write("specks.replay",
                                       "sandfall-replay 1\nsize 600 600\nbodies on\n0 begin\n"
                                       "0 body wood 300 300 300 300 300 square 0.5 any\nend 60\n");
  const json j = Stats(Sandfall({"run", "--replay", replay, "--stats", "--save", dir / "s.sand"}));
  EXPECT_EQ(j["counts"]["wood"], 600 * 600) << "laid down whole";
  EXPECT_EQ(SavedBodies(dir / "s.sand"), 0u) << "too big for a body";
}

TEST(CliHostile, ThousandsOfBodyDabsMakeAtMostSixtyFourBodies) {
  // 14,400 dabs, each its own part: 60 steps took over 120 s.
  TempDir dir;
  std::string text = "sandfall-replay 1\nsize 600 600\nbodies on\n0 begin\n";
  for (int y = 2; y < 600; y += 5)
    for (int x = 2; x < 600; x += 5) {
      const std::string at = std::to_string(x) + " " + std::to_string(y);
      text += "0 body wood " + at + " " + at + " 1 square 1 any\n";
    }
  const std::string replay = dir.Write("dabs.replay", text + "end 60\n");
  const json j = Stats(Sandfall({"run", "--replay", replay, "--stats", "--save", dir / "d.sand"}));
  EXPECT_EQ(j["counts"]["wood"], 120 * 120 * 9);
  EXPECT_EQ(SavedBodies(dir / "d.sand"), size_t{kMaxBodies});
}

TEST(CliHostile, BodyStrokesOverTheLargestWorldKeepToTheWorldsMemory) {
  // Sixteen body lines over a 4096x4096 world: one body of the whole world took 4.75 GB at
  // 8192x8192 (the world itself, 1.03 GB there, is 0.26 GB here; more under AddressSanitizer).
  TempDir dir;
  std::string text = "sandfall-replay 1\nsize 4096 4096\nbodies on\n0 begin\n";
  for (int i = 0; i < 16; ++i)
    text += "0 body wood 0 " + std::to_string(128 + 256 * i) + " 4095 " +
            std::to_string(128 + 256 * i) + " 128 square 1 any\n";
  const std::string replay = dir.Write("lines.replay", text + "end 3\n");
  const Outcome r = Sandfall({"run", "--replay", replay, "--stats"});
  EXPECT_EQ(Stats(r)["counts"]["wood"], 4096 * 4096);
  EXPECT_LT(r.max_rss_kb, 1024 * 1024) << "peak memory, KB";
}

TEST(CliHostile, TheWorkOfAReplayCountsTheBodiesItMakes) {
  // Each of these dabs can become a body of 3969 cells: 64 of them are made at most, but each
  // asks for the work of making one, 16 times its cells.
  TempDir dir;
  const std::string line = "0 body wood 100 100 100 100 31 square 1 any\n";
  const std::string body = dir.Write(
      "bodies.replay", "sandfall-replay 1\nsize 2048 2048\n" + Repeat(line, 200000) + "end 0\n");
  ExpectRefused(Sandfall({"run", "--replay", body, "--stats"}), body + ":",
                "asks for too much work");
  const std::string painted =
      dir.Write("lines.replay",
                "sandfall-replay 1\nsize 2048 2048\n" +
                    Repeat("0 line wood 100 100 100 100 31 square 1 any\n", 200000) + "end 0\n");
  EXPECT_EQ(Stats(Sandfall({"run", "--replay", painted, "--stats"}))["counts"]["wood"], 3969);
}

TEST(CliHostile, AReplayOfASaveMayNameOnlyTheSavesSeed) {
  // Its seed line was ignored (the save's seed went on), where the C API refused the replay.
  TempDir dir;
  ASSERT_EQ(Sandfall({"run", Scene("hourglass"), "--seed", "5", "--steps", "10", "--save",
                      dir / "s.sand"})
                .code,
            0);
  auto replay = [&](const std::string& name, const std::string& seed) {
    return dir.Write(name, "sandfall-replay 1\nscene s.sand\n" + seed +
                               "10 begin\n10 line sand 100 20 140 20 3 round 1 any\nend 30\n");
  };
  const std::string other = replay("other.replay", "seed 7\n");
  ExpectRefused(Sandfall({"run", "--replay", other, "--stats"}), other + ":3: ",
                "seed 7 is not the seed of its scene s.sand (5): a replay of a save goes on with "
                "the save's seed");
  for (const std::string seed : {"seed 5\n", ""}) {
    const json j = Stats(Sandfall({"run", "--replay", replay("own.replay", seed), "--stats"}));
    EXPECT_EQ(j["seed"], 5);
    EXPECT_EQ(j["steps"], 30);
  }
}

TEST(CliHostile, SavingAndLoadingALargeWorldTakeLittleMoreMemoryThanTheWorld) {
  // Saving or loading an 8192x8192 world peaked at 2.6 times the world: the whole payload was
  // made (or unpacked) beside it, and each layer copied again. It is packed and unpacked a layer
  // at a time. (AddressSanitizer's quarantine would keep what is freed: not here.)
  TempDir dir;
  Options o;
  o.env = {{"ASAN_OPTIONS", "detect_leaks=0:quarantine_size_mb=0"}};
  const std::string fill = dir.Write(
      "fill.replay", "sandfall-replay 1\nsize 4096 4096\n0 rect sand 0 0 4095 4095 1 any\nend 0\n");
  const Outcome world = Sandfall({"run", "--replay", fill, "--stats"}, o);
  ASSERT_EQ(world.code, 0) << world.err;
  const Outcome save = Sandfall({"run", "--replay", fill, "--save", dir / "big.sand"}, o);
  ASSERT_EQ(save.code, 0) << save.err;
  const Outcome load = Sandfall({"run", dir / "big.sand", "--steps", "0", "--stats"}, o);
  EXPECT_EQ(Stats(load)["counts"]["sand"], 4096 * 4096);
  EXPECT_LT(save.max_rss_kb, world.max_rss_kb * 13 / 10) << "the world alone: " << world.max_rss_kb;
  EXPECT_LT(load.max_rss_kb, world.max_rss_kb * 15 / 10) << "the world alone: " << world.max_rss_kb;
}

TEST(CliHostile, OptionsThatContradictOrNeedAnotherAreRefused) {
  // Each was taken without a word: the last of --bodies and --no-bodies won, and --view and
  // --every did nothing.
  TempDir dir;
  const std::string scene = Scene("hourglass");
  ExpectRefused(Sandfall({"run", scene, "--steps", "1", "--no-bodies", "--bodies"}),
                "run: --bodies and --no-bodies say opposite things: give one");
  ExpectRefused(Sandfall({"bench", "--steps", "1", "--bodies", "--no-bodies"}),
                "bench: --bodies and --no-bodies say opposite things: give one");
  ExpectRefused(Sandfall({"play", "--bodies", "--no-bodies"}, NoDisplay()),
                "play: --bodies and --no-bodies say opposite things: give one");
  ExpectRefused(Sandfall({"run", scene, "--steps", "1", "--view", "heat"}),
                "--view requires --out");
  ExpectRefused(Sandfall({"run", scene, "--steps", "1", "--every", "2", "--out", dir / "a.png"}),
                "--every requires --gif");
  EXPECT_EQ(dir.Files(), std::set<std::string>{});
  EXPECT_EQ(Sandfall({"run", scene, "--steps", "1", "--view", "heat", "--out", dir / "b.png"}).code,
            0);
}

}  // namespace
}  // namespace sandfall
