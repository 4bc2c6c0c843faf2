// The catalogue of classic experiments: each a short script of what a player would paint, and
// when, scaled to the world it is built in.
#include "experiments.h"

#include <algorithm>
#include <array>
#include <initializer_list>
#include <stdexcept>
#include <vector>

#include "sandfall/io.h"

#ifndef SANDFALL_EXPERIMENTS_DIR
#define SANDFALL_EXPERIMENTS_DIR "scenes/experiments"
#endif

namespace sandfall::experiments {
namespace {

using io::ReplayEvent;

/// What a player does to a world, written as replay events: painting with the tools, pouring
/// with the brush held still, rain from a brush swept along the top.
class Script {
 public:
  Script(const Setup& s, bool bodies = true)
      : w(s.width), h(s.height), d(s.depth), table_(io::DefaultMaterials()) {
    replay_.width = w;
    replay_.height = h;
    replay_.seed = s.seed;
    replay_.bodies = bodies;
  }
  const int w, h, d;  // the world's size and the experiment's depth

  /// A rectangle between two corners (inclusive) at `density`.
  void Rect(uint64_t step, std::string_view m, int x0, int y0, int x1, int y1,
            float density = 1.0f) {
    ReplayEvent e = Event(step, ReplayEvent::Type::kRect, m);
    e.x0 = x0, e.y0 = y0, e.x1 = x1, e.y1 = y1;
    e.brush.density = density;
    events_.push_back(e);
  }
  /// Walls of `m` round three sides of the box (x0..x1, top..bottom), `thick` cells: a tank.
  void Tank(int x0, int x1, int top, int bottom, int thick = 3, std::string_view m = "wall") {
    Rect(0, m, x0, bottom - thick + 1, x1, bottom);
    Rect(0, m, x0, top, x0 + thick - 1, bottom);
    Rect(0, m, x1 - thick + 1, top, x1, bottom);
  }
  /// A stroke of the round brush from (x0, y0) to (x1, y1), its own undo step.
  void Stroke(uint64_t step, std::string_view m, int x0, int y0, int x1, int y1, int radius,
              float density = 1.0f) {
    Begin(step);
    Line(step, m, x0, y0, x1, y1, radius, density);
  }
  /// The brush held at (x, y) from step `from` to `to`, a dab every `every` steps: pouring.
  void Pour(uint64_t from, uint64_t to, int every, std::string_view m, int x, int y, int radius,
            float density) {
    Begin(from);
    for (uint64_t s = from; s <= to; s += static_cast<uint64_t>(every))
      Line(s, m, x, y, x, y, radius, density);
  }
  /// Rain of `m` along row y from x0 to x1, from step `from` to `to`: a thin brush swept along the
  /// top every `every` steps, sprinkling `density` of the row.
  void Rain(uint64_t from, uint64_t to, int every, std::string_view m, int x0, int x1, int y,
            float density) {
    Begin(from);
    for (uint64_t s = from; s <= to; s += static_cast<uint64_t>(every))
      Line(s, m, x0, y, x1, y, 0, density);
  }
  /// A rigid body painted with the body brush at `step`: bars of `m` between the corners of each
  /// box (inclusive), all one body if they touch (a stroke's strokes of one step are one piece).
  void Body(uint64_t step, std::string_view m, std::initializer_list<std::array<int, 4>> boxes) {
    Begin(step);
    for (const auto& b : boxes)
      for (int y = b[1]; y <= b[3]; ++y) {
        ReplayEvent e = Event(step, ReplayEvent::Type::kBody, m);
        e.x0 = b[0], e.x1 = b[2], e.y0 = e.y1 = y;
        e.brush.radius = 0;
        events_.push_back(e);
      }
  }
  /// A click of the spark brush at (x, y).
  void Spark(uint64_t step, int x, int y, int radius) {
    Begin(step);
    ReplayEvent e = Event(step, ReplayEvent::Type::kSpark, "empty");
    e.x0 = e.x1 = x, e.y0 = e.y1 = y;
    e.brush.radius = radius;
    events_.push_back(e);
  }

  /// A rectangle of fans (inclusive corners) blowing `direction` (eighths of a turn clockwise
  /// from up, Brush::direction).
  void Fans(uint64_t step, int x0, int y0, int x1, int y1, int direction) {
    ReplayEvent e = Event(step, ReplayEvent::Type::kRect, "fan");
    e.x0 = x0, e.y0 = y0, e.x1 = x1, e.y1 = y1;
    e.brush.direction = direction;
    events_.push_back(e);
  }

  /// The replay, its events in the order of their steps, ending at `end`.
  io::Replay Done(uint64_t end) {
    std::stable_sort(events_.begin(), events_.end(),
                     [](const ReplayEvent& a, const ReplayEvent& b) { return a.step < b.step; });
    replay_.events = std::move(events_);
    replay_.end = std::max<uint64_t>(end, replay_.events.empty() ? 0 : replay_.events.back().step);
    return std::move(replay_);
  }

 private:
  ReplayEvent Event(uint64_t step, ReplayEvent::Type type, std::string_view m) const {
    ReplayEvent e;
    e.step = step;
    e.type = type;
    e.material = table_->Find(m);
    if (e.material < 0) throw std::invalid_argument("experiments: no material " + std::string(m));
    return e;
  }
  void Begin(uint64_t step) { events_.push_back(Event(step, ReplayEvent::Type::kBegin, "empty")); }
  void Line(uint64_t step, std::string_view m, int x0, int y0, int x1, int y1, int radius,
            float density) {
    ReplayEvent e = Event(step, ReplayEvent::Type::kLine, m);
    e.x0 = x0, e.y0 = y0, e.x1 = x1, e.y1 = y1;
    e.brush.radius = radius;
    e.brush.density = density;
    e.brush.only_over = 0;  // pouring and rain fall through the air, over nothing else
    events_.push_back(e);
  }

  std::shared_ptr<const MaterialTable> table_;
  io::Replay replay_;
  std::vector<ReplayEvent> events_;
};

// [SECTION] Fire, water and steam

io::Replay OilFireOnPond(const Setup& s) {
  Script p(s);
  const int floor = p.h - 4, top = floor - p.d;  // the pond's water: rows top..floor-1
  p.Tank(0, p.w - 1, top - 12, p.h - 1, 4);
  p.Rect(0, "water", 4, top, p.w - 5, floor - 1);
  p.Rect(0, "oil", 4, top - 2, p.w - 5, top - 1);
  p.Rect(30, "fire", p.w / 2 - 6, top - 5, p.w / 2 + 6, top - 3);
  return p.Done(3600);
}

io::Replay FloodOnBurningOil(const Setup& s) {
  Script p(s);
  const int wood = p.h - 12, oil = wood - 4;  // a wooden floor, four rows of oil on it
  p.Tank(0, p.w - 1, p.h / 4, p.h - 1, 4);
  p.Rect(0, "wood", 4, wood, p.w - 5, p.h - 5);
  p.Rect(0, "oil", 4, oil, p.w - 5, wood - 1);
  p.Rect(10, "fire", p.w / 2 - 3, oil - 2, p.w / 2 + 3, oil - 1);
  // Once it burns from wall to wall, a flood of `depth` rows of water is tipped over it.
  p.Rect(240, "water", 4, 8, p.w - 5, 8 + p.d - 1);
  return p.Done(3600);
}

io::Replay CampfireDoused(const Setup& s) {
  Script p(s);
  const int ground = p.h - 4, cx = p.w / 2;
  p.Rect(0, "wall", 0, ground, p.w - 1, p.h - 1);
  p.Rect(0, "wood", cx - 14, ground - 6, cx + 14, ground - 1);  // the logs
  p.Rect(0, "fire", cx - 14, ground - 8, cx + 14, ground - 7);
  // Water poured on the fire from a jug held over it, for three seconds.
  p.Pour(300, 480, 2, "water", cx, ground - 60, 5, 0.5f);
  return p.Done(3600);
}

io::Replay RainOnFire(const Setup& s) {
  Script p(s);
  const int ground = p.h - 4, cx = p.w / 2;
  p.Rect(0, "wall", 0, ground, p.w - 1, p.h - 1);
  p.Rect(0, "wood", cx - 15, ground - 10, cx + 15, ground - 1);
  p.Rect(0, "fire", cx - 15, ground - 12, cx + 15, ground - 11);
  // Ten seconds of heavy rain once it burns well.
  p.Rain(300, 900, 2, "water", 8, p.w - 9, 1, 0.03f);
  return p.Done(3600);
}

io::Replay PotOnHeater(const Setup& s) {
  Script p(s);
  const int cx = p.w / 2, half = std::min(30, p.w / 2 - 10), floor = p.h - 4;
  p.Rect(0, "wall", 0, floor, p.w - 1, p.h - 1);
  p.Rect(0, "heater", cx - half, floor - 2, cx + half, floor - 1);
  // A metal pot standing on the heater, `depth` rows of water in it.
  const int bottom = floor - 3, rim = bottom - p.d - 10;
  p.Tank(cx - half, cx + half, rim, bottom, 2, "metal");
  p.Rect(0, "water", cx - half + 2, bottom - 1 - p.d, cx + half - 2, bottom - 2);
  return p.Done(7200);
}

io::Replay SaltwaterBoils(const Setup& s) {
  Script p(s);
  const int cx = p.w / 2, floor = p.h - 4;
  p.Rect(0, "wall", 0, floor, p.w - 1, p.h - 1);
  // A glass basin whose floor is a heater.
  p.Tank(cx - 32, cx + 32, floor - p.d - 14, floor - 1, 2, "glass");
  p.Rect(0, "heater", cx - 30, floor - 2, cx + 30, floor - 1);
  p.Rect(0, "saltwater", cx - 30, floor - 2 - p.d, cx + 30, floor - 3);
  return p.Done(3600);
}

io::Replay DeepCharge(const Setup& s) {
  Script p(s);
  const int floor = p.h - 4, surface = floor - p.d - 24, cx = p.w / 2;
  p.Rect(0, "wall", 0, floor, p.w - 1, p.h - 1);
  p.Rect(0, "sand", 0, surface, p.w - 1, floor - 1);
  // 600 cells of gunpowder `depth` rows down, a fuse of it up to the surface, lit.
  const int charge = surface + p.d;
  p.Rect(0, "gunpowder", cx - 14, charge, cx + 15, charge + 19);
  p.Rect(0, "gunpowder", cx, surface, cx, charge - 1);
  p.Rect(30, "fire", cx - 1, surface - 2, cx + 1, surface - 1);
  return p.Done(1800);
}

io::Replay CementIntoWater(const Setup& s) {
  Script p(s);
  const int floor = p.h - 4, half = p.w / 2;
  // Two tanks: a dry one on the left, one of `depth` rows of water on the right; cement poured
  // into both from the same height.
  p.Tank(0, half - 1, floor - p.d - 20, p.h - 1, 4);
  p.Tank(half, p.w - 1, floor - p.d - 20, p.h - 1, 4);
  p.Rect(0, "water", half + 4, floor - p.d, p.w - 5, floor - 1);
  p.Pour(0, 240, 2, "cement", half / 2, 10, 3, 0.5f);
  p.Pour(0, 240, 2, "cement", half + half / 2, 10, 3, 0.5f);
  return p.Done(3600);
}

io::Replay IceInWater(const Setup& s) {
  Script p(s);
  const int floor = p.h - 4, top = floor - p.d, cx = p.w / 2;
  p.Tank(0, p.w - 1, top - 10, p.h - 1, 4);
  p.Rect(0, "water", 4, top, p.w - 5, floor - 1);
  p.Rect(0, "ice", cx - 5, top + 4, cx + 5, top + 14);  // a loose cube, held under at first
  return p.Done(3600);
}

io::Replay LavaIntoPool(const Setup& s) {
  Script p(s);
  const int floor = p.h - 4, top = floor - p.d;
  p.Tank(0, p.w - 1, top - 10, p.h - 1, 4);
  p.Rect(0, "water", 4, top, p.w - 5, floor - 1);
  p.Pour(0, 180, 2, "lava", p.w / 2, 10, 3, 0.6f);
  return p.Done(3600);
}

io::Replay SnowOnHeater(const Setup& s) {
  Script p(s);
  const int floor = p.h - 4, cx = p.w / 2;
  p.Rect(0, "wall", 0, floor, p.w - 1, p.h - 1);
  p.Rect(0, "heater", cx - 25, floor - 2, cx + 25, floor - 1);
  p.Rect(0, "snow", cx - 20, floor - 2 - p.d, cx + 20, floor - 3);
  return p.Done(3600);
}

io::Replay MethaneInASealedRoom(const Setup& s) {
  Script p(s);
  // A room of wall with a leak at its floor; two seconds of gas, then a spark.
  const int x0 = 10, x1 = p.w - 11, y0 = p.h - 10 - p.d, y1 = p.h - 10;
  p.Rect(0, "wall", x0, y0, x1, y0 + 2);
  p.Tank(x0, x1, y0, y1, 3);
  p.Pour(0, 120, 2, "methane", p.w / 2, y1 - 5, 3, 0.8f);
  // Five seconds later, once the gas has spread under the ceiling, a spark up there.
  p.Rect(300, "fire", p.w / 2 - 1, y0 + 4, p.w / 2 + 1, y0 + 6);
  return p.Done(3600);
}

io::Replay AcidInAGlassJar(const Setup& s) {
  Script p(s);
  const int floor = p.h - 4, cx = p.w / 2;
  p.Rect(0, "wall", 0, floor, p.w - 1, p.h - 1);
  p.Tank(cx - 30, cx + 30, floor - p.d - 10, floor - 1, 3, "glass");
  p.Rect(0, "stone", cx - 10, floor - 16, cx + 10, floor - 4);
  p.Pour(60, 240, 2, "acid", cx, floor - p.d - 30, 3, 0.6f);
  return p.Done(3600);
}

io::Replay BeachUnderALake(const Setup& s) {
  Script p(s);
  const int floor = p.h - 4;
  p.Tank(0, p.w - 1, floor - p.d - 20, p.h - 1, 4);
  // A beach sloping down from the left, and a lake of `depth` rows against it.
  for (int x = 4; x < p.w / 2; ++x) {
    const int top = floor - p.d - 8 + (x - 4) * (p.d + 8) / (p.w / 2 - 4);
    p.Rect(0, "sand", x, top, x, floor - 1);
  }
  p.Rect(0, "water", p.w / 2, floor - p.d, p.w - 5, floor - 1);
  return p.Done(3600);
}

io::Replay LayersSettle(const Setup& s) {
  Script p(s);
  // A jar of sand, water and oil stirred together settles in layers by density.
  const int floor = p.h - 4, cx = p.w / 2;
  p.Tank(cx - 40, cx + 40, floor - p.d - 10, floor, 3, "glass");
  p.Rect(0, "water", cx - 37, floor - p.d, cx + 37, floor - 1);
  p.Rect(0, "oil", cx - 37, floor - p.d, cx + 37, floor - 1, 0.3f);
  p.Rect(0, "sand", cx - 37, floor - p.d, cx + 37, floor - 1, 0.2f);
  return p.Done(3600);
}

io::Replay CampfireUnderARoof(const Setup& s) {
  Script p(s);
  const int floor = p.h - 4, cx = p.w / 2;
  p.Rect(0, "wall", 0, floor, p.w - 1, p.h - 1);
  // Logs lit along their top, under a wooden roof on two stone posts `depth` rows above them.
  p.Rect(0, "wood", cx - 12, floor - 5, cx + 12, floor - 1);
  p.Rect(0, "fire", cx - 12, floor - 7, cx + 12, floor - 6);
  const int roof = floor - 5 - p.d;
  p.Rect(0, "wall", cx - 40, roof + 3, cx - 37, floor - 1);
  p.Rect(0, "wall", cx + 37, roof + 3, cx + 40, floor - 1);
  p.Rect(0, "wood", cx - 40, roof, cx + 40, roof + 2);
  return p.Done(3600);
}

// [SECTION] Wind and circuits

io::Replay FansBlowSmoke(const Setup& s) {
  Script p(s);
  // Four rooms side by side, walled round, each with a bar of `depth` fans four cells thick and
  // air behind it, blowing one way, and smoke poured just in front of it: the fan on the left of
  // its room blows right, the one on the right blows left, the one on the floor blows up and the
  // one under the ceiling down.
  const int room = p.w / 4, top = 0, bottom = p.h - 1, mid = p.h / 2, half = p.d / 2;
  for (int r = 0; r < 4; ++r) {
    const int x0 = r * room, x1 = x0 + room - 1, cx = (x0 + x1) / 2;
    p.Rect(0, "wall", x0, top, x1, top + 1);
    p.Rect(0, "wall", x0, bottom - 1, x1, bottom);
    p.Rect(0, "wall", x0, top, x0 + 1, bottom);
    p.Rect(0, "wall", x1 - 1, top, x1, bottom);
    int sx = cx, sy = mid;  // where the smoke is poured
    switch (r) {
      case 0:
        p.Fans(0, x0 + 12, mid - half, x0 + 15, mid + half, 2);
        sx = x0 + 21;
        break;
      case 1:
        p.Fans(0, x1 - 15, mid - half, x1 - 12, mid + half, 6);
        sx = x1 - 21;
        break;
      case 2:
        p.Fans(0, cx - half, bottom - 15, cx + half, bottom - 12, 0);
        sy = bottom - 21;
        break;
      default:
        p.Fans(0, cx - half, top + 12, cx + half, top + 15, 4);
        sy = top + 21;
        break;
    }
    p.Pour(10, 600, 10, "smoke", sx, sy, 3, 0.5f);
  }
  return p.Done(3600);
}

io::Replay SwitchOnAndOff(const Setup& s) {
  Script p(s);
  // Battery -> copper -> switch -> copper -> lamp along row y (the lamp 20 cells, a third of a
  // second, after the switch); a cell of pscn over the switch
  // and one of nscn under it, touching nothing else. The spark brush clicks the pscn at 2 s
  // (once the battery's current has reached the switch) and 10 s (on), and the nscn at 5.5 s
  // and 25 s (off).
  const int y = p.h / 2, cx = p.w / 2, lamp = cx + 22;
  p.Rect(0, "battery", 8, y - 1, 10, y + 1);
  p.Rect(0, "copper", 11, y, cx - 2, y);
  p.Rect(0, "switch", cx - 1, y, cx + 1, y);
  p.Rect(0, "copper", cx + 2, y, lamp - 1, y);
  p.Rect(0, "lamp", lamp, y - 2, lamp + 7, y + 2);
  p.Rect(0, "pscn", cx, y - 1, cx, y - 1);
  p.Rect(0, "nscn", cx, y + 1, cx, y + 1);
  for (uint64_t on : {120, 600}) p.Spark(on, cx, y - 1, 0);
  for (uint64_t off : {330, 1500}) p.Spark(off, cx, y + 1, 0);
  return p.Done(3600);
}

// [SECTION] Rigid bodies among powders and liquids

io::Replay BridgeCutAtBothEnds(const Setup& s) {
  Script p(s);
  const int floor = p.h - 4, cx = p.w / 2, half = p.d / 2;
  p.Rect(0, "wall", 0, floor, p.w - 1, p.h - 1);
  // A wooden beam 6 thick on two wall pillars `depth` apart, cut through beside both pillars in
  // the same step: the span between them falls as one.
  const int deck = floor - 40;
  p.Rect(0, "wall", cx - half - 12, deck + 6, cx - half - 1, floor - 1);
  p.Rect(0, "wall", cx + half, deck + 6, cx + half + 11, floor - 1);
  p.Rect(0, "wood", cx - half - 12, deck, cx + half + 11, deck + 5);
  p.Rect(60, "empty", cx - half - 1, deck, cx - half - 1, deck + 5);
  p.Rect(60, "empty", cx + half, deck, cx + half, deck + 5);
  return p.Done(600);
}

io::Replay BlockThroughAPane(const Setup& s) {
  Script p(s);
  const int floor = p.h - 4, cx = p.w / 2, half = p.d / 2;
  p.Rect(0, "wall", 0, floor, p.w - 1, p.h - 1);
  // A pane of glass `depth` wide and 3 rows thick between two wall pillars, 30 rows over the
  // floor, and a 10x10 block of metal dropped onto it from 60 rows above.
  const int pane = floor - 30;
  p.Rect(0, "wall", cx - half - 4, pane, cx - half - 1, floor - 1);
  p.Rect(0, "wall", cx + half, pane, cx + half + 3, floor - 1);
  p.Rect(0, "glass", cx - half, pane, cx + half - 1, pane + 2);
  p.Body(0, "metal", {{cx - 5, pane - 70, cx + 4, pane - 61}});
  return p.Done(600);
}

constexpr std::array kCatalogue = {
    Experiment{"oil_fire_on_pond", "oil fire on a pond",
               "The oil burns on the pond's surface until it is gone; the water under it stays "
               "water.",
               240, 140, 30, OilFireOnPond},
    Experiment{"flood_on_burning_oil", "flood on burning oil",
               "A flood tipped over burning oil puts it out within seconds; the lake stays.", 200,
               160, 40, FloodOnBurningOil},
    Experiment{"campfire_doused", "campfire doused",
               "Water poured on a campfire falls through the flames and puts it out from the top.",
               160, 120, 0, CampfireDoused},
    Experiment{"rain_on_fire", "rain on a fire",
               "Ten seconds of heavy rain put a wood fire out, and it stays out.", 200, 140, 0,
               RainOnFire},
    Experiment{"pot_on_heater", "pot on a heater",
               "A pot of water on a heater boils down within two minutes; its steam rises away "
               "and gathers under the ceiling.",
               200, 200, 30, PotOnHeater},
    Experiment{"campfire_under_a_roof", "campfire under a roof",
               "A campfire sets the low wooden roof over it alight; the roof burns through and "
               "falls.",
               200, 120, 14, CampfireUnderARoof},
    Experiment{"saltwater_boils", "salt water boils",
               "Salt water on a heater boils into steam and leaves its salt; no water is lost.",
               160, 120, 20, SaltwaterBoils},
    Experiment{"deep_charge", "deep charge",
               "A big charge under deep sand heaves the ground and throws sand high above it.", 240,
               200, 30, DeepCharge},
    Experiment{"cement_into_water", "cement into water",
               "Cement poured into water sinks and spreads over the bottom, as it does on a dry "
               "floor.",
               240, 140, 50, CementIntoWater},
    Experiment{"ice_in_water", "ice cube in water",
               "A cube of ice in room-temperature water melts within a minute and chills the "
               "water round it.",
               160, 120, 40, IceInWater},
    Experiment{"lava_into_pool", "lava into a pool",
               "Lava poured into a pool hisses into steam and sets into stone on the bottom.", 200,
               140, 40, LavaIntoPool},
    Experiment{"snow_on_heater", "snow on a heater",
               "A heap of snow on a heater melts into water, which boils away.", 160, 120, 20,
               SnowOnHeater},
    Experiment{"methane_in_a_sealed_room", "methane in a sealed room",
               "Gas leaked into a sealed room rises to its ceiling and burns in one flash when "
               "lit.",
               200, 140, 80, MethaneInASealedRoom},
    Experiment{"acid_in_a_glass_jar", "acid in a glass jar",
               "Acid poured into a glass jar eats the stone in it; the jar is untouched.", 160, 140,
               50, AcidInAGlassJar},
    Experiment{"beach_under_a_lake", "beach under a lake",
               "A lake against a beach soaks the sand it touches and stays a lake.", 240, 140, 40,
               BeachUnderALake},
    Experiment{"layers_settle", "layers settle",
               "Sand, water and oil stirred together settle into layers: sand, water, oil.", 160,
               120, 60, LayersSettle},
    // [SECTION] Wind and circuits
    Experiment{"fans_blow_smoke", "fans blow smoke four ways",
               "Each fan blows the smoke in front of it the way it was painted: right, left, up "
               "and down.",
               320, 120, 30, FansBlowSmoke},
    Experiment{"switch_on_and_off", "a switch turned on and off twice",
               "A pulse from pscn turns the switch on and the lamp lights; one from nscn turns it "
               "off and the lamp goes dark; the current through it never flips it.",
               160, 60, 0, SwitchOnAndOff},
    // Rigid bodies among powders and liquids
    Experiment{"bridge_cut_at_both_ends", "bridge cut at both ends",
               "A 300-cell bridge cut at both ends falls as one piece.", 400, 120, 300,
               BridgeCutAtBothEnds},
    Experiment{"block_through_a_pane", "block through a pane",
               "A metal block dropped onto a glass pane breaks through it and lands on the floor.",
               160, 160, 40, BlockThroughAPane},
};

}  // namespace

std::span<const Experiment> Catalogue() {
  return kCatalogue;
}

const Experiment& Find(std::string_view name) {
  for (const Experiment& e : kCatalogue)
    if (e.name == name) return e;
  throw std::invalid_argument("experiments: no experiment \"" + std::string(name) + "\"");
}

Setup Filled(const Experiment& experiment, Setup setup) {
  if (setup.width == 0) setup.width = experiment.width;
  if (setup.height == 0) setup.height = experiment.height;
  if (setup.depth == 0) setup.depth = experiment.depth;
  return setup;
}

io::Replay Build(const Experiment& experiment, Setup setup) {
  return experiment.build(Filled(experiment, setup));
}

Lab::Lab(std::string_view name, Setup setup, const std::string& folder)
    : Lab(Find(name), setup, folder) {}

Lab::Lab(const Experiment& experiment, Setup setup, const std::string& folder)
    : setup_(Filled(experiment, setup)),
      world(io::ReplayWorld(
          Build(experiment, setup_),
          (folder.empty() ? std::string(SANDFALL_EXPERIMENTS_DIR) : folder) + "/experiment.replay",
          [] {
            WorldDef def = DefaultWorldDef();
            def.materials = io::DefaultMaterials();
            return def;
          }())),
      player_(Build(experiment, setup_)) {
  player_.ApplyDue(world, history_);
}

void Lab::To(uint64_t step) {
  while (world.StepCount() < step) {
    world.Step();
    player_.ApplyDue(world, history_);
  }
}

}  // namespace sandfall::experiments
