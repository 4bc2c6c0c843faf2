// The standard benchmark scenes, the count of particle updates, and the seed's algorithm.
#include "scenes.h"

#include <array>
#include <cstring>
#include <random>
#include <stdexcept>

#include "sandfall/io.h"

namespace sandfall::bench {

extern const uint8_t kDemoPng[];
extern const size_t kDemoPngSize;

namespace {

int Need(const World& w, const char* name) {
  int id = w.Materials().Find(name);
  if (id < 0) throw std::invalid_argument(std::string("the materials have no ") + name);
  return id;
}

void Rect(World& w, int x0, int y0, int x1, int y1, int id) {
  for (int y = std::max(0, y0); y <= std::min(w.Height() - 1, y1); ++y)
    for (int x = std::max(0, x0); x <= std::min(w.Width() - 1, x1); ++x) w.Set(x, y, id);
}

/// A liquid cell that is already at rest.
Cell Resting(int material, int shade) {
  Cell c;
  c.material = static_cast<uint8_t>(material);
  c.shade = static_cast<uint8_t>(shade);
  c.timer = 255;
  return c;
}

void Mix(World& w) {
  const int sand = Need(w, "sand"), water = Need(w, "water");
  std::mt19937_64 rng(w.Seed());
  for (int y = 0; y < w.Height() / 2; ++y)
    for (int x = 0; x < w.Width(); ++x) {
      const uint64_t r = rng() % 100;
      if (r < 30)
        w.Set(x, y, sand);
      else if (r < 60)
        w.Set(x, y, water);
    }
}

void Sinking(World& w) {
  Rect(w, 0, 0, w.Width() - 1, w.Height() / 2 - 1, Need(w, "sand"));
  Rect(w, 0, w.Height() * 3 / 4, w.Width() - 1, w.Height() - 1, Need(w, "water"));
}

/// Sources along the top pour sand, water and oil onto rows of slopes; the floor drains.
void Busy(World& w) {
  const int W = w.Width(), H = w.Height();
  const int wall = Need(w, "wall"), source = Need(w, "source"), drain = Need(w, "drain");
  const int pours[3] = {Need(w, "sand"), Need(w, "water"), Need(w, "oil")};
  // Source segments 24 cells wide every 48, each primed with one of the three.
  for (int x0 = 12, i = 0; x0 + 24 <= W; x0 += 48, ++i) {
    for (int x = x0; x < x0 + 24; ++x) {
      Cell c;
      c.material = static_cast<uint8_t>(source);
      c.timer = static_cast<uint8_t>(pours[i % 3]);
      w.SetCell(x, 2, c);
    }
  }
  // Rows of slopes, steeper than anything rests on, leaning left and right by turns.
  const int rows = std::max(1, (H - 40) / 96);
  for (int r = 0; r < rows; ++r) {
    const int y0 = 40 + r * 96;
    for (int x0 = (r % 2) * 40; x0 + 60 <= W; x0 += 80) {
      for (int i = 0; i < 60; ++i) {
        const int x = r % 2 ? x0 + i : x0 + 59 - i;
        Rect(w, x, y0 + i * 2 / 3, x, y0 + i * 2 / 3 + 1, wall);
      }
    }
  }
  Rect(w, 0, H - 1, W - 1, H - 1, drain);
}

/// A world at rest: a floor of sand, a pool of water over it, walls standing in both. Where
/// the materials have wet sand, the floor's top row is wet: sand at rest beside water soaks.
void Settled(World& w) {
  const int W = w.Width(), H = w.Height();
  Rect(w, 0, H * 3 / 4, W - 1, H - 1, Need(w, "sand"));
  const int wet = w.Materials().Find("wet_sand");
  if (wet >= 0) Rect(w, 0, H * 3 / 4, W - 1, H * 3 / 4, wet);
  const int water = Need(w, "water");
  std::mt19937 rng(7);
  for (int y = H * 5 / 8; y < H * 3 / 4; ++y)
    for (int x = 0; x < W; ++x) w.SetCell(x, y, Resting(water, static_cast<int>(rng() & 0xFF)));
  const int wall = Need(w, "wall");
  for (int x = 40; x + 10 < W; x += 120) Rect(w, x, H / 2, x + 6, H - 1, wall);
}

/// Fifty 10x10 blocks of wood, concrete and glass painted with the body brush in five rows, to
/// tumble down rows of slopes onto the floor (docs/bodies.md). Without WorldDef::bodies the same
/// blocks hang where they were painted: the frozen world the bodies' cost is measured against.
void Bodies(World& w) {
  const int W = w.Width(), H = w.Height();
  const int wall = Need(w, "wall");
  const int kinds[] = {Need(w, "wood"), Need(w, "concrete"), Need(w, "glass")};
  for (int r = 0; r < 3; ++r) {
    const int y0 = H / 3 + r * H / 5;
    for (int x0 = (r % 2) * 40; x0 + 60 <= W; x0 += 120)
      for (int i = 0; i < 60; ++i) {
        const int x = r % 2 ? x0 + i : x0 + 59 - i;
        Rect(w, x, y0 + i / 2, x, y0 + i / 2 + 1, wall);
      }
  }
  Brush body;
  body.body = true, body.square = true, body.radius = 0;
  int n = 0;
  for (int r = 0; r < 5; ++r)
    for (int k = 0; k < 10; ++k, ++n) {
      const int x = W / 20 + k * W / 10 + (r % 2) * 7, y = 10 + r * 16;
      w.PaintRect(x, y, x + 9, y + 9, kinds[n % 3], body);
    }
}

/// A closed building of six rooms, walls all round, glass panes in the walls between them and
/// sand on the floors, with two charges of gunpowder in each room, beside its walls, set off at
/// the start: the air's blast waves fill the rooms, throw the sand and break the glass
/// (docs/air.md).
void Blast(World& w) {
  const int W = w.Width(), H = w.Height();
  const int wall = Need(w, "wall"), glass = Need(w, "glass"), sand = Need(w, "sand");
  const int gunpowder = Need(w, "gunpowder");
  Rect(w, 0, 0, W - 1, 3, wall), Rect(w, 0, H - 4, W - 1, H - 1, wall);
  Rect(w, 0, 0, 3, H - 1, wall), Rect(w, W - 4, 0, W - 1, H - 1, wall);
  const int floor_y = H / 2;  // two storeys
  Rect(w, 0, floor_y - 2, W - 1, floor_y + 1, wall);
  for (int i = 1; i < 3; ++i) {  // three rooms a storey, a pane in each wall between
    const int x = i * W / 3;
    Rect(w, x - 2, 0, x + 1, H - 1, wall);
    for (const int bottom : {floor_y - 3, H - 5})
      Rect(w, x - 1, bottom - H / 20 - H / 5, x, bottom - H / 20 - 1, glass);
  }
  for (const int bottom : {floor_y - 3, H - 5}) {
    for (int r = 0; r < 3; ++r) {
      const int x0 = r * W / 3 + 4, x1 = (r + 1) * W / 3 - 4;
      Rect(w, x0, bottom - H / 20, x1, bottom, sand);
      const int cy = bottom - H / 20 - 5;
      for (const int cx : {x0 + W / 20, x1 - W / 20}) {
        Rect(w, cx - 6, cy - 4, cx + 6, cy + 4, gunpowder);
        w.SetTemperature(cx, cy, 400.0f);
      }
    }
  }
}

/// The same fifty blocks, each a rigid body from the start but asleep where it was painted (with
/// WorldDef::bodies): what the bodies' tumbling costs is measured against this, the same bodies
/// in the same world, frozen. Its one step of warm-up is the one that made them.
void BodiesFrozen(World& w) {
  Bodies(w);
  w.Step();
  std::vector<BodyInfo> list = w.Bodies();
  for (BodyInfo& b : list) b.vx = b.vy = b.spin = 0.0f, b.awake = false;
  w.RestoreBodies(list);
}

/// The busy scene after its 600 steps of warm-up, its sources still pouring sand, water and oil
/// onto the slopes, with fifty 10x10 blocks of wood, concrete and glass painted with the body
/// brush in two rows across the top, under the streams: bodies tumbling in a world that is
/// doing something. Frozen, to compare, is the same with --no-bodies: the blocks hang where they
/// were painted as static cells and the streams run round them (asleep as bodies in the air,
/// they would be woken by the streams and fall).
void BodiesBusy(World& w) {
  Busy(w);
  w.Step(600);
  const int kinds[] = {Need(w, "wood"), Need(w, "concrete"), Need(w, "glass")};
  Brush body;
  body.body = true, body.square = true, body.radius = 0;
  const int W = w.Width();
  for (int n = 0; n < 50; ++n) {
    const int r = n / 25, k = n % 25;
    const int x = W / 50 + k * W / 25 + r * 10, y = 8 + r * 14;
    w.PaintRect(x, y, x + 9, y + 9, kinds[n % 3], body);
  }
}

/// The demo scene's picture, drawn at 600x600, stretched to width x height by repeating rows and
/// columns (each cell takes the colour of the pixel its centre falls on), so that every wall,
/// tank and pool of the picture is there at any size at least the picture's.
World Demo(int width, int height, const WorldDef& def) {
  const io::Image picture = io::DecodePng({kDemoPng, kDemoPngSize}, "the demo scene");
  if (width < picture.width || height < picture.height)
    throw std::invalid_argument("the demo scene is drawn at " + std::to_string(picture.width) +
                                "x" + std::to_string(picture.height) +
                                ": its size may be larger, not smaller");
  io::Image stretched(width, height);
  for (int y = 0; y < height; ++y) {
    const int64_t py = (int64_t{2} * y + 1) * picture.height / (int64_t{2} * height);
    for (int x = 0; x < width; ++x) {
      const int64_t px = (int64_t{2} * x + 1) * picture.width / (int64_t{2} * width);
      std::memcpy(&stretched.rgba[(static_cast<size_t>(y) * width + x) * 4],
                  &picture.rgba[(static_cast<size_t>(py) * picture.width + px) * 4], 4);
    }
  }
  return io::SceneFromImage(stretched, def, "the demo scene");
}

}  // namespace

const std::vector<SceneInfo>& StandardScenes() {
  static const std::vector<SceneInfo> scenes = {
      {"mix", 600, 600, 0, "top half 60 % filled with a random mix of sand and water"},
      {"sinking", 612, 384, 0, "top half sand, bottom quarter water: the sand sinks through"},
      {"busy", 600, 600, 600, "sources pour sand, water and oil onto slopes; the floor drains"},
      {"settled", 600, 600, 10, "a floor of sand under a pool of water, at rest"},
      {"bodies", 600, 600, 1, "fifty blocks fall as rigid bodies and tumble down slopes"},
      {"blast", 600, 600, 0, "six charges go off in the closed rooms of a building with glass"},
      {"bodies_frozen", 600, 600, 0, "the same fifty blocks as bodies, asleep in the air"},
      {"bodies_busy", 600, 600, 1, "fifty blocks fall as bodies into the busy scene's streams"},
      {"demo", 600, 600, 600,
       "the scene a player opens first (scenes/demo.png), its hut's fire under way"},
  };
  return scenes;
}

const SceneInfo* FindScene(const std::string& name) {
  for (const SceneInfo& s : StandardScenes())
    if (s.name == name) return &s;
  return nullptr;
}

World MakeScene(const std::string& name, int width, int height, const WorldDef& def) {
  WorldDef d = def;
  d.width = width;
  d.height = height;
  if (name == "demo") return Demo(width, height, d);
  World w(d);
  if (name == "mix")
    Mix(w);
  else if (name == "sinking")
    Sinking(w);
  else if (name == "busy")
    Busy(w);
  else if (name == "settled")
    Settled(w);
  else if (name == "bodies")
    Bodies(w);
  else if (name == "blast")
    Blast(w);
  else if (name == "bodies_frozen")
    BodiesFrozen(w);
  else if (name == "bodies_busy")
    BodiesBusy(w);
  else
    throw std::invalid_argument("unknown scene " + name);
  return w;
}

namespace {

/// One chunk's state in one word, and its moving particles.
struct ChunkSurvey {
  uint64_t hash = 0;
  int64_t moving = 0;
};

/// Surveys every chunk. Each cell and its temperature are folded in as one word by an xor and
/// a multiply by an odd number, a bijection: a chunk in which one cell changed always hashes
/// differently.
void Survey(const World& world, const std::array<bool, 256>& moving,
            std::vector<ChunkSurvey>& out) {
  const int cw = (world.Width() + kChunkSize - 1) / kChunkSize;
  const int ch = (world.Height() + kChunkSize - 1) / kChunkSize;
  out.assign(static_cast<size_t>(cw) * ch, ChunkSurvey{0xcbf29ce484222325ULL, 0});
  const CellView cells = world.Cells();
  const TemperatureView temps = world.Temperatures();
  for (int y = 0; y < world.Height(); ++y) {
    const std::span<const Cell> row = cells.Row(y);
    const std::span<const float> heat = temps.Row(y);
    ChunkSurvey* chunks = &out[static_cast<size_t>(y / kChunkSize) * cw];
    for (int x = 0; x < world.Width(); ++x) {
      uint32_t c = 0, t = 0;
      std::memcpy(&c, &row[static_cast<size_t>(x)], sizeof c);
      std::memcpy(&t, &heat[static_cast<size_t>(x)], sizeof t);
      ChunkSurvey& k = chunks[x / kChunkSize];
      k.hash = (k.hash ^ (uint64_t{c} << 32 | t)) * 0x100000001b3ULL;
      k.moving += moving[row[static_cast<size_t>(x)].material];
    }
  }
}

}  // namespace

ParticleUpdates StepCounted(World& world, int steps) {
  std::array<bool, 256> moving{};
  for (int id = 0; id < world.Materials().Size(); ++id) {
    const Kind k = world.Materials().Def(id).kind;
    moving[static_cast<size_t>(id)] = k != Kind::kEmpty && k != Kind::kStatic;
  }
  std::vector<ChunkSurvey> before, after;
  Survey(world, moving, before);
  int64_t now = 0;
  for (const ChunkSurvey& k : before) now += k.moving;
  ParticleUpdates r;
  double moving_sum = 0;
  for (int i = 0; i < steps; ++i) {
    moving_sum += static_cast<double>(now);
    world.Step();
    // A step that updated no chunk changed nothing: the survey still holds.
    if (world.LastStepStats().chunks_awake == 0) continue;
    Survey(world, moving, after);
    now = 0;
    for (size_t k = 0; k < after.size(); ++k) {
      if (after[k].hash != before[k].hash) r.updates += before[k].moving;
      now += after[k].moving;
    }
    std::swap(before, after);
  }
  r.particles = steps > 0 ? moving_sum / steps : static_cast<double>(now);
  return r;
}

NaiveWorld::NaiveWorld(const World& world)
    : w_(world.Width()), h_(world.Height()), cells_(static_cast<size_t>(w_) * h_, kEmpty) {
  CellView view = world.Cells();
  for (int y = 0; y < h_; ++y)
    for (int x = 0; x < w_; ++x) {
      switch (world.Materials().Def(view.At(x, y).material).kind) {
        case Kind::kStatic:
          At(x, y) = kWall;
          break;
        case Kind::kPowder:
          At(x, y) = kSolid;
          break;
        case Kind::kLiquid:
          At(x, y) = kLiquid;
          break;
        default:
          break;
      }
    }
}

uint32_t NaiveWorld::Random() {
  rng_ ^= rng_ << 13;
  rng_ ^= rng_ >> 17;
  rng_ ^= rng_ << 5;
  return rng_;
}

void NaiveWorld::UpdateSolid(int x, int y) {
  if (y + 1 >= h_) return;
  uint8_t& below = At(x, y + 1);
  if (below == kEmpty || below == kLiquid) {
    std::swap(At(x, y), below);
  } else if (Free(x - 1, y + 1)) {
    std::swap(At(x, y), At(x - 1, y + 1));
  } else if (Free(x + 1, y + 1)) {
    std::swap(At(x, y), At(x + 1, y + 1));
  }
}

void NaiveWorld::UpdateLiquid(int x, int y) {
  if (Free(x, y + 1)) {
    std::swap(At(x, y), At(x, y + 1));
  } else if (Free(x - 1, y + 1)) {
    std::swap(At(x, y), At(x - 1, y + 1));
  } else if (Free(x + 1, y + 1)) {
    std::swap(At(x, y), At(x + 1, y + 1));
  } else {
    const int dx = (Random() & 1) ? 1 : -1;
    if (Free(x + dx, y)) std::swap(At(x, y), At(x + dx, y));
  }
}

void NaiveWorld::Step() {
  for (int y = 0; y < h_; ++y)
    for (int x = 0; x < w_; ++x) {
      const uint8_t c = At(x, y);
      if (c == kSolid)
        UpdateSolid(x, y);
      else if (c == kLiquid)
        UpdateLiquid(x, y);
    }
}

}  // namespace sandfall::bench
