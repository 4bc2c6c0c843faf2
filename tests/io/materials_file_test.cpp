// The materials file: the built-in table, and the one-line errors a bad file gives, each naming
// the file, the line and the key.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "sandfall/io.h"

namespace sandfall::io {
namespace {

// Two materials, one key a line; line numbers below refer to this layout:
//   1 [[material]]        6 [[material]]
//   2 name = "empty"      7 name = "sand"
//   3 color = "#000000"   8 color = "#e6c878"
//   4 kind = "empty"      9 kind = "powder"
//   5                    10 density = 1600
// Lines appended by a test start at line 11, inside the sand entry.
const char kBase[] =
    "[[material]]\n"
    "name = \"empty\"\n"
    "color = \"#000000\"\n"
    "kind = \"empty\"\n"
    "\n"
    "[[material]]\n"
    "name = \"sand\"\n"
    "color = \"#e6c878\"\n"
    "kind = \"powder\"\n"
    "density = 1600\n";

/// The message of the io::Error that parsing `text` as "bad.toml" throws, or "" if none.
std::string ErrorOf(const std::string& text) {
  try {
    ParseMaterials(text, "bad.toml");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind, Error::Kind::kInput) << e.what();
    std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << "one line: " << m;
    return m;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an io::Error: " << e.what();
    return "";
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

/// Checks that the message starts "bad.toml:LINE: " and mentions each of `parts`.
void ExpectError(const std::string& text, int line, const std::vector<std::string>& parts) {
  std::string m = ErrorOf(text);
  std::string prefix = "bad.toml:" + std::to_string(line) + ": ";
  EXPECT_EQ(m.rfind(prefix, 0), 0u) << "expected " << prefix << " in: " << m;
  for (const std::string& p : parts) EXPECT_NE(m.find(p), std::string::npos) << p << " in: " << m;
}

class TempDir {
 public:
  TempDir() {
    char templ[] = "/tmp/sandfall_materials_XXXXXX";
    const char* d = ::mkdtemp(templ);
    EXPECT_NE(d, nullptr);
    path_ = d ? d : "/tmp";
  }
  ~TempDir() {
    for (const std::string& f : files_) std::remove(f.c_str());
    ::rmdir(path_.c_str());
  }
  std::string Write(const std::string& name, const std::string& text) {
    std::string p = path_ + "/" + name;
    std::ofstream(p, std::ios::binary) << text;
    files_.push_back(p);
    return p;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<std::string> files_;
};

TEST(DefaultMaterials, HasTheGamesMaterialsWithUniqueColours) {
  auto table = DefaultMaterials();
  ASSERT_NE(table, nullptr);
  for (const char* name : {"empty", "wall", "sand", "water", "oil", "cement", "concrete", "fire",
                           "smoke", "steam", "wood", "stone"})
    EXPECT_GE(table->Find(name), 0) << "missing " << name;
  EXPECT_EQ(table->Def(0).name, "empty");
  EXPECT_EQ(table->Def(0).kind, Kind::kEmpty);
  EXPECT_EQ(table->Def(0).color, 0u);
  std::set<uint32_t> colors;
  std::set<std::string> names;
  for (const MaterialDef& m : table->Defs()) {
    EXPECT_TRUE(colors.insert(m.color).second) << m.name << " shares colour " << ColorHex(m.color);
    EXPECT_TRUE(names.insert(m.name).second) << m.name;
    EXPECT_EQ(table->FindColor(m.color), table->Find(m.name)) << m.name;
  }
}

TEST(DefaultMaterials, KindsAndProductsAreWhatThePlayerExpects) {
  auto table = DefaultMaterials();
  auto kind = [&](const char* name) { return table->Def(table->Find(name)).kind; };
  EXPECT_EQ(kind("wall"), Kind::kStatic);
  EXPECT_EQ(kind("sand"), Kind::kPowder);
  EXPECT_EQ(kind("water"), Kind::kLiquid);
  EXPECT_EQ(kind("oil"), Kind::kLiquid);
  EXPECT_EQ(kind("smoke"), Kind::kGas);
  EXPECT_EQ(kind("fire"), Kind::kFire);
  const MaterialDef& oil = table->Def(table->Find("oil"));
  const MaterialDef& water = table->Def(table->Find("water"));
  EXPECT_LT(oil.density, water.density) << "oil floats";
  EXPECT_EQ(table->Def(table->Find("cement")).cures_into, "concrete");
}

TEST(DefaultMaterials, IsTheShippedFileAndCompiledOnce) {
  EXPECT_EQ(DefaultMaterials().get(), DefaultMaterials().get());
  auto shipped = LoadMaterials(std::string(SANDFALL_SOURCE_DIR) + "/data/materials.toml");
  auto built_in = DefaultMaterials();
  ASSERT_EQ(shipped->Size(), built_in->Size());
  for (int i = 0; i < shipped->Size(); ++i) {
    EXPECT_EQ(shipped->Def(i).name, built_in->Def(i).name);
    EXPECT_EQ(shipped->Def(i).color, built_in->Def(i).color);
  }
  EXPECT_EQ(shipped->Reactions().size(), built_in->Reactions().size());
  EXPECT_NE(DefaultMaterialsText().find("[[material]]"), std::string_view::npos);
}

TEST(ColorHex, IsLowerCaseSixDigits) {
  EXPECT_EQ(ColorHex(0), "#000000");
  EXPECT_EQ(ColorHex(0xE6C878), "#e6c878");
  EXPECT_EQ(ColorHex(0x0A0B0C), "#0a0b0c");
}

TEST(KindName, SpellsKindsAsTheFileDoes) {
  EXPECT_EQ(KindName(Kind::kEmpty), "empty");
  EXPECT_EQ(KindName(Kind::kStatic), "static");
  EXPECT_EQ(KindName(Kind::kPowder), "powder");
  EXPECT_EQ(KindName(Kind::kLiquid), "liquid");
  EXPECT_EQ(KindName(Kind::kGas), "gas");
  EXPECT_EQ(KindName(Kind::kFire), "fire");
}

TEST(MaterialsFile, ACustomFileWithThreeMaterialsLoads) {
  TempDir dir;
  std::string path = dir.Write("custom.toml", std::string(kBase) +
                                                  "friction = 0.4\n"
                                                  "\n"
                                                  "[[material]]\n"
                                                  "name = \"goo\"\n"
                                                  "description = \"Green goo.\"\n"
                                                  "color = \"#00FF00\"\n"
                                                  "kind = \"liquid\"\n"
                                                  "density = 1200\n"
                                                  "dispersion = 3\n"
                                                  "viscosity = 0.5\n"
                                                  "\n"
                                                  "[[reaction]]\n"
                                                  "a = \"goo\"\n"
                                                  "b = \"sand\"\n"
                                                  "b_into = \"goo\"\n"
                                                  "chance = 0.1\n");
  auto table = LoadMaterials(path);
  ASSERT_EQ(table->Size(), 3);
  EXPECT_EQ(table->Def(1).name, "sand");
  EXPECT_EQ(table->Def(1).kind, Kind::kPowder);
  EXPECT_FLOAT_EQ(table->Def(1).density, 1600.0f);
  EXPECT_FLOAT_EQ(table->Def(1).friction, 0.4f);
  const MaterialDef& goo = table->Def(2);
  EXPECT_EQ(goo.name, "goo");
  EXPECT_EQ(goo.description, "Green goo.");
  EXPECT_EQ(goo.color, 0x00FF00u) << "upper-case hex digits are read too";
  EXPECT_EQ(goo.kind, Kind::kLiquid);
  EXPECT_EQ(goo.dispersion, 3);
  EXPECT_FLOAT_EQ(goo.viscosity, 0.5f);
  ASSERT_EQ(table->Reactions().size(), 1u);
  EXPECT_EQ(table->Reactions()[0].a, "goo");
  EXPECT_EQ(table->Reactions()[0].b_into, "goo");
  EXPECT_FLOAT_EQ(table->Reactions()[0].chance, 0.1f);
}

TEST(MaterialsFile, RangesTakeOneNumberOrAPair) {
  auto table = ParseMaterials(std::string(kBase) +
                                  "\n[[material]]\nname = \"flame\"\ncolor = \"#ff0000\"\n"
                                  "kind = \"fire\"\nlife = [5, 9]\n"
                                  "\n[[material]]\nname = \"log\"\ncolor = \"#884400\"\n"
                                  "kind = \"static\"\nflammability = 0.1\nburn_time = 50\n",
                              "ok.toml");
  const MaterialDef& flame = table->Def(table->Find("flame"));
  EXPECT_EQ(flame.life_min, 5);
  EXPECT_EQ(flame.life_max, 9);
  const MaterialDef& log = table->Def(table->Find("log"));
  EXPECT_EQ(log.burn_time_min, 50);
  EXPECT_EQ(log.burn_time_max, 50);
}

TEST(MaterialsFile, AMissingFileIsAnErrorNamingIt) {
  TempDir dir;
  std::string path = dir.path() + "/nope.toml";
  try {
    LoadMaterials(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
  }
}

TEST(MaterialsFile, ErrorsFromAFileNameItsPath) {
  TempDir dir;
  std::string path = dir.Write("broken.toml", std::string(kBase) + "density = 5\n");
  try {
    LoadMaterials(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":", 0), 0u) << e.what();
  }
}

TEST(MaterialsFile, SyntaxErrorNamesTheLine) {
  std::string text = kBase;
  text += "shade = 0.2\nfriction = = 1\n";  // line 12
  std::string m = ErrorOf(text);
  EXPECT_EQ(m.rfind("bad.toml:12: ", 0), 0u) << m;
}

TEST(MaterialsFile, UnterminatedStringNamesTheLine) {
  ExpectError(std::string(kBase) + "description = \"no end\n", 11, {});
}

TEST(MaterialsFile, NonAsciiIsFineInStringsAndComments) {
  std::string text =
      "# caf\xc3\xa9\n" + std::string(kBase) +
      "description = \"caf\xc3\xa9 \\\" \xe2\x80\x83 \xf0\x9f\x94\xa5\"\n# \xc3\xa9\n";
  text += "[[material]]\nname = 'glass'\ncolor = \"#ffffff\"\nkind = \"static\"\n";
  text += "description = \"\"\"caf\xc3\xa9\n\xc3\xa9\"\"\"\n";
  auto table = ParseMaterials(text, "ok.toml");
  EXPECT_EQ(table->Def(table->Find("sand")).description,
            "caf\xc3\xa9 \" \xe2\x80\x83 \xf0\x9f\x94\xa5");
  EXPECT_EQ(table->Def(table->Find("glass")).description, "caf\xc3\xa9\n\xc3\xa9");
}

TEST(MaterialsFile, NonAsciiOutsideAStringNamesTheLine) {
  // Once crashes found by fuzz/fuzz_materials: toml++ 3.3 reached __builtin_unreachable().
  ExpectError("[[ma\xd1\xb9terial]]\nname = 1\n", 1, {"beyond ASCII"});
  ExpectError(std::string(kBase) + "shade = 0.2 \xe3\x80\x80\n", 11, {"beyond ASCII"});
  ExpectError(std::string(kBase) + "description = \"\"\"a\n\"\"\" \xc3\xa9\n", 12,
              {"beyond ASCII"});
  ExpectError(std::string(kBase) + "description = 'caf\xc3\xa9'\n", 11, {"literal string"});
  ExpectError(std::string(kBase) + "description = \"caf\xc3\"\n", 11, {"invalid UTF-8"});
  // A malformed value that toml++ reads on past its quotes: an error, not a crash.
  ExpectError(std::string(kBase) + "shade = 15T\"\"\"\xc9\xaf\"\"\"\n", 11, {});
}

TEST(MaterialsFile, UnknownKeyNamesTheKeyAndEntry) {
  ExpectError(std::string(kBase) + "colour = \"#ffffff\"\n", 11,
              {"colour", "unknown key", "material \"sand\""});
}

TEST(MaterialsFile, UnknownTopLevelKey) {
  ExpectError("title = \"x\"\n" + std::string(kBase), 1, {"title", "unknown key"});
}

TEST(MaterialsFile, WrongTypeNamesTheKey) {
  // The file's own density line is replaced with a string.
  std::string text = kBase;
  text.replace(text.find("density = 1600"), 14, "density = \"heavy\"");
  ExpectError(text, 10, {"density", "must be a number", "material \"sand\""});
}

TEST(MaterialsFile, FractionalWholeNumberNamesTheKey) {
  ExpectError(std::string(kBase) + "\ndispersion = 1.5\n", 12, {"dispersion", "whole number"});
}

TEST(MaterialsFile, BadRangeNamesTheKey) {
  ExpectError(std::string(kBase) + "burn_time = [9, 3]\n", 11, {"burn_time", "min"});
}

TEST(MaterialsFile, OutOfRangeValueNamesTheKey) {
  ExpectError(std::string(kBase) + "viscosity = 2\n", 11, {"viscosity", "between 0 and 1", "sand"});
}

TEST(MaterialsFile, NegativeDensityNamesTheKey) {
  std::string text = kBase;
  text.replace(text.find("density = 1600"), 14, "density = -3");
  ExpectError(text, 10, {"density"});
}

TEST(MaterialsFile, DuplicateNameNamesTheSecondEntry) {
  ExpectError(std::string(kBase) +
                  "\n"                     // 11
                  "[[material]]\n"         // 12
                  "color = \"#112233\"\n"  // 13
                  "name = \"sand\"\n"      // 14
                  "kind = \"powder\"\n",   // 15
              14, {"name", "duplicate", "sand"});
}

TEST(MaterialsFile, DuplicateColourNamesTheSecondEntry) {
  ExpectError(std::string(kBase) +
                  "\n"                      // 11
                  "[[material]]\n"          // 12
                  "name = \"stone\"\n"      // 13
                  "kind = \"powder\"\n"     // 14
                  "color = \"#E6C878\"\n",  // 15
              15, {"color", "#e6c878", "sand"});
}

TEST(MaterialsFile, BlackIsReservedForEmpty) {
  std::string text = kBase;
  text.replace(text.find("#e6c878"), 7, "#000000");
  ExpectError(text, 8, {"color", "black"});
}

TEST(MaterialsFile, UnknownProductNamesTheKeyAndTheProduct) {
  ExpectError(std::string(kBase) + "burns_into = \"nothing\"\n", 11,
              {"burns_into", "unknown material \"nothing\""});
  EXPECT_EQ(
      ErrorOf(std::string(kBase) + "burns_into = \"nothing\"\n").find("burns_into: burns_into"),
      std::string::npos)
      << "the key is named once";
}

TEST(MaterialsFile, UnknownReactionMaterialNamesTheKey) {
  ExpectError(std::string(kBase) +
                  "\n"               // 11
                  "[[reaction]]\n"   // 12
                  "a = \"sand\"\n"   // 13
                  "b = \"lava\"\n"   // 14
                  "chance = 0.5\n",  // 15
              14, {"b", "unknown material \"lava\""});
}

TEST(MaterialsFile, UnknownReactionProductNamesTheKey) {
  ExpectError(std::string(kBase) +
                  "\n"                     // 11
                  "[[reaction]]\n"         // 12
                  "a = \"sand\"\n"         // 13
                  "b = \"sand\"\n"         // 14
                  "a_into = \"glass\"\n",  // 15
              15, {"a_into", "unknown material \"glass\""});
}

TEST(MaterialsFile, ReactionMissingAMaterial) {
  ExpectError(std::string(kBase) + "\n[[reaction]]\nb = \"sand\"\n", 12, {"missing key a"});
}

TEST(MaterialsFile, ReactionChanceOutOfRange) {
  ExpectError(std::string(kBase) + "\n[[reaction]]\na = \"sand\"\nb = \"sand\"\nchance = 1.5\n", 15,
              {"chance", "between 0 and 1"});
}

TEST(MaterialsFile, ReactionShareOfBOutOfRange) {
  ExpectError(
      std::string(kBase) + "\n[[reaction]]\na = \"sand\"\nb = \"sand\"\nb_into_chance = -0.5\n", 15,
      {"b_into_chance", "between 0 and 1"});
}

TEST(MaterialsFile, AtRestNeedsAPowder) {
  std::string text = std::string(kBase) +
                     "\n"                     // 11
                     "[[material]]\n"         // 12
                     "name = \"water\"\n"     // 13
                     "color = \"#3070e0\"\n"  // 14
                     "kind = \"liquid\"\n"    // 15
                     "\n"                     // 16
                     "[[reaction]]\n"         // 17
                     "a = \"water\"\n"        // 18
                     "b = \"sand\"\n"         // 19
                     "at_rest = true\n";      // 20
  ExpectError(text, 20, {"at_rest", "needs a powder"});
  std::string good = text;
  const std::string pair = "a = \"water\"\nb = \"sand\"";
  good.replace(good.find(pair), pair.size(), "a = \"sand\"\nb = \"water\"");
  const auto table = ParseMaterials(good, "good.toml");
  ASSERT_EQ(table->Reactions().size(), 1u);
  EXPECT_TRUE(table->Reactions()[0].at_rest);
}

TEST(MaterialsFile, BadColourStringNamesTheKeyAndValue) {
  std::string text = kBase;
  text.replace(text.find("\"#e6c878\""), 9, "\"yellow\"");
  ExpectError(text, 8, {"color", "#rrggbb", "yellow"});
  std::string short_hex = kBase;
  short_hex.replace(short_hex.find("\"#e6c878\""), 9, "\"#e6c87\"");
  ExpectError(short_hex, 8, {"color", "#e6c87"});
  std::string bad_digit = kBase;
  bad_digit.replace(bad_digit.find("\"#e6c878\""), 9, "\"#e6c87g\"");
  ExpectError(bad_digit, 8, {"color", "#e6c87g"});
}

TEST(MaterialsFile, MissingColourNamesTheEntry) {
  std::string text = kBase;
  text.replace(text.find("color = \"#e6c878\"\n"), 18, "");
  ExpectError(text, 6, {"missing key color"});
}

TEST(MaterialsFile, MissingNameNamesTheEntry) {
  std::string text = kBase;
  text.replace(text.find("name = \"sand\"\n"), 14, "");
  ExpectError(text, 6, {"name", "material 2"});
}

TEST(MaterialsFile, FirstMaterialMustBeEmpty) {
  std::string text =
      "[[material]]\n"         // 1
      "name = \"sand\"\n"      // 2
      "color = \"#e6c878\"\n"  // 3
      "kind = \"powder\"\n";   // 4
  ExpectError(text, 2, {"name", "empty"});
}

TEST(MaterialsFile, BadKindNamesTheKindsThereAre) {
  std::string text = kBase;
  text.replace(text.find("\"powder\""), 8, "\"plasma\"");
  ExpectError(text, 9, {"kind", "plasma", "powder"});
}

TEST(MaterialsFile, OnlyTheFirstMaterialIsEmpty) {
  std::string text = kBase;
  text.replace(text.find("\"powder\""), 8, "\"empty\"");
  ExpectError(text, 9, {"kind", "empty"});
}

TEST(MaterialsFile, BadMaterialName) {
  std::string text = kBase;
  text.replace(text.find("\"sand\""), 6, "\"Sand Dune\"");
  ExpectError(text, 7, {"name", "Sand Dune"});
}

TEST(MaterialsFile, MaterialMustBeATableArray) {
  ExpectError("material = 3\n", 1, {"material", "[[material]]"});
}

TEST(MaterialsFile, EmptyFileHasNoMaterials) {
  std::string m = ErrorOf("");
  EXPECT_EQ(m.rfind("bad.toml: ", 0), 0u) << m;
  EXPECT_NE(m.find("[[material]]"), std::string::npos) << m;
}

}  // namespace
}  // namespace sandfall::io

namespace sandfall::io {

// toml++ 3.3 recurses once per part of a dotted key, without limit: 40,000 parts overflowed
// the stack (exit 139, nothing said). Nesting is counted before toml++ sees the file.
TEST(MaterialsFile, NestingPastThirtyTwoIsRefusedBeforeTomlSeesIt) {
  auto repeat = [](const std::string& s, int n) {
    std::string out;
    for (int i = 0; i < n; ++i) out += s;
    return out;
  };
  const std::string deep = "nest more than 32 deep";
  ExpectError(repeat("a.", 40000) + "a = 1\n", 1, {deep});
  ExpectError(std::string(kBase) + "[[" + repeat("a.", 50000) + "a]]\n", 11, {deep});
  ExpectError(std::string(kBase) + repeat("'a' . ", 40) + "b = 1\n", 11, {deep});
  ExpectError(std::string(kBase) + "x = " + repeat("[", 40) + repeat("]", 40) + "\n", 11, {deep});
  ExpectError(std::string(kBase) + "x = " + repeat("{a=", 40) + "1" + repeat("}", 40) + "\n", 11,
              {deep});
  // Tables open around a key count with its dots.
  ExpectError(std::string(kBase) + "x = " + repeat("{a=", 20) + repeat("b.", 13) + "c = 1" +
                  repeat("}", 20) + "\n",
              11, {deep});
  // Up to the limit it is toml++'s file to read, and the key is not one of ours.
  ExpectError(std::string(kBase) + repeat("a.", 31) + "a = 1\n", 11, {"unknown key"});
  // Numbers with a point, dates and arrays of them are no keys.
  ExpectError(std::string(kBase) + "shade = [1.5, 2.5e3, -0.5]\n", 11, {"shade"});
}

}  // namespace sandfall::io

namespace sandfall::io {

// A name that holds ESC or NUL would reach a terminal, or cut short the engine's message.
TEST(MaterialsFile, AStringWithAControlCharacterIsRefusedAndShownWhole) {
  ExpectError(std::string(kBase) + "description = \"red\\u001b[31m\\rX\\u0000tail\"\n", 11,
              {"description: \"red\\x1b[31m\\rX\\0tail\" holds a control character"});
  const std::string e = ErrorOf(std::string(kBase) + "burns_into = \"a\\u0007b\"\n");
  EXPECT_EQ(e.find('\x07'), std::string::npos) << e;
  EXPECT_NE(e.find("a\\x07b"), std::string::npos) << e;
}

// [SECTION] Numbers that were misread or let through

TEST(MaterialsFile, AWholeNumberADoubleCannotHoldIsRefusedWithTheKeysRange) {
  // It read as 0: glass breaking above 0 broke whenever any air moved, and --json showed 0.
  ExpectError(std::string(kBase) + "shade = 9007199254740993\n", 11,
              {"sand", "shade must be between 0 and 1"});
  ExpectError(std::string(kBase) + "heat_capacity = 9007199254740993\n", 11,
              {"heat_capacity must be less than 1e9 either way"});
  const auto table = ParseMaterials(std::string(kBase) + "terminal_speed = 3\n", "ok.toml");
  EXPECT_EQ(table->Def(1).terminal_speed, 3.0f) << "a whole number as it is";
}

TEST(MaterialsFile, BreaksAboveHasARange) {
  // 0 or below broke the material whenever any air moved at all.
  const std::string pane = std::string(kBase) +
                           "\n[[material]]\nname = \"pane\"\ncolor = \"#a0c0e0\"\n"
                           "kind = \"static\"\n";  // lines 11-15
  for (const char* v : {"0", "-5", "0.5", "300", "9007199254740993"})
    ExpectError(pane + "breaks_above = " + v + "\n", 16,
                {"pane", "breaks_above must be between 1 and 256 air units"});
  const auto table = ParseMaterials(pane + "breaks_above = 6\n", "ok.toml");
  EXPECT_EQ(table->Def(2).breaks_above, 6.0f);
  EXPECT_EQ(table->Def(1).breaks_above, kNoPressure) << "left out, never";
}

TEST(MaterialsFile, ANumberPastItsRangeSaysTheRangeNotThatItIsInfinite) {
  ExpectError(std::string(kBase) + "shade = 2000000000\n", 11, {"shade must be between 0 and 1"});
  ExpectError(std::string(kBase) + "shade = inf\n", 11,
              {"shade: must be a finite number, between 0 and 1"});
  ExpectError(std::string(kBase) + "terminal_speed = -1e12\n", 11,
              {"terminal_speed must be between 0 and 15.75 cells per step"});
}

TEST(MaterialsFile, ATemperatureOfNeverIsRefusedRatherThanReadAsNever) {
  // 1e9 is what the engine means by "never": written in the file, it was taken as that.
  const std::string wood = std::string(kBase) + "flammability = 0.5\nburn_time = 10\n";
  ExpectError(wood + "ignites_at = 1e9\n", 13,
              {"ignites_at must be between -273 and 9999 degrees C"});
  ExpectError(wood + "ignites_at = 5e9\n", 13, {"ignites_at must be between -273 and 9999"});
  ExpectError(std::string(kBase) + "cold_at = -1e9\ncold_into = \"sand\"\n", 11,
              {"cold_at must be between -273 and 9999 degrees C"});
}

}  // namespace sandfall::io
