// Scenes: PNGs whose pixels are materials' exact scene colours. A fan's pixel says the way it
// blows in its alpha: 255 up, 254 up-right, ... 248 up-left (Brush::direction off 255), so a
// picture of one looks the same and a scene drawn without it has its fans blow up.
#include <unordered_map>

#include "sandfall/io.h"

namespace sandfall::io {

World SceneFromImage(const Image& image, const WorldDef& def, const std::string& name) {
  WorldDef d = def;
  d.width = image.width;
  d.height = image.height;
  if (!d.materials) d.materials = DefaultMaterials();
  const MaterialTable& table = *d.materials;
  std::unordered_map<uint32_t, int> ids;
  for (int i = 0; i < table.Size(); ++i) ids[table.Def(i).color] = i;

  std::vector<uint8_t> grid(static_cast<size_t>(image.width) * image.height, 0);
  std::vector<uint8_t> ways(grid.size(), 0);  // a fan's direction
  int64_t unknown = 0;
  uint32_t first_color = 0;
  int first_x = 0, first_y = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* p = &image.rgba[(static_cast<size_t>(y) * image.width + x) * 4];
      if (p[3] == 0) continue;
      uint32_t rgb = (uint32_t{p[0]} << 16) | (uint32_t{p[1]} << 8) | p[2];
      if (rgb == 0) continue;
      auto it = ids.find(rgb);
      if (it == ids.end()) {
        if (unknown++ == 0) first_color = rgb, first_x = x, first_y = y;
        continue;
      }
      grid[static_cast<size_t>(y) * image.width + x] = static_cast<uint8_t>(it->second);
      if (table.Def(it->second).behavior == "fan" && p[3] >= 248)
        ways[static_cast<size_t>(y) * image.width + x] = static_cast<uint8_t>(255 - p[3]);
    }
  }
  if (unknown > 0)
    throw Error(Error::Kind::kInput, name + ": colour " + ColorHex(first_color) + " at pixel (" +
                                         std::to_string(first_x) + ", " + std::to_string(first_y) +
                                         ") " + std::string(kNotASceneColour) + " (" +
                                         std::to_string(unknown) +
                                         " pixels have unknown colours; see `sandfall materials`)");
  World world(d);
  Brush fan;
  fan.radius = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const size_t i = static_cast<size_t>(y) * image.width + x;
      if (ways[i] != 0) {
        fan.direction = ways[i];
        world.Paint(x, y, grid[i], fan);
      } else if (grid[i] != 0) {
        world.Set(x, y, grid[i]);
      }
    }
  return world;
}

World LoadScene(const std::string& path, const WorldDef& def) {
  return SceneFromImage(ReadPng(path), def, path);
}

Image SceneImage(const World& world) {
  Image image(world.Width(), world.Height());
  const MaterialTable& table = world.Materials();
  CellView cells = world.Cells();
  for (int y = 0; y < cells.height; ++y) {
    for (int x = 0; x < cells.width; ++x) {
      const Cell& cell = cells.At(x, y);
      const MaterialDef& m = table.Def(cell.material);
      uint8_t* p = &image.rgba[(static_cast<size_t>(y) * image.width + x) * 4];
      p[0] = static_cast<uint8_t>(m.color >> 16), p[1] = static_cast<uint8_t>(m.color >> 8);
      p[2] = static_cast<uint8_t>(m.color);
      p[3] = static_cast<uint8_t>(m.behavior == "fan" ? 255 - (cell.timer & 7) : 255);
    }
  }
  return image;
}

}  // namespace sandfall::io
