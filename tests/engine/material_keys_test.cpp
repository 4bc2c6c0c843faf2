// The list of material keys: the docs show it as it is, and the engine checks its bounds.
#include "sandfall/material_keys.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

namespace sandfall::test {
namespace {

/// The lines of docs/materials.md from the [[material]] key table's header to its last row.
std::string DocsKeyTable() {
  std::ifstream in(std::string(SANDFALL_SOURCE_DIR) + "/docs/materials.md");
  std::string line, table;
  bool inside = false;
  while (std::getline(in, line)) {
    if (!inside && line == "## `[[material]]`") inside = true;
    if (!inside) continue;
    if (line.starts_with("|")) {
      table += line + "\n";
    } else if (!table.empty()) {
      break;
    }
  }
  return table;
}

std::vector<MaterialDef> OneMaterial(MaterialDef m) {
  MaterialDef empty;
  empty.name = "empty", empty.kind = Kind::kEmpty, empty.color = 0;
  return {empty, std::move(m)};
}

}  // namespace

TEST(MaterialKeys, TheDocsKeyTableIsTheList) {
  // `sandfall materials --keys` prints the table to paste into docs/materials.md.
  EXPECT_EQ(DocsKeyTable(), MaterialKeysMarkdown());
}

TEST(MaterialKeys, EveryKeyIsNamedOnceAndReachesOneField) {
  std::set<std::string_view> names;
  for (const MaterialKey& k : MaterialKeys()) {
    EXPECT_TRUE(names.insert(k.name).second) << k.name;
    const int fields = (k.text != nullptr) + (k.color != nullptr) + (k.kind != nullptr) +
                       (k.number != nullptr) + (k.whole != nullptr) + (k.flag != nullptr);
    EXPECT_EQ(fields, 1) << k.name;
    EXPECT_EQ(k.whole_max != nullptr, k.type == KeyType::kRange) << k.name;
  }
  EXPECT_EQ(MaterialKeys().front().name, "name");
}

TEST(MaterialKeys, AValueOutsideAKeysBoundsIsRefusedNamingThem) {
  for (const MaterialKey& k : MaterialKeys()) {
    if (!k.bounded) continue;
    MaterialDef m;
    m.name = "goo", m.kind = Kind::kLiquid, m.color = 0x00ff00;
    if (k.number)
      m.*k.number = static_cast<float>(k.hi + 1);
    else
      m.*k.whole = static_cast<int>(k.hi + 1);
    try {
      MaterialTable table(OneMaterial(m), {});
      ADD_FAILURE() << k.name << " above its bound was accepted";
    } catch (const MaterialError& e) {
      EXPECT_EQ(e.key, k.name);
      EXPECT_NE(std::string(e.what()).find(std::string(k.name) + " must be between"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(MaterialKeys, AnUnknownBehaviourIsRefusedNamingTheKnownOnes) {
  MaterialDef m;
  m.name = "goo", m.kind = Kind::kStatic, m.color = 0x00ff00, m.behavior = "teleport";
  try {
    MaterialTable table(OneMaterial(m), {});
    ADD_FAILURE() << "accepted";
  } catch (const MaterialError& e) {
    EXPECT_EQ(e.key, "behavior");
    EXPECT_NE(std::string(e.what()).find("unknown behavior \"teleport\" (source, drain, explode, "
                                         "fan, battery or spark)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace sandfall::test
