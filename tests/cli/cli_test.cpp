// The `sandfall` command line as scripts use it: the real binary, its stdout, stderr and exit
// code. See "The command line" in DESIGN.md.
#include <dirent.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "sandfall/io.h"
#include "sandfall/material_keys.h"
#include "sandfall/render.h"
#include "temp_dir.h"

namespace sandfall {
namespace {

using sandfall::test::TempDir;

using nlohmann::json;

const std::string kBinary = SANDFALL_BINARY;
const std::string kSource = SANDFALL_SOURCE_DIR;

std::string Scene(const std::string& name) {
  return kSource + "/scenes/" + name + ".png";
}

std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool Exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

struct Result {
  int code = -1;
  std::string out, err;
  /// The lines of stderr.
  std::vector<std::string> ErrLines() const {
    std::vector<std::string> lines;
    size_t start = 0;
    while (start < err.size()) {
      size_t end = err.find('\n', start);
      if (end == std::string::npos) end = err.size();
      lines.push_back(err.substr(start, end - start));
      start = end + 1;
    }
    return lines;
  }
};

/// Runs `sandfall ARGS` through /bin/sh (args are already quoted as needed).
Result Sandfall(const std::string& args) {
  char templ[] = "/tmp/sandfall_cli_err_XXXXXX";
  int fd = ::mkstemp(templ);
  EXPECT_GE(fd, 0);
  if (fd >= 0) ::close(fd);
  std::string command = Quote(kBinary) + " " + args + " 2>" + Quote(templ) + " </dev/null";
  Result r;
  FILE* pipe = ::popen(command.c_str(), "r");
  EXPECT_NE(pipe, nullptr) << command;
  if (!pipe) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
  int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.err = ReadText(templ);
  std::remove(templ);
  return r;
}

json Stats(const std::string& args) {
  Result r = Sandfall("run " + args + " --stats");
  EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
  EXPECT_EQ(r.err, "") << args;
  json j = json::parse(r.out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << r.out;
  return j;
}

int64_t Total(const json& counts) {
  int64_t sum = 0;
  for (auto& [name, n] : counts.items()) sum += n.get<int64_t>();
  return sum;
}

/// Expects the one-line failure the design asks for: exit 2, "sandfall: ..." naming `file`.
void ExpectUsageError(const Result& r, const std::string& file) {
  EXPECT_EQ(r.code, 2) << r.err;
  std::vector<std::string> lines = r.ErrLines();
  ASSERT_EQ(lines.size(), 1u) << "exactly one line on stderr:\n" << r.err;
  EXPECT_EQ(lines[0].rfind("sandfall: ", 0), 0u) << lines[0];
  EXPECT_EQ(r.err.back(), '\n') << "the line ends in a newline";
  if (!file.empty()) {
    EXPECT_NE(lines[0].find(file), std::string::npos) << lines[0];
  }
  EXPECT_EQ(r.out, "") << "nothing on stdout";
}

TEST(Cli, HelpExitsZero) {
  Result r = Sandfall("--help");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("run"), std::string::npos);
  EXPECT_NE(r.out.find("materials"), std::string::npos);
  Result run = Sandfall("run --help");
  EXPECT_EQ(run.code, 0) << run.err;
  for (const char* option : {"--steps", "--seed", "--threads", "--out", "--out-scene", "--stats"})
    EXPECT_NE(run.out.find(option), std::string::npos) << option;
}

TEST(Cli, RunHelpGivesTheHeatViewsColours) {
  Result r = Sandfall("run --help");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("blue -60 C, cyan 0 C, grey 22 C, green 100 C, yellow 300 C, orange 800 C, "
                       "white 1500 C"),
            std::string::npos)
      << r.out;
}

TEST(Cli, VersionPrintsTheVersion) {
  Result r = Sandfall("--version");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "sandfall 0.1.0\n");
}

TEST(Cli, MaterialsListsTheNames) {
  Result r = Sandfall("materials");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  for (const MaterialDef& m : io::DefaultMaterials()->Defs()) {
    EXPECT_NE(r.out.find(m.name), std::string::npos) << m.name;
    EXPECT_NE(r.out.find(io::ColorHex(m.color)), std::string::npos) << m.name;
  }
  // Reactions say when they happen beyond touching.
  EXPECT_NE(
      r.out.find(
          "sand + water -> wet_sand + empty  (0.25, up to 99 C, when a comes to rest, 33 % of them "
          "change b)"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("salt + water -> empty + saltwater  (0.05)"), std::string::npos) << r.out;
}

TEST(Cli, MaterialsKeysPrintsTheTableOfTheDocs) {
  Result r = Sandfall("materials --keys");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, MaterialKeysMarkdown());
  EXPECT_NE(r.out.find("| `hot_at`, `hot_latent`, `hot_into` | degrees, degrees, material |"),
            std::string::npos)
      << r.out;
}

TEST(Cli, MaterialsJsonHasEveryMaterial) {
  Result r = Sandfall("materials --json");
  ASSERT_EQ(r.code, 0) << r.err;
  json j = json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  ASSERT_TRUE(j.is_array());
  auto table = io::DefaultMaterials();
  ASSERT_EQ(j.size(), static_cast<size_t>(table->Size()));
  const std::regex hex("#[0-9a-f]{6}");
  const std::set<std::string> kinds = {"empty", "static", "powder", "liquid", "gas", "fire"};
  std::set<std::string> colors;
  for (size_t i = 0; i < j.size(); ++i) {
    const json& m = j[i];
    ASSERT_TRUE(m.contains("id")) << m.dump();
    for (const MaterialKey& key : MaterialKeys())
      ASSERT_TRUE(m.contains(std::string(key.name))) << key.name << " in " << m.dump();
    EXPECT_EQ(m["id"].get<int>(), static_cast<int>(i));
    EXPECT_EQ(m["name"].get<std::string>(), table->Def(static_cast<int>(i)).name);
    std::string color = m["color"].get<std::string>();
    EXPECT_TRUE(std::regex_match(color, hex)) << color;
    EXPECT_TRUE(colors.insert(color).second) << "unique: " << color;
    EXPECT_EQ(color, io::ColorHex(table->Def(static_cast<int>(i)).color));
    EXPECT_TRUE(kinds.count(m["kind"].get<std::string>())) << m["kind"];
    EXPECT_TRUE(m["density"].is_number());
    EXPECT_GT(m["density"].get<double>(), 0.0);
  }
  EXPECT_EQ(j[0]["name"], "empty");
  EXPECT_EQ(j[0]["color"], "#000000");
}

TEST(Cli, MaterialsJsonOfACustomFile) {
  TempDir dir;
  std::string path = dir.Write(
      "mine.toml",
      "[[material]]\nname = \"empty\"\ncolor = \"#000000\"\nkind = \"empty\"\n"
      "[[material]]\nname = \"goo\"\ncolor = \"#00FF00\"\nkind = \"liquid\"\ndensity = 1200\n");
  Result r = Sandfall("materials --json --materials " + Quote(path));
  ASSERT_EQ(r.code, 0) << r.err;
  json j = json::parse(r.out);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[1]["name"], "goo");
  EXPECT_EQ(j[1]["color"], "#00ff00");
  EXPECT_EQ(j[1]["kind"], "liquid");
  EXPECT_DOUBLE_EQ(j[1]["density"].get<double>(), 1200.0);
}

TEST(Cli, RunStatsIsOneJsonObject) {
  Result r = Sandfall("run " + Quote(Scene("hourglass")) + " --steps 30 --stats");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  ASSERT_FALSE(r.out.empty());
  EXPECT_EQ(r.out.back(), '\n');
  EXPECT_EQ(r.out.find('\n'), r.out.size() - 1) << "one line: " << r.out;
  json j = json::parse(r.out);
  ASSERT_TRUE(j.is_object());
  for (const char* key : {"width", "height", "steps", "seed", "hash", "counts"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["width"], 240);
  EXPECT_EQ(j["height"], 360);
  EXPECT_EQ(j["steps"], 30);
  EXPECT_EQ(j["seed"], 1);
  std::string hash = j["hash"].get<std::string>();
  EXPECT_TRUE(std::regex_match(hash, std::regex("[0-9a-f]{16}"))) << hash;
  ASSERT_TRUE(j["counts"].is_object());
  EXPECT_EQ(j["counts"].size(), static_cast<size_t>(io::DefaultMaterials()->Size()));
  EXPECT_EQ(Total(j["counts"]), 240 * 360);

  json start = Stats(Quote(Scene("hourglass")) + " --steps 0");
  EXPECT_EQ(start["steps"], 0);
  EXPECT_GT(start["counts"]["sand"].get<int64_t>(), 1000);
  EXPECT_EQ(j["counts"]["sand"], start["counts"]["sand"]) << "sand is conserved";
  EXPECT_EQ(j["counts"]["wall"], start["counts"]["wall"]);
  EXPECT_NE(j["hash"], start["hash"]) << "the sand moved";
}

TEST(Cli, TheSameSeedGivesTheSameHash) {
  std::string args = Quote(Scene("demo")) + " --steps 30 --seed 42";
  json a = Stats(args), b = Stats(args);
  EXPECT_EQ(a["seed"], 42);
  EXPECT_EQ(a["hash"], b["hash"]);
  EXPECT_EQ(a["counts"], b["counts"]);
}

TEST(Cli, ADifferentSeedGivesADifferentHash) {
  json a = Stats(Quote(Scene("demo")) + " --steps 30 --seed 1");
  json b = Stats(Quote(Scene("demo")) + " --steps 30 --seed 2");
  EXPECT_NE(a["hash"], b["hash"]);
  EXPECT_EQ(Total(a["counts"]), Total(b["counts"]));
}

TEST(Cli, ThreadCountNeverChangesTheHash) {
  std::string args = Quote(Scene("demo")) + " --steps 40 --seed 7";
  json one = Stats(args + " --threads 1");
  json two = Stats(args + " --threads 2");
  json three = Stats(args + " --threads 3");
  json all = Stats(args + " --threads 0");
  EXPECT_EQ(one["hash"], two["hash"]);
  EXPECT_EQ(one["hash"], three["hash"]);
  EXPECT_EQ(one["hash"], all["hash"]);
}

TEST(Cli, NoFastPathsNeverChangesTheHash) {
  for (const char* scene : {"demo", "hourglass"}) {
    std::string args = Quote(Scene(scene)) + " --steps 40 --threads 2";
    EXPECT_EQ(Stats(args)["hash"], Stats(args + " --no-fast-paths")["hash"]) << scene;
  }
}

TEST(Cli, NoSleepNeverChangesTheHash) {
  for (const char* scene : {"demo", "hourglass"}) {
    std::string args = Quote(Scene(scene)) + " --steps 40 --threads 2";
    EXPECT_EQ(Stats(args)["hash"], Stats(args + " --no-sleep")["hash"]) << scene;
  }
}

TEST(Cli, OutWritesAPngOfTheScenesSize) {
  TempDir dir;
  std::string out = dir / "render.png";
  Result r = Sandfall("run " + Quote(Scene("oil_on_water")) + " --steps 5 --out " + Quote(out));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "") << "no --stats, nothing on stdout";
  io::Image img = io::ReadPng(out);
  EXPECT_EQ(img.width, 300);
  EXPECT_EQ(img.height, 240);
  EXPECT_EQ(dir.Files(), std::set<std::string>{"render.png"}) << "no temporary file left";
}

TEST(Cli, TheHeatAndAirViewsHaveTheirLegendUnderTheWorldNotOverIt) {
  TempDir dir;
  for (const char* view : {"heat", "air"}) {
    const std::string out = dir / (std::string(view) + ".png");
    Result r = Sandfall("run " + Quote(Scene("oil_on_water")) + " --steps 5 --view " + view +
                        " --out " + Quote(out));
    ASSERT_EQ(r.code, 0) << r.err;
    io::Image img = io::ReadPng(out);
    EXPECT_EQ(img.width, 300);
    ASSERT_EQ(img.height, 240 + 2 + render::kLegendRows) << "the world, two black rows, the legend";
    std::vector<uint8_t> legend(300 * render::kLegendRows * 4);
    render::RenderLegend(std::string(view) == "heat" ? render::View::kHeat : render::View::kAir,
                         300, legend);
    EXPECT_TRUE(std::equal(legend.begin(), legend.end(),
                           img.rgba.end() - static_cast<std::ptrdiff_t>(legend.size())))
        << view << ": the legend is the last rows";
  }
}

TEST(Cli, OutSceneLoadsBackWithTheSameCounts) {
  TempDir dir;
  std::string out = dir / "after.png";
  json ran = Stats(Quote(Scene("demo")) + " --steps 25 --out-scene " + Quote(out));
  ASSERT_TRUE(Exists(out));
  json again = Stats(Quote(out) + " --steps 0");
  EXPECT_EQ(again["width"], ran["width"]);
  EXPECT_EQ(again["height"], ran["height"]);
  EXPECT_EQ(again["counts"], ran["counts"]);
  EXPECT_EQ(dir.Files(), std::set<std::string>{"after.png"});
}

TEST(Cli, OutAndOutSceneTogether) {
  TempDir dir;
  Result r = Sandfall("run " + Quote(Scene("campfire")) + " --steps 3 --out " +
                      Quote(dir / "a.png") + " --out-scene " + Quote(dir / "b.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(io::ReadPng(dir / "a.png").width, 320);
  EXPECT_EQ(io::ReadPng(dir / "b.png").height, 260);
}

TEST(Cli, ACreationWrittenByRunOpensWithTheSameHashAsItsSave) {
  TempDir dir;
  const std::string creation = dir / "shared.png", save = dir / "shared.sand";
  json ran = Stats(Quote(Scene("demo")) + " --steps 40 --save " + Quote(save) + " --out-creation " +
                   Quote(creation) + " --title 'A hut'");
  EXPECT_EQ(io::ReadPng(creation).width, ran["width"]) << "a picture any PNG reader opens";
  json opened = Stats(Quote(creation) + " --steps 0");
  EXPECT_EQ(opened["hash"], ran["hash"]);
  EXPECT_EQ(opened["steps"], ran["steps"]);
  EXPECT_EQ(Stats(Quote(creation) + " --steps 25")["hash"],
            Stats(Quote(save) + " --steps 25")["hash"])
      << "it goes on as its save does";
}

/// A materials file of one powder, grit, as dir/m.toml, and dir/grit.png: a row of 10 grit.
void WriteGrit(const TempDir& dir) {
  dir.Write("m.toml",
            "[[material]]\nname = \"empty\"\ncolor = \"#000000\"\nkind = \"empty\"\n"
            "[[material]]\nname = \"grit\"\ncolor = \"#ff00ff\"\nkind = \"powder\"\n"
            "density = 1500\nterminal_speed = 4\n");
  io::Image img(20, 20);
  for (int x = 5; x < 15; ++x) {
    uint8_t* p = &img.rgba[(static_cast<size_t>(2) * 20 + x) * 4];
    p[0] = 255, p[1] = 0, p[2] = 255, p[3] = 255;
  }
  io::WritePng(dir / "grit.png", img);
}

TEST(Cli, ACreationMadeUnderAMaterialsFileCarriesIt) {
  TempDir dir;
  WriteGrit(dir);
  const std::string creation = dir / "grit-shared.png";
  json ran = Stats(Quote(dir / "grit.png") + " --materials " + Quote(dir / "m.toml") +
                   " --steps 10 --out-creation " + Quote(creation));
  json opened = Stats(Quote(creation) + " --steps 0");
  EXPECT_EQ(opened["hash"], ran["hash"]);
  EXPECT_EQ(opened["counts"]["grit"], 10);
}

TEST(Cli, OutLinkWritesALinkTextOnlyForAWorldThatFitsAUrl) {
  TempDir dir;
  const std::string link = dir / "world.link";
  Result r =
      Sandfall("run --replay " + Quote(kSource + "/scenes/experiments/switch_on_and_off.replay") +
               " --steps 10 --out-link " + Quote(link));
  EXPECT_EQ(r.code, 0) << r.err;
  const std::string text = ReadText(link);
  ASSERT_GT(text.size(), 100u);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(
      text.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_"),
      text.size() - 1);
  r = Sandfall("run " + Quote(Scene("demo")) + " --steps 5 --out-link " + Quote(dir / "big.link"));
  ExpectUsageError(r, "big.link");
  EXPECT_NE(r.err.find("--out-creation"), std::string::npos) << "it offers the picture";
  EXPECT_EQ(dir.Files(), (std::set<std::string>{"world.link"}));
}

/// A folder removed with everything in it when the test ends.
struct Tree {
  std::string path;
  ~Tree() { std::filesystem::remove_all(path); }
};

/// dir/in with two creations: a campfire titled `title` and sand over water.
std::string TwoCreations(const TempDir& dir, const std::string& title) {
  const std::string in = dir / "in";
  ::mkdir(in.c_str(), 0755);
  Sandfall("run " + Quote(Scene("campfire")) + " --steps 5 --out-creation " +
           Quote(in + "/b-fire.png") + " --title " + Quote(title));
  Sandfall("run " + Quote(Scene("sand_and_water")) + " --steps 5 --out-creation " +
           Quote(in + "/a-sand.png"));
  return in;
}

TEST(CliGallery, AFolderOfCreationsBecomesAnIndexOfThumbnailsOpeningInThePage) {
  TempDir dir;
  Tree site{dir / "site"}, inputs{dir / "in"};
  const std::string in = TwoCreations(dir, "Fire & <roof>");
  Result r = Sandfall("gallery " + Quote(in) + " " + Quote(dir / "site"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::string html = ReadText(dir / "site/index.html");
  EXPECT_NE(html.find("Fire &amp; &lt;roof&gt;"), std::string::npos) << "its title, escaped";
  EXPECT_NE(html.find("href=\"../index.html?open=site/b-fire.png\""), std::string::npos) << html;
  EXPECT_NE(html.find("a-sand"), std::string::npos) << "an untitled one under its file's name";
  EXPECT_LT(html.find("a-sand"), html.find("b-fire")) << "in name order";
  json list = json::parse(ReadText(dir / "site/gallery.json"));
  ASSERT_EQ(list["creations"].size(), 2u);
  EXPECT_EQ(list["creations"][1]["title"], "Fire & <roof>");
  EXPECT_EQ(list["creations"][1]["width"], 320);
  for (const std::string name : {"a-sand.png", "b-fire.png"}) {
    EXPECT_EQ(ReadText(dir / "site/" + name), ReadText(in + "/" + name)) << "the creation itself";
    const io::Image thumb = io::ReadPng(dir / "site/thumbs/" + name);
    EXPECT_EQ(std::max(thumb.width, thumb.height), 160) << name;
  }
  EXPECT_EQ(Stats(Quote(dir / "site/b-fire.png") + " --steps 0")["hash"],
            Stats(Quote(in + "/b-fire.png") + " --steps 0")["hash"]);
}

TEST(CliGallery, ABadCreationIsNamedAndTheOldGalleryStaysWhole) {
  TempDir dir;
  Tree site{dir / "site"}, inputs{dir / "in"};
  const std::string in = TwoCreations(dir, "fire");
  ASSERT_EQ(Sandfall("gallery " + Quote(in) + " " + Quote(dir / "site")).code, 0);
  const std::string before = ReadText(dir / "site/index.html");
  std::filesystem::copy_file(Scene("electric"), in + "/c-scene.png");
  Result r = Sandfall("gallery " + Quote(in) + " " + Quote(dir / "site"));
  ExpectUsageError(r, "c-scene.png");
  EXPECT_NE(r.err.find("not a creation"), std::string::npos) << r.err;
  const std::string cut = ReadText(in + "/b-fire.png");
  std::filesystem::remove(in + "/c-scene.png");
  dir.Write("in/b-fire.png", cut.substr(0, cut.size() / 2));
  r = Sandfall("gallery " + Quote(in) + " " + Quote(dir / "site"));
  ExpectUsageError(r, "b-fire.png");
  EXPECT_EQ(ReadText(dir / "site/index.html"), before);
  EXPECT_EQ(dir.Files(), (std::set<std::string>{"in", "site"})) << "no temporary folder left";
}

TEST(CliGallery, AFolderItDidNotMakeIsNotReplaced) {
  TempDir dir;
  Tree inputs{dir / "in"};
  const std::string in = TwoCreations(dir, "fire");
  dir.Write("notes.txt", "mine");
  ExpectUsageError(Sandfall("gallery " + Quote(in) + " " + Quote(dir / "notes.txt")), "notes.txt");
  EXPECT_EQ(ReadText(dir / "notes.txt"), "mine");
  ExpectUsageError(Sandfall("gallery " + Quote(dir / "missing") + " " + Quote(dir / "out")),
                   "missing");
  EXPECT_EQ(dir.Files(), (std::set<std::string>{"in", "notes.txt"}));
}

TEST(Cli, CustomMaterialsRunAScene) {
  TempDir dir;
  WriteGrit(dir);
  json j = Stats(Quote(dir / "grit.png") + " --steps 30 --materials " + Quote(dir / "m.toml"));
  EXPECT_EQ(j["counts"]["grit"], 10);
  EXPECT_EQ(j["counts"]["empty"], 390);
  EXPECT_FALSE(j["counts"].contains("sand"));
}

// --- bench: rates that tell the truth (docs/performance.md) ---

json BenchJson(const std::string& args) {
  Result r = Sandfall("bench " + args + " --json");
  EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
  EXPECT_EQ(r.err, "") << args;
  json j = json::parse(r.out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << r.out;
  return j;
}

/// Paints `material` into a scene image at the cells where `where(x, y)` holds.
template <typename Where>
void PaintScene(io::Image& img, const std::string& material, Where where) {
  const uint32_t rgb = io::DefaultMaterials()->Def(io::DefaultMaterials()->Find(material)).color;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (where(x, y)) {
        uint8_t* p = &img.rgba[(static_cast<size_t>(y) * img.width + x) * 4];
        p[0] = static_cast<uint8_t>(rgb >> 16), p[1] = static_cast<uint8_t>(rgb >> 8);
        p[2] = static_cast<uint8_t>(rgb), p[3] = 255;
      }
}

/// A 10x10 block of sand high in a 64x64 world: 100 particles that fall, land and sleep.
std::string SandBlock(TempDir& dir) {
  io::Image img(64, 64);
  PaintScene(img, "sand", [](int x, int y) { return x >= 27 && x < 37 && y >= 2 && y < 12; });
  io::WritePng(dir / "block.png", img);
  return dir / "block.png";
}

/// A ratio printed anywhere: a number followed by "x" and no digit ("1.2x", "(3x)").
bool PrintsARatio(const std::string& text) {
  return std::regex_search(text, std::regex("[0-9]x([^0-9]|$)")) ||
         text.find("speedup") != std::string::npos;
}

TEST(CliBench, JsonGivesEveryFigureConsistentlyAndNoRatio) {
  json j = BenchJson("--scene mix --size 48x48 --steps 20 --threads 1");
  for (const char* key : {"scene", "width", "height", "steps", "warmup", "threads", "seconds",
                          "particles", "particle_updates", "particle_updates_per_s", "steps_per_s",
                          "ms_per_step", "chunks_awake_per_step", "cells_visited_per_step", "hash",
                          "world_bytes_per_cell", "peak_rss_bytes_per_cell"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"speedup", "baseline", "seed_reference"})
    EXPECT_FALSE(j.contains(key)) << key << " is printed only with --seed-reference, or never";
  EXPECT_EQ(j["scene"], "mix");
  EXPECT_EQ(j["width"], 48);
  EXPECT_EQ(j["height"], 48);
  EXPECT_EQ(j["steps"], 20);
  EXPECT_EQ(j["warmup"], 0);
  EXPECT_EQ(j["threads"], 1);
  const double seconds = j["seconds"];
  ASSERT_GT(seconds, 0.0);
  EXPECT_NEAR(j["steps_per_s"].get<double>() * seconds, 20.0, 1e-9);
  EXPECT_NEAR(j["ms_per_step"].get<double>() * 20.0, 1000.0 * seconds, 1e-9);
  const double updates = j["particle_updates"];
  EXPECT_GT(updates, 0.0);
  EXPECT_NEAR(j["particle_updates_per_s"].get<double>() * seconds, updates, 1e-6 * updates);
  // At most every moving particle in every step.
  EXPECT_LE(updates, j["particles"].get<double>() * 20.0 * (1 + 1e-12));
  EXPECT_GT(j["world_bytes_per_cell"].get<double>(), 4.0);
  EXPECT_EQ(j["hash"].get<std::string>().size(), 16u);
}

TEST(CliBench, AFallingBlockCountsEachOfItsGrainsInEveryStep) {
  TempDir dir;
  const std::string scene = SandBlock(dir);
  json j = BenchJson("--scene " + Quote(scene) + " --steps 10 --threads 2");
  EXPECT_EQ(j["particles"], 100.0);
  EXPECT_EQ(j["particle_updates"], 1000);
  // The world timed and counted is the scene run for those steps.
  EXPECT_EQ(j["hash"], Stats(Quote(scene) + " --steps 10")["hash"]);
}

TEST(CliBench, FiftyBodiesInTheStreamsEndTheSameAtOneAndTwoThreads) {
  // Fifty blocks fall into the streams, float and tumble: at every step Box2D runs beside the
  // cells' step, and the reading of what they collide with (tens of thousands of cells, past
  // kReadApart in engine/src/bodies.cpp) and each body's lift, placement and lifting out (past
  // kFloatApart and kPlaceApart) are shared among the threads.
  const std::string args = "--scene bodies_busy --warmup 120 --steps 20";
  json one = BenchJson(args + " --threads 1");
  json two = BenchJson(args + " --threads 2");
  EXPECT_EQ(one["hash"], two["hash"]);
}

TEST(CliBench, TheDemoSceneIsTheDemoPictureAndStretchesToLargerSizes) {
  // By name from any folder, it is the world the picture makes.
  json named = BenchJson("--scene demo --warmup 20 --steps 10 --threads 2");
  json picture =
      BenchJson("--scene " + Quote(Scene("demo")) + " --warmup 20 --steps 10 --threads 2");
  EXPECT_EQ(named["hash"], picture["hash"]);
  EXPECT_EQ(named["width"], 600);

  // Larger, every part of the picture is there, as much larger: a twice as wide and high world
  // holds about four times the moving particles.
  json twice = BenchJson("--scene demo --size 1200x1200 --warmup 0 --steps 1 --threads 2");
  EXPECT_EQ(twice["width"], 1200);
  const double ratio =
      twice["particles"].get<double>() /
      BenchJson("--scene demo --warmup 0 --steps 1 --threads 2")["particles"].get<double>();
  EXPECT_NEAR(ratio, 4.0, 0.1);

  Result smaller = Sandfall("bench --scene demo --size 300x300 --steps 1");
  EXPECT_EQ(smaller.code, 2);
  EXPECT_NE(smaller.err.find("the demo scene is drawn at 600x600"), std::string::npos)
      << smaller.err;
}

TEST(CliBench, SleepingGrainsAreNotCounted) {
  TempDir dir;
  json j = BenchJson("--scene " + Quote(SandBlock(dir)) + " --steps 300 --threads 1");
  EXPECT_EQ(j["particles"], 100.0);
  const int64_t updates = j["particle_updates"];
  EXPECT_GT(updates, 1000) << "counted while it fell";
  EXPECT_LT(updates, 100 * 300 / 2) << "not counted once it lay asleep on the floor";

  json settled = BenchJson("--scene settled --size 128x128 --steps 50 --threads 1");
  EXPECT_GT(settled["particles"].get<double>(), 1000.0);
  EXPECT_EQ(settled["particle_updates"], 0) << "a world at rest updates nothing";
  EXPECT_EQ(settled["particle_updates_per_s"], 0.0);
  EXPECT_GT(settled["steps_per_s"].get<double>(), 0.0);
}

TEST(CliBench, AWorldOfStaticCellsHasNoParticleUpdates) {
  TempDir dir;
  io::Image img(64, 64);
  PaintScene(img, "wall", [](int, int) { return true; });
  PaintScene(img, "wood", [](int x, int) { return x < 8; });
  PaintScene(img, "metal", [](int, int y) { return y > 56; });
  PaintScene(img, "heater", [](int x, int y) { return x >= 30 && x < 34 && y >= 30 && y < 34; });
  io::WritePng(dir / "walls.png", img);
  json j = BenchJson("--scene " + Quote(dir / "walls.png") + " --steps 30 --threads 1");
  EXPECT_EQ(j["particles"], 0.0);
  EXPECT_EQ(j["particle_updates"], 0);
  EXPECT_EQ(j["particle_updates_per_s"], 0.0);
}

TEST(CliBench, TextGivesTheRatesAndNoRatio) {
  Result r = Sandfall("bench --scene mix --size 48x48 --steps 5 --threads 1");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("steps/s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ms/step"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("particle updates/s"), std::string::npos) << r.out;
  EXPECT_FALSE(PrintsARatio(r.out)) << r.out;
  EXPECT_EQ(r.out.find("seed"), std::string::npos) << "the seed's algorithm only on request";
}

TEST(CliBench, TheSeedsAlgorithmIsAHistoricalReferenceWithNoRatio) {
  json j = BenchJson("--scene mix --size 48x48 --steps 5 --threads 1 --seed-reference");
  ASSERT_TRUE(j.contains("seed_reference"));
  const json& seed = j["seed_reference"];
  EXPECT_EQ(seed.size(), 3u) << seed.dump();
  EXPECT_GT(seed["seconds"].get<double>(), 0.0);
  EXPECT_NEAR(seed["steps_per_s"].get<double>() * seed["seconds"].get<double>(), 5.0, 1e-9);
  EXPECT_NEAR(seed["ms_per_step"].get<double>() * 5.0, 1000.0 * seed["seconds"].get<double>(),
              1e-9);
  EXPECT_FALSE(j.contains("speedup"));

  Result r = Sandfall("bench --scene mix --size 48x48 --steps 5 --threads 1 --seed-reference");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("historical reference"), std::string::npos) << r.out;
  EXPECT_FALSE(PrintsARatio(r.out)) << r.out;

  // Unless asked for, it is left out.
  EXPECT_FALSE(BenchJson("--scene mix --size 48x48 --steps 2").contains("seed_reference"));
}

// --- Errors: exit 2, one line "sandfall: ..." naming the file, no output file. ---

TEST(CliErrors, MissingSceneFile) {
  TempDir dir;
  std::string scene = dir / "nowhere.png", out = dir / "out.png", out_scene = dir / "scene.png";
  Result r = Sandfall("run " + Quote(scene) + " --steps 3 --out " + Quote(out) + " --out-scene " +
                      Quote(out_scene) + " --stats");
  ExpectUsageError(r, scene);
  EXPECT_FALSE(Exists(out));
  EXPECT_FALSE(Exists(out_scene));
  EXPECT_TRUE(dir.Files().empty());
}

TEST(CliErrors, CorruptPng) {
  TempDir dir;
  std::mt19937 rng(5);
  std::string junk(3000, '\0');
  for (char& c : junk) c = static_cast<char>(rng());
  std::string scene = dir.Write("junk.png", junk);
  Result r = Sandfall("run " + Quote(scene) + " --steps 3 --out " + Quote(dir / "out.png"));
  ExpectUsageError(r, scene);
  EXPECT_EQ(dir.Files(), std::set<std::string>{"junk.png"});
}

TEST(CliErrors, TruncatedPng) {
  TempDir dir;
  std::string bytes = ReadText(Scene("hourglass"));
  std::string scene = dir.Write("half.png", bytes.substr(0, bytes.size() / 2));
  Result r = Sandfall("run " + Quote(scene) + " --steps 3 --out-scene " + Quote(dir / "o.png"));
  ExpectUsageError(r, scene);
  EXPECT_EQ(dir.Files(), std::set<std::string>{"half.png"});
}

TEST(CliErrors, UnknownColourInScene) {
  TempDir dir;
  io::Image img(8, 8);
  uint8_t* p = &img.rgba[(static_cast<size_t>(5) * 8 + 3) * 4];
  p[0] = 0x12, p[1] = 0x34, p[2] = 0x56, p[3] = 255;
  std::string scene = dir / "odd.png";
  io::WritePng(scene, img);
  Result r = Sandfall("run " + Quote(scene) + " --steps 3 --out " + Quote(dir / "out.png"));
  ExpectUsageError(r, scene);
  EXPECT_NE(r.err.find("#123456"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(3, 5)"), std::string::npos) << r.err;
  EXPECT_EQ(dir.Files(), std::set<std::string>{"odd.png"});
}

TEST(CliErrors, ACreationStrippedOfItsWorldSaysSoInOneLine) {
  TempDir dir;
  const std::string creation = dir / "shared.png", stripped = dir / "stripped.png";
  Sandfall("run " + Quote(Scene("campfire")) + " --steps 5 --out-creation " + Quote(creation));
  io::WritePng(stripped, io::ReadPng(creation));  // as a host re-encodes a picture
  Result r = Sandfall("run " + Quote(stripped) + " --steps 3 --out " + Quote(dir / "out.png"));
  ExpectUsageError(r, stripped);
  EXPECT_NE(r.err.find("shared creation"), std::string::npos) << r.err;
  EXPECT_EQ(dir.Files(), (std::set<std::string>{"shared.png", "stripped.png"}));
}

TEST(CliErrors, ACreationCutShortSaysSoAndWritesNothing) {
  TempDir dir;
  const std::string creation = dir / "shared.png";
  Sandfall("run " + Quote(Scene("campfire")) + " --steps 5 --out-creation " + Quote(creation));
  const std::string bytes = ReadText(creation);
  // Past the PNG's header and the creation's title, inside the world's chunk.
  const std::string cut = dir.Write("cut.png", bytes.substr(0, 300));
  Result r =
      Sandfall("run " + Quote(cut) + " --steps 3 --out-creation " + Quote(dir / "again.png"));
  ExpectUsageError(r, cut);
  EXPECT_NE(r.err.find("cut short"), std::string::npos) << r.err;
  EXPECT_EQ(dir.Files(), (std::set<std::string>{"shared.png", "cut.png"}));
}

TEST(CliErrors, BrokenMaterialsFile) {
  TempDir dir;
  std::string toml = dir.Write("bad.toml",
                               "[[material]]\n"
                               "name = \"empty\"\n"
                               "color = \"#000000\"\n"
                               "kind = \"empty\"\n"
                               "density = \"heavy\"\n");
  Result r = Sandfall("run " + Quote(Scene("hourglass")) + " --steps 3 --materials " + Quote(toml) +
                      " --out " + Quote(dir / "out.png"));
  ExpectUsageError(r, toml + ":5:");
  EXPECT_NE(r.err.find("density"), std::string::npos) << r.err;
  EXPECT_EQ(dir.Files(), std::set<std::string>{"bad.toml"});

  Result listed = Sandfall("materials --materials " + Quote(toml));
  ExpectUsageError(listed, toml + ":5:");
  Result missing = Sandfall("materials --materials " + Quote(dir / "none.toml"));
  ExpectUsageError(missing, dir / "none.toml");
}

TEST(CliErrors, SyntaxErrorInMaterialsFileIsOneLine) {
  TempDir dir;
  std::string toml = dir.Write("syntax.toml", "[[material]]\nname = \"empty\nkind = = 3\n");
  Result r = Sandfall("materials --json --materials " + Quote(toml));
  ExpectUsageError(r, toml + ":2:");
}

TEST(CliErrors, UnknownOption) {
  ExpectUsageError(Sandfall("--frobnicate"), "--frobnicate");
  ExpectUsageError(Sandfall("run " + Quote(Scene("hourglass")) + " --steps 1 --bogus"), "--bogus");
  ExpectUsageError(Sandfall("dance"), "dance");
}

TEST(CliErrors, MissingSteps) {
  TempDir dir;
  std::string out = dir / "out.png";
  Result r = Sandfall("run " + Quote(Scene("hourglass")) + " --out " + Quote(out));
  ExpectUsageError(r, "--steps");
  EXPECT_FALSE(Exists(out));
}

TEST(CliErrors, MissingScene) {
  ExpectUsageError(Sandfall("run --steps 3"), "SCENE");
}

TEST(CliErrors, BadNumbers) {
  std::string scene = Quote(Scene("hourglass"));
  ExpectUsageError(Sandfall("run " + scene + " --steps -1"), "--steps");
  ExpectUsageError(Sandfall("run " + scene + " --steps lots"), "--steps");
  ExpectUsageError(Sandfall("run " + scene + " --steps 1 --threads 1000"), "--threads");
  ExpectUsageError(Sandfall("run " + scene + " --steps 1 --seed banana"), "--seed");
}

TEST(CliErrors, OutIntoAMissingFolder) {
  TempDir dir;
  std::string out = dir / "no/such/out.png";
  Result r = Sandfall("run " + Quote(Scene("hourglass")) + " --steps 3 --out " + Quote(out));
  ExpectUsageError(r, out);
  Result s = Sandfall("run " + Quote(Scene("hourglass")) + " --steps 3 --out-scene " + Quote(out) +
                      " --stats");
  ExpectUsageError(s, out);
  EXPECT_TRUE(dir.Files().empty());
}

TEST(CliErrors, OutOneGoodOneBadWritesNeither) {
  TempDir dir;
  std::string good = dir / "good.png", bad = dir / "missing/bad.png";
  Result r = Sandfall("run " + Quote(Scene("hourglass")) + " --steps 3 --out " + Quote(good) +
                      " --out-scene " + Quote(bad));
  ExpectUsageError(r, bad);
  EXPECT_FALSE(Exists(good));
  EXPECT_TRUE(dir.Files().empty());
}

TEST(CliErrors, OutIsAFolderName) {
  TempDir dir;
  Result r =
      Sandfall("run " + Quote(Scene("hourglass")) + " --steps 1 --out " + Quote(dir.path() + "/"));
  ExpectUsageError(r, dir.path() + "/");
  EXPECT_TRUE(dir.Files().empty());
}

TEST(CliErrors, AnEmptyOutputNameIsAnError) {
  ExpectUsageError(Sandfall("run " + Quote(Scene("hourglass")) + " --steps 1 --out ''"), "--out");
  ExpectUsageError(Sandfall("run " + Quote(Scene("hourglass")) + " --steps 1 --out-scene ''"),
                   "--out-scene");
}

TEST(CliErrors, OutIsAnExistingFolder) {
  TempDir dir;
  std::string sub = dir / "taken";
  ASSERT_EQ(::mkdir(sub.c_str(), 0755), 0);
  Result r = Sandfall("run " + Quote(Scene("hourglass")) + " --steps 1 --out " + Quote(sub));
  ExpectUsageError(r, sub);
  struct stat st {};
  EXPECT_EQ(::stat(sub.c_str(), &st), 0);
  EXPECT_TRUE(S_ISDIR(st.st_mode)) << "the folder is left alone";
  EXPECT_EQ(dir.Files(), std::set<std::string>{"taken"});
  ::rmdir(sub.c_str());
}

TEST(CliErrors, AFailedRunKeepsTheOldOutputFile) {
  TempDir dir;
  std::string out = dir.Write("keep.png", "old contents");
  Result r = Sandfall("run " + Quote(dir / "missing.png") + " --steps 1 --out " + Quote(out));
  ExpectUsageError(r, dir / "missing.png");
  EXPECT_EQ(ReadText(out), "old contents");
  EXPECT_EQ(dir.Files(), std::set<std::string>{"keep.png"});
}

}  // namespace
}  // namespace sandfall

namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST(CliClips, GifWritesAFrameEveryKSteps) {
  const std::string gif = "/tmp/sandfall_cli_clip.gif";
  std::remove(gif.c_str());
  const std::string cmd = std::string(SANDFALL_BINARY) + " run " + SANDFALL_SOURCE_DIR +
                          "/scenes/campfire.png --steps 40 --gif " + gif + " --every 10";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string bytes = Slurp(gif);
  ASSERT_GT(bytes.size(), 100u);
  EXPECT_EQ(bytes.substr(0, 6), "GIF89a");
  EXPECT_EQ(static_cast<unsigned char>(bytes[6]) | (static_cast<unsigned char>(bytes[7]) << 8),
            320);
  // 5 frames: at steps 0, 10, 20, 30 and 40, each opened by a graphics control extension.
  size_t frames = 0;
  for (size_t i = 0; (i = bytes.find("\x21\xf9\x04", i)) != std::string::npos; ++i) ++frames;
  EXPECT_EQ(frames, 5u);
  std::remove(gif.c_str());
}

TEST(CliClips, ReplayRunsToItsEndAndNamesBadLines) {
  const std::string replay = "/tmp/sandfall_cli_test.replay";
  {
    std::ofstream out(replay);
    out << "sandfall-replay 1\nsize 80 60\nseed 2\n0 begin\n0 line sand 10 5 70 5 3 round 1 any\n"
           "end 120\n";
  }
  const std::string run = std::string(SANDFALL_BINARY) + " run --replay " + replay + " --stats";
  FILE* p = popen(run.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[4096] = {};
  const size_t n = fread(buf, 1, sizeof buf - 1, p);
  ASSERT_EQ(pclose(p), 0);
  const std::string out(buf, n);
  EXPECT_NE(out.find("\"steps\":120"), std::string::npos) << out;
  EXPECT_NE(out.find("\"seed\":2"), std::string::npos) << out;
  {
    std::ofstream bad(replay);
    bad << "sandfall-replay 1\n3 line gold 1 1 2 2 3 round 1 any\nend 9\n";
  }
  const std::string err = "/tmp/sandfall_cli_test.err";
  const int code = std::system((run + " 2>" + err + " >/dev/null").c_str());
  EXPECT_EQ(WEXITSTATUS(code), 2);
  EXPECT_NE(Slurp(err).find(replay + ":2: unknown material \"gold\""), std::string::npos)
      << Slurp(err);
  std::remove(replay.c_str());
  std::remove(err.c_str());
}

TEST(CliClips, AReplayBegunFromASaveEndsAtItsStepAndBlowsAndSparksAsRecorded) {
  // The window records a world opened from a save by naming the save; the save has already
  // taken 30 steps, so the replay's end (step 90) is 60 steps on, as in the window.
  const std::string dir = "/tmp/sandfall_cli_save_replay";
  std::filesystem::create_directories(dir);
  const std::string save = dir + "/start.sand", replay = dir + "/r.replay";
  const std::string bin = std::string(SANDFALL_BINARY);
  ASSERT_EQ(std::system((bin + " run " + SANDFALL_SOURCE_DIR +
                         "/scenes/electric.png --steps 30 --save " + save + " >/dev/null")
                            .c_str()),
            0);
  {
    std::ofstream out(replay);
    out << "sandfall-replay 1\nscene start.sand\nseed 1\n40 begin\n"
           "40 blow 20 20 60 20 1.5 -0.25 12\n50 begin\n50 spark 10 10 30 10 3 square\nend 90\n";
  }
  auto stats = [](const std::string& cmd) {
    FILE* p = popen(cmd.c_str(), "r");
    char buf[8192] = {};
    const size_t n = p ? fread(buf, 1, sizeof buf - 1, p) : 0;
    if (p) pclose(p);
    return std::string(buf, n);
  };
  const std::string once = stats(bin + " run --replay " + replay + " --stats");
  EXPECT_NE(once.find("\"steps\":90,"), std::string::npos) << once;
  EXPECT_EQ(stats(bin + " run --replay " + replay + " --stats --threads 3"), once)
      << "the same world on any thread count";
  std::filesystem::remove_all(dir);
}

TEST(CliPlay, WithoutADisplayItSaysSoInOneLine) {
  const std::string err = "/tmp/sandfall_cli_nodisplay.err";
  const std::string cmd = "env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER " +
                          std::string(SANDFALL_BINARY) + " >/dev/null 2>" + err;
  const int code = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(code), 1);
  const std::string text = Slurp(err);
  EXPECT_EQ(text.rfind("sandfall: no display", 0), 0u) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  std::remove(err.c_str());
}
