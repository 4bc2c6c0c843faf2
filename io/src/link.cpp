// Links: a world's save as URL text. The save's payload is unpacked and the whole save (less its
// checksum, which zstd's own replaces) packed again as one frame at zstd's strongest level:
// packed once with its header, a small world takes about half its save's bytes. Opening a link
// builds the save again and opens it as every save is opened, with all its checks.
#include "sandfall/link.h"

#include <zstd.h>

#include <array>

#include "packing.h"
#include "sandfall/io.h"

namespace sandfall::io {
namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";
// zstd's strongest level short of --ultra: slow for large worlds, but a link's world is small.
constexpr int kLinkLevel = 19;
// The link's own fields before its frame: its layout, the save's version, the header's length,
// whether the empty cells' bytes are left out.
constexpr size_t kLinkFields = 1 + 1 + 4 + 1;
// The cells' planes after the first (shade, timer, state) hold only the non-empty cells' bytes:
// an empty cell's are zero, and a shade is a random byte a particle, what most fills a link.
constexpr int kCellPlanes = 4;

[[noreturn]] void Fail(const std::string& name, const std::string& what) {
  throw Error(Error::Kind::kInput, name + ": " + what);
}

uint64_t Le(std::span<const uint8_t> b, size_t at, int n) {
  uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= uint64_t{b[at + static_cast<size_t>(i)]} << (8 * i);
  return v;
}

void PutLe(std::vector<uint8_t>& out, uint64_t v, int n) {
  for (int i = 0; i < n; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

/// Where the packed size stands in a save as EncodeWorld writes it (version 6): after the
/// magic, version, size, counts, material names, layers and the two unpacked sizes.
size_t HeaderBytes(std::span<const uint8_t> save) {
  size_t pos = 8 + 4 + 8 + 3 * 8;
  const size_t names = Le(save, pos, 2);
  pos += 2;
  for (size_t i = 0; i < names; ++i) pos += 1 + save[pos];
  const size_t layers = Le(save, pos, 2);
  pos += 2;
  for (size_t i = 0; i < layers; ++i) pos += 1 + save[pos] + 2;
  return pos + 8 + 8;
}

/// A version this sandfall reads: 1 to `newest`.
void CheckVersion(const std::string& name, const char* what, uint64_t version, uint64_t newest) {
  if (version == 0) Fail(name, std::string("a link of an unknown ") + what + " (0): it is damaged");
  if (version > newest)
    Fail(name, std::string("a link of ") + what + " " + std::to_string(version) +
                   ", newer than this sandfall reads (1 to " + std::to_string(newest) +
                   "): open it with a newer one");
}

/// The frame's content, checked against the bound before room is made for it.
std::vector<uint8_t> Unpack(std::span<const uint8_t> frame, const std::string& name) {
  const unsigned long long size = ZSTD_getFrameContentSize(frame.data(), frame.size());
  if (size == ZSTD_CONTENTSIZE_ERROR || size == ZSTD_CONTENTSIZE_UNKNOWN)
    Fail(name, "the link is cut short or damaged (its world does not unpack)");
  if (size > kMaxLinkContentBytes)
    Fail(name, "the link's world unpacks to " + std::to_string(size) +
                   " bytes, more than a link may hold (" +
                   std::to_string(kMaxLinkContentBytes >> 20) + " MiB)");
  if (ZSTD_findFrameCompressedSize(frame.data(), frame.size()) != frame.size())
    Fail(name, "the link is cut short or damaged (its world does not unpack)");
  std::vector<uint8_t> plain(static_cast<size_t>(size));
  const size_t got = ZSTD_decompress(plain.data(), plain.size(), frame.data(), frame.size());
  if (ZSTD_isError(got) || got != plain.size())
    Fail(name, "the link is cut short or damaged (its world does not unpack)");
  return plain;
}

/// The cells' planes of `plain` (a save's header of `head` bytes, then its payload) with the
/// empty cells' bytes of all but the first left out; false if an empty cell has other bytes.
bool DropEmpty(std::vector<uint8_t>& plain, size_t head) {
  const size_t cells = Le(plain, 12, 4) * Le(plain, 16, 4);
  const uint8_t* material = plain.data() + head;
  size_t to = head + cells;
  for (int p = 1; p < kCellPlanes; ++p) {
    const uint8_t* from = material + static_cast<size_t>(p) * cells;
    for (size_t i = 0; i < cells; ++i) {
      if (material[i] != 0)
        plain[to++] = from[i];
      else if (from[i] != 0)
        return false;
    }
  }
  plain.erase(plain.begin() + static_cast<std::ptrdiff_t>(to),
              plain.begin() + static_cast<std::ptrdiff_t>(head + kCellPlanes * cells));
  return true;
}

/// DropEmpty undone: the empty cells' bytes put back as zeros.
void RestoreEmpty(std::vector<uint8_t>& plain, size_t head, const std::string& name) {
  if (head < 20) Fail(name, "the link is damaged (its save's header does not match it)");
  const uint64_t width = Le(plain, 12, 4), height = Le(plain, 16, 4);
  if (width > kMaxWorldSide || height > kMaxWorldSide)
    Fail(name, "the link is damaged (its world's size is not possible)");
  const size_t cells = static_cast<size_t>(width * height);
  if (plain.size() - head < cells) Fail(name, "the link is damaged (its cells are cut short)");
  const uint8_t* material = plain.data() + head;
  size_t full = 0;
  for (size_t i = 0; i < cells; ++i) full += material[i] != 0;
  const size_t kept = cells + (kCellPlanes - 1) * full;
  if (plain.size() - head < kept) Fail(name, "the link is damaged (its cells are cut short)");
  if (plain.size() + (kCellPlanes - 1) * (cells - full) > kMaxLinkContentBytes)
    Fail(name, "the link's world is larger than a link may hold");
  std::vector<uint8_t> out(plain.begin(),
                           plain.begin() + static_cast<std::ptrdiff_t>(head + cells));
  out.reserve(plain.size() + (kCellPlanes - 1) * (cells - full));
  size_t from = head + cells;
  for (int p = 1; p < kCellPlanes; ++p)
    for (size_t i = 0; i < cells; ++i) out.push_back(plain[head + i] != 0 ? plain[from++] : 0);
  out.insert(out.end(), plain.begin() + static_cast<std::ptrdiff_t>(head + kept), plain.end());
  plain.swap(out);
}

}  // namespace

std::string Base64Url(std::span<const uint8_t> bytes) {
  std::string out;
  out.reserve((bytes.size() * 4 + 2) / 3);
  uint32_t bits = 0;
  int have = 0;
  for (uint8_t b : bytes) {
    bits = (bits << 8) | b;
    have += 8;
    while (have >= 6) out.push_back(kAlphabet[(bits >> (have -= 6)) & 63]);
  }
  if (have > 0) out.push_back(kAlphabet[(bits << (6 - have)) & 63]);
  return out;
}

bool FromBase64Url(std::string_view text, std::vector<uint8_t>& out) {
  static const std::array<int8_t, 256> value = [] {
    std::array<int8_t, 256> v{};
    v.fill(-1);
    for (int i = 0; i < 64; ++i) v[static_cast<uint8_t>(kAlphabet[i])] = static_cast<int8_t>(i);
    return v;
  }();
  out.clear();
  out.reserve(text.size() * 3 / 4);
  uint32_t bits = 0;
  int have = 0;
  for (char c : text) {
    const int v = value[static_cast<uint8_t>(c)];
    if (v < 0) return false;
    bits = (bits << 6) | static_cast<uint32_t>(v);
    have += 6;
    if (have >= 8) out.push_back(static_cast<uint8_t>(bits >> (have -= 8)));
  }
  // Bits left over make no whole byte: a text cut short gives the bytes it holds, and what they
  // lack is found by what reads them.
  return true;
}

std::string EncodeLink(const World& world) {
  const std::vector<uint8_t> save = EncodeWorld(world);
  const size_t head = HeaderBytes(save);
  const uint64_t content = Le(save, head - 16, 8) + Le(save, head - 8, 8);
  std::vector<uint8_t> plain(save.begin(), save.begin() + static_cast<std::ptrdiff_t>(head));
  plain.resize(head + static_cast<size_t>(content));
  const std::span<const uint8_t> frame(save.data() + head + 8, save.size() - head - 16);
  const size_t got = ZSTD_decompress(plain.data() + head, content, frame.data(), frame.size());
  if (ZSTD_isError(got) || got != content)
    throw Error(Error::Kind::kSystem, "making a link failed");

  const bool dropped = DropEmpty(plain, head);
  std::vector<uint8_t> bytes;
  PutLe(bytes, kLinkVersion, 1);
  PutLe(bytes, kSaveVersion, 1);
  PutLe(bytes, head, 4);
  PutLe(bytes, dropped ? 1 : 0, 1);
  detail::Packer packer(bytes, plain.size(), kLinkLevel, true, [](const std::string&) {
    throw Error(Error::Kind::kSystem, "making a link failed");
  });
  packer.Put(plain.data(), plain.size());
  packer.End();
  return Base64Url(bytes);
}

World DecodeLink(std::string_view text, const std::string& name, WorldDef def,
                 const LoadOptions& options) {
  if (text.size() > kMaxLinkChars)
    Fail(name, "the link's world is " + std::to_string(text.size()) + " characters, at most " +
                   std::to_string(kMaxLinkChars));
  std::vector<uint8_t> bytes;
  if (!FromBase64Url(text, bytes))
    Fail(name, "the link is damaged (it is not base64url text: was it cut or changed?)");
  if (bytes.empty()) Fail(name, "the link holds no world");
  CheckVersion(name, "layout", bytes[0], kLinkVersion);
  if (bytes.size() < kLinkFields) Fail(name, "the link is cut short");
  CheckVersion(name, "save version", bytes[1], kSaveVersion);
  const uint64_t head = Le(bytes, 2, 4);
  std::vector<uint8_t> plain = Unpack(std::span(bytes).subspan(kLinkFields), name);
  if (head < 12 || head > plain.size() || Le(plain, 8, 4) != bytes[1] || bytes[6] > 1)
    Fail(name, "the link is damaged (its save's header does not match it)");
  if (bytes[6] == 1) RestoreEmpty(plain, static_cast<size_t>(head), name);

  // The save again: its header, the payload packed as a save packs it, and the checksum.
  std::vector<uint8_t> save(plain.begin(), plain.begin() + static_cast<std::ptrdiff_t>(head));
  PutLe(save, 0, 8);
  detail::Packer packer(save, plain.size() - head, 3, true,
                        [&](const std::string& what) { Fail(name, what); });
  packer.Put(plain.data() + head, plain.size() - head);
  packer.End();
  const uint64_t packed = save.size() - head - 8;
  for (int b = 0; b < 8; ++b)
    save[head + static_cast<size_t>(b)] = static_cast<uint8_t>(packed >> (8 * b));
  std::vector<uint8_t>().swap(plain);
  PutLe(save, SaveChecksum(save), 8);
  return DecodeWorld(save, name, std::move(def), options);
}

}  // namespace sandfall::io
