// Fuzz target: a scene PNG, decoded and turned into a world.
#include <cstddef>
#include <cstdint>

#include "sandfall/io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const sandfall::io::Image image = sandfall::io::DecodePng({data, size}, "fuzz.png");
    sandfall::WorldDef def = sandfall::DefaultWorldDef();
    sandfall::World world = sandfall::io::SceneFromImage(image, def, "fuzz.png");
    world.Step();
  } catch (const sandfall::io::Error&) {
  }
  return 0;
}
