// Links: a small world as text for the fragment of the page's URL (after `#w=`), which no
// server sees. The text is the world's save packed harder; the layout is in docs/save-format.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "sandfall/save.h"

namespace sandfall::io {

/// The layout of a link's bytes (the save inside has a version of its own).
inline constexpr uint32_t kLinkVersion = 1;
/// The longest URL a link is made to fit: 8 KB, which browsers, chats and hosts keep whole.
inline constexpr size_t kLinkUrlChars = 8192;
/// The longest link text made without knowing the page's address: room is left for one of
/// 512 characters.
inline constexpr size_t kLinkTextChars = kLinkUrlChars - 512;
/// The longest link text read: twice what a URL of 8 KB can hold, so that a longer one is
/// refused for its length rather than decoded.
inline constexpr size_t kMaxLinkChars = 16384;
/// The most bytes the save inside a link may unpack to (a 1200x1200 world takes 18 MB): a link
/// of a few kilobytes must not make a page build a world of gigabytes.
inline constexpr uint64_t kMaxLinkContentBytes = uint64_t{64} << 20;

/// The link text of `world`: base64url (RFC 4648, no padding) of its save packed as one zstd
/// frame. The same world always gives the same text.
std::string EncodeLink(const World& world);

/// The world of a link text, as DecodeWorld opens its save (`def` gives the materials, threads
/// and bodies). Throws io::Error (kInput) naming `name` for a text that is too long, not
/// base64url, cut short or damaged, or of a newer layout or save version than this sandfall
/// reads.
World DecodeLink(std::string_view text, const std::string& name, WorldDef def,
                 const LoadOptions& options = {});

/// `bytes` as base64url without padding, and back (false if `text` has other characters; the
/// bits of a last character that make no whole byte are dropped).
std::string Base64Url(std::span<const uint8_t> bytes);
bool FromBase64Url(std::string_view text, std::vector<uint8_t>& out);

}  // namespace sandfall::io
