// `sandfall gallery DIR OUT`: a folder of creations as a static site any web host serves: an
// index of thumbnails with titles, each opening in the page, and a JSON list the page's menu
// reads. The site is made in a temporary folder beside OUT and put in OUT's place whole.
#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "sandfall/creation.h"
#include "sandfall/io.h"

namespace sandfall::cli {

void AddGallery(CLI::App& app, GalleryOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "gallery",
      "Make a static site of a folder of creations: OUT/index.html shows a thumbnail and the "
      "title of each, opening it in the page. A file that is not a sound creation stops it with "
      "one line naming the file, and OUT is left as it was");
  cmd->add_option("DIR", o.dir, "the folder of creations (its *.png files, in name order)")
      ->required();
  cmd->add_option("OUT", o.out,
                  "the site's folder: made, or replaced if it is a gallery sandfall made")
      ->required();
  cmd->add_option("--page", o.page,
                  "the page's address from the gallery's index (default ../index.html: the "
                  "gallery in a folder beside the page)");
  cmd->add_option("--base", o.base,
                  "the gallery's folder as the page finds it (default: OUT's own name)");
  cmd->add_option("--thumb", o.thumb, "the thumbnails' longest side, pixels (default 160)")
      ->transform(Decimal(16, 1024));
}

namespace {

// The file that marks a folder as a gallery sandfall made, which it may replace.
constexpr const char* kList = "gallery.json";

struct Entry {
  std::string file, title;
  int width = 0, height = 0;
  io::Image thumb;
};

std::string Escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

/// `text` percent-encoded for a URL's path or query, but for what never needs it.
std::string UrlEncoded(const std::string& text, const char* keep) {
  std::string out;
  for (unsigned char c : text) {
    if (std::isalnum(c) || std::strchr(keep, c) != nullptr) {
      out += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      out += hex;
    }
  }
  return out;
}

/// The picture scaled down to at most `side` pixels each way, each pixel the mean of those it
/// covers (a picture smaller than that is kept as it is).
io::Image Thumbnail(const io::Image& picture, int side) {
  const int big = std::max(picture.width, picture.height);
  if (big <= side) return picture;
  const int w = std::max(1, picture.width * side / big),
            h = std::max(1, picture.height * side / big);
  io::Image out(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int x0 = x * picture.width / w, x1 = std::max(x0 + 1, (x + 1) * picture.width / w);
      const int y0 = y * picture.height / h, y1 = std::max(y0 + 1, (y + 1) * picture.height / h);
      uint32_t sum[4] = {0, 0, 0, 0};
      for (int v = y0; v < y1; ++v)
        for (int u = x0; u < x1; ++u)
          for (int k = 0; k < 4; ++k)
            sum[k] += picture.rgba[(static_cast<size_t>(v) * picture.width + u) * 4 + k];
      const uint32_t n = static_cast<uint32_t>((x1 - x0) * (y1 - y0));
      for (int k = 0; k < 4; ++k)
        out.rgba[(static_cast<size_t>(y) * w + x) * 4 + k] = static_cast<uint8_t>(sum[k] / n);
    }
  return out;
}

/// The *.png files of `dir`, in name order.
std::vector<std::string> PngFiles(const std::string& dir) {
  std::error_code error;
  std::filesystem::directory_iterator it(dir, error);
  if (error) throw io::Error(io::Error::Kind::kInput, dir + ": cannot list: " + error.message());
  std::vector<std::string> names;
  for (const auto& e : it) {
    const std::string name = e.path().filename().string();
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".png") == 0 && name[0] != '.')
      names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  if (names.empty())
    throw io::Error(io::Error::Kind::kInput, dir + ": holds no creations (no *.png files)");
  return names;
}

/// A creation of the folder, checked whole: its chunk and the world its save builds.
Entry ReadEntry(const std::string& dir, const std::string& file, int thumb,
                std::vector<uint8_t>& bytes) {
  const std::string path = dir + "/" + file;
  CheckReadable(path);
  bytes = io::ReadFile(path, io::kMaxCreationFileBytes);
  const std::optional<io::CreationChunk> chunk = io::FindCreation(bytes, path);
  if (!chunk)
    throw io::Error(io::Error::Kind::kInput,
                    path +
                        ": not a creation (a PNG with no sandfall world in it; sandfall run "
                        "--out-creation makes one)");
  const World world = io::DecodeCreation(bytes, path, DefaultWorldDef());
  Entry e;
  e.file = file;
  e.title = chunk->info.title.empty() ? file.substr(0, file.size() - 4) : chunk->info.title;
  e.width = world.Width();
  e.height = world.Height();
  e.thumb = Thumbnail(io::DecodePng(bytes, path), thumb);
  return e;
}

std::string IndexHtml(const std::vector<Entry>& entries, const std::string& page,
                      const std::string& base) {
  std::string html =
      "<!doctype html>\n<!-- A gallery of sandfall creations, made by sandfall gallery. -->\n"
      "<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>sandfall gallery</title>\n<link rel=\"icon\" href=\"data:,\">\n<style>\n"
      "body{background:#14141c;color:#e0e0e0;font:15px system-ui,sans-serif;margin:1.5em}\n"
      "ul{list-style:none;padding:0;display:grid;gap:1em;"
      "grid-template-columns:repeat(auto-fill,minmax(180px,1fr))}\n"
      "a{color:inherit;text-decoration:none;display:block;padding:.5em;border-radius:6px;"
      "background:#20202a}\na:hover,a:focus{background:#30303e}\n"
      "img{display:block;margin:0 auto .4em;image-rendering:pixelated;max-width:100%}\n"
      "small{color:#909098}\n</style>\n</head>\n<body>\n<h1>sandfall gallery</h1>\n"
      "<p>Each creation is a picture with its world inside: open it in the page, or download the "
      "picture and open it in sandfall.</p>\n<ul id=\"creations\">\n";
  for (const Entry& e : entries) {
    const std::string open = page + "?open=" + UrlEncoded(base + e.file, "-._~/");
    html += "<li><a href=\"" + Escaped(open) + "\"><img src=\"thumbs/" +
            Escaped(UrlEncoded(e.file, "-._~")) + "\" width=\"" + std::to_string(e.thumb.width) +
            "\" height=\"" + std::to_string(e.thumb.height) + "\" alt=\"\">" + Escaped(e.title) +
            " <small>" + std::to_string(e.width) + "x" + std::to_string(e.height) +
            "</small></a> <a class=\"file\" href=\"" + Escaped(UrlEncoded(e.file, "-._~")) +
            "\" download><small>picture</small></a></li>\n";
  }
  return html + "</ul>\n</body>\n</html>\n";
}

std::string ListJson(const std::vector<Entry>& entries) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Entry& e : entries)
    list.push_back({{"file", e.file},
                    {"title", e.title},
                    {"thumb", "thumbs/" + e.file},
                    {"width", e.width},
                    {"height", e.height}});
  return nlohmann::ordered_json({{"creations", list}}).dump(1) + "\n";
}

void Write(const std::string& path, const std::string& text) {
  io::WriteFileAtomic(path, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

/// Whether OUT may be replaced: missing, an empty folder, or a gallery sandfall made.
bool Replaceable(const std::string& out, bool& exists) {
  struct stat st {};
  exists = ::stat(out.c_str(), &st) == 0;
  if (!exists) return true;
  if (!S_ISDIR(st.st_mode)) return false;
  std::error_code error;
  return std::filesystem::is_empty(out, error) ||
         std::filesystem::is_regular_file(out + "/" + kList, error);
}

/// The temporary folder, removed unless it was put in OUT's place.
struct TempDir {
  std::string path;
  ~TempDir() {
    std::error_code error;
    if (!path.empty()) std::filesystem::remove_all(path, error);
  }
};

}  // namespace

int Gallery(const GalleryOptions& o) {
  std::string out = o.out;
  while (out.size() > 1 && out.back() == '/') out.pop_back();
  bool exists = false;
  if (!Replaceable(out, exists))
    throw UsageError(out + ": is not a gallery sandfall made (no " + kList +
                     "): give a new folder, or remove it");
  const std::string name = std::filesystem::path(out).filename().string();
  if (name.empty() || name == "." || name == "..")
    throw UsageError(out + ": name the gallery's own folder");
  std::string base = o.base.empty() ? name : o.base;
  if (base.back() != '/') base += '/';
  const size_t slash = out.find_last_of('/');
  const std::string parent = slash == std::string::npos ? "./" : out.substr(0, slash + 1);
  if (::access(parent.c_str(), W_OK) != 0)
    throw UsageError(out + ": cannot write into folder " + parent);

  std::vector<Entry> entries;
  std::vector<std::vector<uint8_t>> files;
  for (const std::string& file : PngFiles(o.dir)) {
    files.emplace_back();
    entries.push_back(ReadEntry(o.dir, file, o.thumb, files.back()));
  }

  std::string templ = parent + "." + name + ".tmp.XXXXXX";
  TempDir temp;
  if (::mkdtemp(templ.data()) == nullptr)
    throw io::Error(io::Error::Kind::kSystem,
                    out + ": cannot make a folder beside it: " + std::strerror(errno));
  temp.path = templ;
  ::mkdir((temp.path + "/thumbs").c_str(), 0755);
  for (size_t i = 0; i < entries.size(); ++i) {
    io::WriteFileAtomic(temp.path + "/" + entries[i].file, files[i]);
    io::WritePng(temp.path + "/thumbs/" + entries[i].file, entries[i].thumb);
  }
  Write(temp.path + "/index.html", IndexHtml(entries, o.page, base));
  Write(temp.path + "/" + kList, ListJson(entries));
  ::chmod(temp.path.c_str(), 0755);

  // In OUT's place at once: a folder swapped with the old gallery, which is then removed.
  const int moved =
      exists ? ::renameat2(AT_FDCWD, temp.path.c_str(), AT_FDCWD, out.c_str(), RENAME_EXCHANGE)
             : ::rename(temp.path.c_str(), out.c_str());
  if (moved != 0)
    throw io::Error(io::Error::Kind::kSystem,
                    out + ": cannot put the gallery in place: " + std::strerror(errno));
  if (!exists) temp.path.clear();
  return 0;
}

}  // namespace sandfall::cli
