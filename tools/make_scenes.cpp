// make_scenes: draws the demo scenes in scenes/ as scene PNGs (each pixel a material's colour).
// Usage: make_scenes OUTDIR. The committed PNGs were made with it; run it after changing it.
#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <random>
#include <string>

#include "sandfall/io.h"

namespace {

using sandfall::io::Image;

class Canvas {
 public:
  Canvas(int w, int h) : image_(w, h), table_(sandfall::io::DefaultMaterials()) {}

  void Set(int x, int y, const char* material) {
    if (x < 0 || y < 0 || x >= image_.width || y >= image_.height) return;
    int id = table_->Find(material);
    if (id < 0) {
      std::fprintf(stderr, "make_scenes: unknown material %s\n", material);
      std::exit(1);
    }
    uint32_t rgb = table_->Def(id).color;
    uint8_t* p = &image_.rgba[(static_cast<size_t>(y) * image_.width + x) * 4];
    p[0] = static_cast<uint8_t>(rgb >> 16), p[1] = static_cast<uint8_t>(rgb >> 8);
    p[2] = static_cast<uint8_t>(rgb), p[3] = id == 0 ? 0 : 255;
  }
  void Rect(int x0, int y0, int x1, int y1, const char* m) {
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) Set(x, y, m);
  }
  void Line(double x0, double y0, double x1, double y1, double thick, const char* m) {
    double len = std::hypot(x1 - x0, y1 - y0);
    int n = static_cast<int>(len * 2) + 1;
    for (int i = 0; i <= n; ++i) {
      double t = static_cast<double>(i) / n;
      Disc(x0 + (x1 - x0) * t, y0 + (y1 - y0) * t, thick / 2, m);
    }
  }
  void Disc(double cx, double cy, double r, const char* m) {
    for (int y = static_cast<int>(cy - r) - 1; y <= static_cast<int>(cy + r) + 1; ++y)
      for (int x = static_cast<int>(cx - r) - 1; x <= static_cast<int>(cx + r) + 1; ++x)
        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) Set(x, y, m);
  }
  /// Fills where `inside` holds, each cell with `share` probability.
  void Fill(const std::function<bool(int, int)>& inside, const char* m, double share = 1.0) {
    for (int y = 0; y < image_.height; ++y)
      for (int x = 0; x < image_.width; ++x)
        if (inside(x, y) && (share >= 1.0 || uniform_(rng_) < share)) Set(x, y, m);
  }
  /// Walls around the whole scene.
  void Box(int thick, const char* m = "wall") {
    Rect(0, 0, image_.width - 1, thick - 1, m);
    Rect(0, image_.height - thick, image_.width - 1, image_.height - 1, m);
    Rect(0, 0, thick - 1, image_.height - 1, m);
    Rect(image_.width - thick, 0, image_.width - 1, image_.height - 1, m);
  }
  void Save(const std::string& path) { sandfall::io::WritePng(path, image_); }
  int W() const { return image_.width; }
  int H() const { return image_.height; }

 private:
  Image image_;
  std::shared_ptr<const sandfall::MaterialTable> table_;
  std::mt19937 rng_{12345};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

void Hourglass(const std::string& dir) {
  Canvas c(240, 360);
  const double cx = 120, top = 20, mid = 180, bottom = 340, half = 100, neck = 4;
  c.Line(cx - half, top, cx + half, top, 4, "wall");
  c.Line(cx - half, bottom, cx + half, bottom, 4, "wall");
  c.Line(cx - half, top, cx - neck, mid, 4, "wall");
  c.Line(cx + half, top, cx + neck, mid, 4, "wall");
  c.Line(cx - neck, mid, cx - half, bottom, 4, "wall");
  c.Line(cx + neck, mid, cx + half, bottom, 4, "wall");
  // Sand in the upper bulb, up to a level below the lid.
  c.Fill(
      [&](int x, int y) {
        if (y < 60 || y > mid - 8) return false;
        double w = half - (half - neck) * (y - top) / (mid - top) - 6;
        return std::abs(x - cx) < w;
      },
      "sand");
  c.Save(dir + "/hourglass.png");
}

void OilOnWater(const std::string& dir) {
  Canvas c(300, 240);
  c.Box(4);
  // Oil poured in first lies at the bottom; the water above it must sink through it.
  c.Rect(4, 150, 295, 235, "oil");
  c.Rect(4, 60, 295, 149, "water");
  c.Save(dir + "/oil_on_water.png");
}

void Campfire(const std::string& dir) {
  Canvas c(320, 260);
  c.Box(4);
  c.Rect(4, 236, 315, 255, "stone");
  // A wooden roof on two posts.
  c.Rect(60, 70, 260, 77, "wood");
  c.Rect(70, 78, 77, 235, "wood");
  c.Rect(243, 78, 250, 235, "wood");
  // Logs, crossed, with a spark at their foot.
  c.Line(130, 234, 185, 214, 6, "wood");
  c.Line(190, 234, 135, 214, 6, "wood");
  c.Rect(150, 226, 170, 232, "fire");
  c.Save(dir + "/campfire.png");
}

void CementPour(const std::string& dir) {
  Canvas c(300, 320);
  c.Box(4);
  // A water tank with a column of cement falling into it.
  c.Rect(40, 180, 44, 315, "wall");
  c.Rect(255, 180, 259, 315, "wall");
  c.Rect(45, 200, 254, 315, "water");
  c.Rect(120, 20, 180, 120, "cement");
  c.Save(dir + "/cement_pour.png");
}

void SandAndWater(const std::string& dir) {
  Canvas c(320, 320);
  c.Box(4);
  c.Line(40, 200, 150, 240, 5, "wall");
  c.Line(280, 200, 170, 240, 5, "wall");
  c.Fill([](int x, int y) { return y > 20 && y < 130 && x > 20 && x < 300; }, "sand", 0.3);
  c.Fill([](int x, int y) { return y > 20 && y < 130 && x > 20 && x < 300; }, "water", 0.25);
  c.Save(dir + "/sand_and_water.png");
}

void Demo(const std::string& dir) {
  Canvas c(600, 600);
  c.Box(6);
  // Left: a sand funnel over a water basin.
  c.Line(40, 120, 140, 200, 5, "wall");
  c.Line(260, 120, 160, 200, 5, "wall");
  c.Fill(
      [](int x, int y) {
        return y > 30 && y < 150 && x > 60 && x < 240 &&
               y > 30 + (x < 150 ? (150 - x) / 3 : (x - 150) / 3);
      },
      "sand");
  c.Rect(20, 460, 24, 593, "wall");
  c.Rect(280, 460, 284, 593, "wall");
  c.Rect(25, 500, 279, 593, "water");
  // Right: oil over water in a tank, and a wooden hut with a fire under it.
  c.Rect(330, 300, 334, 593, "wall");
  c.Rect(565, 300, 569, 593, "wall");
  c.Rect(335, 480, 564, 593, "water");
  c.Rect(335, 420, 564, 479, "oil");
  c.Rect(380, 160, 520, 166, "wood");
  c.Rect(385, 167, 391, 260, "wood");
  c.Rect(509, 167, 515, 260, "wood");
  c.Rect(300, 261, 594, 266, "concrete");
  c.Line(420, 258, 480, 240, 6, "wood");
  c.Line(480, 258, 420, 240, 6, "wood");
  c.Rect(440, 250, 460, 256, "fire");
  // Top right: cement waiting to pour.
  c.Rect(420, 40, 500, 90, "cement");
  c.Line(400, 100, 445, 120, 4, "wall");
  c.Line(520, 100, 475, 120, 4, "wall");
  c.Save(dir + "/demo.png");
}

// The play-feel scenes: one behaviour each, as a player first meets it (docs/images/play-feel.png,
// made by scripts/feel-strip.sh, shows them before and after the rules that fixed them).
void Feel(const std::string& dir) {
  {  // Sand poured from one point high up, as from a brush held still: nine sources under the
    // lid, a grain resting on each.
    Canvas c(240, 260);
    c.Box(3);
    c.Rect(116, 8, 124, 8, "source");
    c.Rect(116, 7, 124, 7, "sand");
    c.Save(dir + "/feel_pour.png");
  }
  {  // A lump of wet cement let go on a floor.
    Canvas c(400, 110);
    c.Box(3);
    c.Rect(180, 30, 219, 69, "cement");
    c.Save(dir + "/feel_cement.png");
  }
  {  // A column of oil let go at one end of a long tank.
    Canvas c(420, 120);
    c.Box(3);
    c.Rect(3, 30, 62, 116, "oil");
    c.Save(dir + "/feel_oil.png");
  }
  {  // A heap of sand tipped into a lake.
    Canvas c(300, 200);
    c.Box(3);
    c.Rect(3, 120, 296, 196, "water");
    c.Rect(100, 10, 199, 69, "sand");
    c.Save(dir + "/feel_lake.png");
  }
  {  // A block of wood on a stone floor, lit along its top.
    Canvas c(220, 130);
    c.Box(3);
    c.Rect(3, 112, 216, 126, "stone");
    c.Rect(40, 62, 179, 111, "wood");
    c.Rect(40, 60, 179, 61, "fire");
    c.Save(dir + "/feel_fire.png");
  }
  {  // A charge of gunpowder under ten cells of sand, a flame inside it.
    Canvas c(200, 150);
    c.Box(3);
    c.Rect(3, 60, 196, 146, "sand");
    c.Rect(90, 72, 109, 81, "gunpowder");
    c.Set(100, 77, "fire");
    c.Save(dir + "/feel_blast.png");
  }
  {  // A splash of water dropped into a pool: one row and a half of it, so that the pool's top
    // row comes to rest half full.
    Canvas c(200, 100);
    c.Box(3);
    c.Rect(3, 40, 196, 96, "water");
    c.Rect(95, 6, 104, 34, "water");
    c.Save(dir + "/feel_surface.png");
  }
}

// The air (docs/air.md): a charge of gunpowder, a flame in it, beside a pane of glass with another
// far off; and a row of fans (a scene's fans blow up) under a heap of ash. Open at the sides and
// the top: the air leaves there.
void AirBlast(const std::string& dir) {
  Canvas c(256, 160);
  c.Rect(0, 140, 255, 159, "stone");
  c.Rect(40, 132, 59, 139, "gunpowder");
  c.Set(50, 136, "fire");
  c.Rect(80, 80, 81, 139, "glass");
  c.Rect(236, 80, 237, 139, "glass");
  c.Rect(150, 139, 199, 139, "fan");
  c.Rect(160, 126, 189, 138, "ash");
  c.Save(dir + "/air_blast.png");
}

/// Electricity (docs/electricity.md): a battery lighting a lamp, a spark running down a long
/// wire into a cup of gunpowder, and a clock (a loop of wire with a diode, so one pulse goes
/// round and round) flashing a lamp once a lap.
void Electric(const std::string& dir) {
  Canvas c(240, 160);
  c.Box(2);
  // A battery lights a lamp.
  c.Rect(10, 14, 17, 25, "battery");
  c.Rect(18, 19, 99, 20, "copper");
  c.Rect(100, 12, 111, 27, "lamp");
  // A spark at the near end of a wire sets off gunpowder 170 cells away.
  c.Rect(10, 71, 181, 72, "insulator");
  c.Rect(10, 70, 179, 70, "copper");
  c.Set(9, 70, "spark");
  c.Rect(180, 60, 181, 72, "wall");
  c.Rect(180, 73, 225, 74, "wall");
  c.Rect(224, 55, 225, 72, "wall");
  c.Rect(182, 58, 223, 72, "gunpowder");
  c.Rect(178, 70, 182, 70, "copper");
  // A clock: a loop of wire with a diode in it and a spark just past the diode.
  c.Rect(20, 110, 90, 110, "copper");
  c.Rect(20, 140, 90, 140, "copper");
  c.Rect(20, 110, 20, 140, "copper");
  c.Rect(90, 110, 90, 140, "copper");
  c.Set(40, 110, "pscn");
  c.Set(41, 110, "nscn");
  c.Set(42, 109, "spark");
  c.Rect(91, 125, 139, 125, "copper");
  c.Rect(140, 119, 151, 131, "lamp");
  c.Save(dir + "/electric.png");
}

// Rigid bodies (docs/bodies.md): a wooden bridge on two posts standing in lava, which set them
// alight until the deck comes down; and a block of ice held at the bottom of a tank by a thin
// stalk of ice frozen to a heater, which melts its foot, so the block rises and floats.
void Bodies(const std::string& dir) {
  Canvas c(360, 220);
  c.Box(3);
  // Left: two cliffs of wall, lava between them, the bridge on its posts clear of both cliffs.
  c.Rect(3, 120, 40, 216, "wall");
  c.Rect(180, 120, 217, 216, "wall");
  c.Rect(41, 170, 179, 216, "lava");
  c.Rect(44, 112, 176, 117, "wood");
  c.Rect(70, 118, 73, 216, "wood");
  c.Rect(147, 118, 150, 216, "wood");
  // Right: the tank.
  c.Rect(218, 60, 221, 216, "wall");
  c.Rect(352, 60, 356, 216, "wall");
  c.Rect(222, 80, 351, 216, "water");
  c.Rect(266, 180, 305, 203, "ice");
  c.Rect(285, 204, 286, 215, "ice");
  c.Rect(280, 216, 291, 216, "heater");
  c.Save(dir + "/bodies.png");
}

// Brittle bodies (docs/bodies.md): blocks hanging from the ceiling by stalks of plant that a
// flame burns through, so each drops onto the stone floor or a pedestal: glass from high shatters,
// glass from a few rows lands whole, ice takes a higher drop than glass to break, and metal and
// concrete never break.
void Shatter(const std::string& dir) {
  Canvas c(300, 140);
  c.Box(3);
  c.Rect(3, 130, 296, 136, "concrete");  // the floor: stone blocks
  struct Hung {
    int x, w, h;
    const char* material;
    int pedestal;  // the top row of a wall pedestal under it, 0 for none
  };
  const Hung hung[] = {
      {8, 36, 4, "glass", 0},       {52, 16, 10, "glass", 28}, {76, 16, 10, "glass", 70},
      {104, 24, 10, "ice", 0},      {138, 24, 10, "ice", 60},  {172, 36, 4, "glass", 100},
      {216, 18, 10, "concrete", 0}, {244, 40, 4, "metal", 0},
  };
  for (const Hung& b : hung) {
    // One cell of plant holds it to the ceiling, flames on both sides: pressed under the
    // ceiling, they stay by the stalk until it has caught.
    const int top = 4, mid = b.x + b.w / 2;
    c.Rect(b.x, top, b.x + b.w - 1, top + b.h - 1, b.material);
    c.Set(mid, 3, "plant");
    c.Rect(mid - 3, 3, mid - 1, 3, "fire");
    c.Rect(mid + 1, 3, mid + 3, 3, "fire");
    if (b.pedestal > 0) c.Rect(b.x + 2, b.pedestal, b.x + b.w - 3, 129, "wall");
  }
  // Under the metal slab, a pane of the static world between two pillars: the slab breaks
  // through it.
  c.Rect(238, 76, 241, 129, "wall"), c.Rect(287, 76, 290, 129, "wall");
  c.Rect(242, 76, 286, 78, "glass");
  c.Save(dir + "/shatter.png");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || argv[1][0] == '-') {
    std::fprintf(stderr, "usage: make_scenes OUTDIR (writes the scenes/*.png there)\n");
    return 2;
  }
  const std::string dir = argv[1];
  try {
    Hourglass(dir);
    OilOnWater(dir);
    Campfire(dir);
    CementPour(dir);
    SandAndWater(dir);
    Demo(dir);
    AirBlast(dir);
    Feel(dir);
    Electric(dir);
    Bodies(dir);
    Shatter(dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_scenes: %s\n", e.what());
    return 1;
  }
  return 0;
}
