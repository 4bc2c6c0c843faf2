// What the C API's tests share: handles freed however a test ends, and a few readers.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "sandfall/sandfall.h"

namespace capi_test {

// Handles freed at the end of a test, whatever it asserts.
struct Materials {
  sf_materials* p = sf_materials_default();
  ~Materials() { sf_materials_free(p); }
};
struct World {
  sf_world* p = nullptr;
  World() = default;
  explicit World(sf_world* w) : p(w) {}
  World(World&& o) noexcept : p(o.p) { o.p = nullptr; }
  ~World() { sf_world_free(p); }
};

// The defaults of a world, for the calls whose world takes nothing else from them.
inline const sf_world_def kDefaults = sf_default_world_def();

// A world definition of this size and seed, the rest as sf_default_world_def gives it.
inline sf_world_def Def(int w, int h, uint64_t seed = 1) {
  sf_world_def def = sf_default_world_def();
  def.width = w, def.height = h, def.seed = seed;
  return def;
}

// The defaults with this seed: for the worlds whose size comes from elsewhere (a scene, a save).
inline sf_world_def Seeded(uint64_t seed) {
  sf_world_def def = sf_default_world_def();
  def.seed = seed;
  return def;
}

inline World Empty(const sf_materials* m, const sf_world_def& def) {
  World out;
  EXPECT_EQ(sf_world_create(m, &def, &out.p), SF_OK) << sf_last_error();
  return out;
}

inline World Empty(const sf_materials* m, int w, int h, uint64_t seed = 1) {
  return Empty(m, Def(w, h, seed));
}

inline sf_brush Round(int radius, float density = 1.0f) {
  return {radius, 0, density, -1, 0};
}

inline std::vector<uint8_t> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::string Source(const std::string& path) {
  return std::string(SANDFALL_SOURCE_DIR) + "/" + path;
}

// Cells of `id` in a row.
inline int InRow(const sf_world* w, int y, int id) {
  int n = 0;
  for (int x = 0; x < sf_world_width(w); ++x) n += sf_world_material_at(w, x, y) == id;
  return n;
}

}  // namespace capi_test
