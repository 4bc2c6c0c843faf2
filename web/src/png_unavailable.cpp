// The web build's PNG functions: libpng is not to be had for WebAssembly offline, so these
// refuse with a message; the page decodes and encodes PNGs with the browser instead.
#include <string>

#include "sandfall/io.h"

namespace sandfall::io {
namespace {

[[noreturn]] void Refuse(const std::string& name) {
  throw Error(Error::Kind::kSystem,
              name + ": this build has no PNG codec; decode the scene to RGBA first");
}

}  // namespace

Image ReadPng(const std::string& path) {
  Refuse(path);
}
Image DecodePng(std::span<const uint8_t>, const std::string& name) {
  Refuse(name);
}
std::vector<uint8_t> EncodePng(const Image&) {
  Refuse("PNG");
}
void WritePng(const std::string& path, const Image&) {
  Refuse(path);
}

}  // namespace sandfall::io
