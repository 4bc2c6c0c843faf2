// Fuzz target: a replay, parsed and played into a small world (its size capped for speed).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "sandfall/io.h"
#include "sandfall/replay.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto table = sandfall::io::DefaultMaterials();
  try {
    sandfall::io::Replay r = sandfall::io::ParseReplay(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.replay", *table);
    r.scene.clear();
    r.width = std::min(r.width, 64), r.height = std::min(r.height, 64);
    r.end = std::min<uint64_t>(r.end, 50);
    sandfall::WorldDef def = sandfall::DefaultWorldDef();
    def.materials = table;
    sandfall::World world = sandfall::io::ReplayWorld(r, "", def);
    sandfall::io::History history(20, 4u << 20);
    sandfall::io::ReplayPlayer player(r);
    player.PlayToEnd(world, history);
  } catch (const sandfall::io::Error&) {
  }
  return 0;
}
