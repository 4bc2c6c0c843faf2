// Fuzz target: a materials file, parsed and compiled, and a small world stepped with it.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "sandfall/io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    auto table = sandfall::io::ParseMaterials(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.toml");
    sandfall::WorldDef def = sandfall::DefaultWorldDef();
    def.width = 24, def.height = 24;
    def.materials = table;
    sandfall::World world(def);
    for (int i = 0; i < 24 * 24; ++i) world.Set(i % 24, i / 24, i % table->Size());
    world.Step(8);
  } catch (const sandfall::io::Error&) {
  }
  return 0;
}
