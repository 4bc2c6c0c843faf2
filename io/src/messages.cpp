// Messages: input they quote made printable (nothing in them may move the cursor, change
// colours, hide text or cut the message short), and the words shared by the window and the page.
#include <cstdio>

#include "sandfall/io.h"

namespace sandfall::io {

std::string Printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  auto hex = [&](const char* format, unsigned value) {
    char buf[12];
    std::snprintf(buf, sizeof buf, format, value);
    out += buf;
  };
  size_t i = 0;
  while (i < text.size()) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
      ++i;
      continue;
    }
    if (c < 0x80) {
      switch (c) {
        case '\n':
          out += "\\n";
          break;
        case '\r':
          out += "\\r";
          break;
        case '\t':
          out += "\\t";
          break;
        case '\0':
          out += "\\0";
          break;
        default:
          hex("\\x%02x", c);
          break;
      }
      ++i;
      continue;
    }
    // A UTF-8 sequence: the shortest form of a code point that is not a surrogate.
    const int n = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 ? 2 : 0;
    uint32_t cp = c & (0x7Fu >> n);
    bool ok = n > 0 && c < 0xF5 && i + static_cast<size_t>(n) <= text.size();
    for (int k = 1; ok && k < n; ++k) {
      const unsigned char b = static_cast<unsigned char>(text[i + static_cast<size_t>(k)]);
      ok = (b & 0xC0) == 0x80;
      cp = (cp << 6) | (b & 0x3Fu);
    }
    ok = ok && !(n == 3 && cp < 0x800) && !(n == 4 && (cp < 0x10000 || cp > 0x10FFFF)) &&
         !(cp >= 0xD800 && cp <= 0xDFFF);
    if (!ok) {
      hex("\\x%02x", c);
      ++i;
      continue;
    }
    const bool hidden = cp < 0xA0 || (cp >= 0x202A && cp <= 0x202E) ||
                        (cp >= 0x2066 && cp <= 0x2069) || cp == 0x200E || cp == 0x200F;
    if (hidden)
      hex("\\u%04x", cp);
    else
      out.append(text.substr(i, static_cast<size_t>(n)));
    i += static_cast<size_t>(n);
  }
  return out;
}

std::string BodiesRefused(const World& world, int pieces) {
  const std::string what =
      pieces == 1 ? "this piece stays" : std::to_string(pieces) + " pieces of it stay";
  if (world.Bodies().size() >= static_cast<size_t>(kMaxBodies))
    return "a world holds at most " + std::to_string(kMaxBodies) + " bodies: " + what +
           " put, static";
  return "a body is at most " + std::to_string(kMaxBodyCells) + " cells and " +
         std::to_string(kMaxBodySide) + " a side: " + what + " put, static";
}

std::string BodiesDropped(int64_t bodies) {
  return "warning: " + std::to_string(bodies) + (bodies == 1 ? " body holds" : " bodies hold") +
         " materials that are no longer rigid (or no longer in the table): " +
         (bodies == 1 ? "its" : "their") + " cells stay where they are, as cells";
}

}  // namespace sandfall::io
