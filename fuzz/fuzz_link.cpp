// Fuzz target: a link's text opened as a world. Each input is taken as the link's bytes (put into
// base64url, so that mutations reach its fields, its zstd frame and the save rebuilt from it) and
// as the text itself.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sandfall/io.h"
#include "sandfall/link.h"

namespace {

void Open(const std::string& text) {
  sandfall::WorldDef def = sandfall::DefaultWorldDef();
  def.materials = sandfall::io::DefaultMaterials();
  try {
    sandfall::World world = sandfall::io::DecodeLink(text, "link", def);
    if (int64_t{world.Width()} * world.Height() <= 256 * 256) world.Step(2);
  } catch (const sandfall::io::Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Open(sandfall::io::Base64Url({data, size}));
  Open(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
