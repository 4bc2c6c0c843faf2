// The C API over the engine, render and io layers: handles, and every exception turned into a
// status and a message at this edge.
#include "sandfall/sandfall.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <exception>
#include <memory>
#include <new>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "sandfall/creation.h"
#include "sandfall/engine.h"
#include "sandfall/game.h"
#include "sandfall/io.h"
#include "sandfall/keymap.h"
#include "sandfall/link.h"
#include "sandfall/render.h"
#include "sandfall/replay.h"
#include "sandfall/save.h"

struct sf_materials {
  std::shared_ptr<const sandfall::MaterialTable> table;
};

struct sf_world {
  sf_world(sandfall::World w, bool with_bodies)
      : own(std::make_unique<sandfall::World>(std::move(w))),
        materials{own->MaterialsPtr()},
        bodies(with_bodies),
        made_at(own->StepCount()) {}
  /// A view of a game's world, whichever world the game has at the time.
  explicit sf_world(sandfall::game::Game& g)
      : game(&g), materials{g.table}, bodies(g.options.bodies) {}
  sandfall::World& W() const { return game ? *game->world : *own; }
  std::unique_ptr<sandfall::World> own;  // null in a game's view
  sandfall::game::Game* game = nullptr;  // the game whose world this is
  mutable sf_materials materials;
  bool bodies;  // made with WorldDef::bodies
  sandfall::io::History history;
  std::unique_ptr<sandfall::io::ReplayPlayer> player;
  std::vector<uint8_t> pixels;
  std::string text;        // the last string handed out
  int bodies_refused = 0;  // in the last sf_world_step (StepStats::bodies_refused, summed)
  uint64_t made_at = 0;    // its step count when made or loaded (a save's own)
};

struct sf_buffer {
  std::vector<uint8_t> bytes;
};

struct sf_game {
  sf_game(std::unique_ptr<sandfall::World> w, const sandfall::game::GameOptions& o)
      : game(std::move(w), o), view(game) {}
  sandfall::game::Game game;
  sf_world view;     // the game's world, for drawing and reading
  std::string text;  // the last string handed out
};

struct sf_replay {
  sandfall::io::Replay replay;
  std::string name;                                      // for messages
  std::shared_ptr<const sandfall::MaterialTable> table;  // its names were read with
};

namespace {

using sandfall::io::Error;

// A plain array, not a std::string: a thread_local with a destructor has it registered when the
// thread first uses it, which takes memory, and a first failure for want of memory would abort.
thread_local char last_error[2048];

sf_status Fail(sf_status status, const std::string& message) {
  const size_t n = std::min(message.size(), sizeof last_error - 1);
  std::memcpy(last_error, message.data(), n);
  last_error[n] = '\0';
  return status;
}

// Runs `body`, turning whatever it throws into a status and a message: bad input from io and
// the engine's checks is the caller's to fix; anything else is the system's.
template <typename Body>
sf_status Guard(Body&& body) {
  try {
    body();
    return SF_OK;
  } catch (const Error& e) {
    return Fail(e.kind == Error::Kind::kInput ? SF_ERROR_INPUT : SF_ERROR_SYSTEM, e.what());
  } catch (const sandfall::MaterialError& e) {
    return Fail(SF_ERROR_INPUT, e.what());
  } catch (const std::invalid_argument& e) {
    return Fail(SF_ERROR_INPUT, e.what());
  } catch (const std::bad_alloc&) {
    return Fail(SF_ERROR_SYSTEM, "out of memory");
  } catch (const std::exception& e) {
    return Fail(SF_ERROR_SYSTEM, e.what());
  }
}

// The string `make` gives, kept in the world until the next call on it; "" if making it fails
// (sf_last_error says why).
template <typename Make>
const char* Text(sf_world* w, Make&& make) {
  if (Guard([&] { w->text = make(); }) != SF_OK) {
    w->text.clear();
    return "";
  }
  return w->text.c_str();
}

sf_status NeedOut(const void* out, const char* what) {
  if (out == nullptr) return Fail(SF_ERROR_INPUT, std::string(what) + ": no place for the result");
  return SF_OK;
}

std::string NameOr(const char* name, const char* otherwise) {
  return name != nullptr && name[0] != '\0' ? name : otherwise;
}

// Marks a def begun from sf_default_world_def: one that was not is refused, rather than read as
// whatever its memory held (as Box2D's b2_secretCookie does).
constexpr int kWorldDefMade = 0x5f646566;

// The engine's defaults as worlds are made here: on the caller's thread alone, under `materials`
// (the built-in ones for NULL).
sandfall::WorldDef BaseDef(const sf_materials* materials) {
  sandfall::WorldDef def = sandfall::DefaultWorldDef();
  def.threads = 1;
  def.materials = materials != nullptr ? materials->table : sandfall::io::DefaultMaterials();
  return def;
}

// The engine's WorldDef from the caller's; fails on one that is missing or not begun from
// sf_default_world_def.
sf_status ToDef(const sf_materials* materials, const sf_world_def* in, sandfall::WorldDef& out) {
  if (in == nullptr) return Fail(SF_ERROR_INPUT, "world: no sf_world_def");
  if (in->internal_value != kWorldDefMade)
    return Fail(SF_ERROR_INPUT,
                "world: the sf_world_def was not begun from sf_default_world_def()");
  out = BaseDef(materials);
  out.width = in->width;
  out.height = in->height;
  out.seed = in->seed;
  out.bodies = in->bodies != 0;
  return SF_OK;
}

// Whether a world may be made of this size; fails if not, naming `name` and saying it is no
// `kind` size ("world", "scene") of so many `units` ("cells", "pixels") a side.
sf_status CheckSize(const std::string& name, const sandfall::WorldDef& def, const char* kind,
                    const char* units) {
  if (def.width >= 1 && def.height >= 1 && def.width <= sandfall::kMaxWorldSide &&
      def.height <= sandfall::kMaxWorldSide)
    return SF_OK;
  return Fail(SF_ERROR_INPUT, name + ": " + std::to_string(def.width) + "x" +
                                  std::to_string(def.height) + " is no " + kind + " size (1 to " +
                                  std::to_string(sandfall::kMaxWorldSide) + " " + units +
                                  " a side)");
}

bool ValidMaterial(const sf_world* w, int material) {
  return material >= 0 && material < w->W().Materials().Size();
}

// The engine's Brush from the caller's; fails on one out of range.
sf_status ToBrush(const sf_world* w, const sf_brush* in, sandfall::Brush& out) {
  if (in == nullptr) return Fail(SF_ERROR_INPUT, "paint: no brush");
  if (in->radius < 0 || in->radius > sandfall::io::kMaxReplayRadius)
    return Fail(SF_ERROR_INPUT, "paint: brush radius " + std::to_string(in->radius) +
                                    " is not within 0 to 1024 cells");
  if (!(in->density >= 0.0f && in->density <= 1.0f))
    return Fail(SF_ERROR_INPUT, "paint: brush density must be within 0 to 1");
  if (in->only_over != -1 && !ValidMaterial(w, in->only_over))
    return Fail(SF_ERROR_INPUT,
                "paint: no material " + std::to_string(in->only_over) + " to paint over");
  if (in->direction < 0 || in->direction > 7)
    return Fail(SF_ERROR_INPUT, "paint: a fan's direction " + std::to_string(in->direction) +
                                    " is not within 0 (up) to 7 (up-left)");
  out.radius = in->radius;
  out.direction = in->direction;
  out.square = in->square != 0;
  out.density = in->density;
  out.only_over = in->only_over;
  return SF_OK;
}

sf_status CheckMaterial(const sf_world* w, int material) {
  if (ValidMaterial(w, material)) return SF_OK;
  return Fail(SF_ERROR_INPUT, "paint: no material " + std::to_string(material));
}

// One edit, done as the replay event it is, so that the page's edits undo and replay exactly
// as the window's do.
sf_status Edit(sf_world* w, const sandfall::io::ReplayEvent& e) {
  // Coordinates as far out as a replay's may go, so that the edit can be recorded and replayed,
  // and no stroke runs for billions of cells outside the world.
  constexpr int most = sandfall::io::kMaxReplayCoordinate;
  for (const auto& [name, v] : {std::pair{"x", e.x0}, {"y", e.y0}, {"x", e.x1}, {"y", e.y1}})
    if (v < -most || v > most)
      return Fail(SF_ERROR_INPUT, std::string(name) + " " + std::to_string(v) + " is not within " +
                                      std::to_string(-most) + " to " + std::to_string(most) +
                                      " cells (as far as a replay goes)");
  return Guard([&] { sandfall::io::Apply(w->W(), w->history, e); });
}

sandfall::io::ReplayEvent Event(sandfall::io::ReplayEvent::Type type) {
  sandfall::io::ReplayEvent e;
  e.type = type;
  return e;
}

using Type = sandfall::io::ReplayEvent::Type;

}  // namespace

extern "C" {

//-----------------------------------------------------------------------------
// [SECTION] Errors
//-----------------------------------------------------------------------------

const char* sf_last_error(void) {
  return last_error;
}

const char* sf_version(void) {
  return "0.1.0";
}

//-----------------------------------------------------------------------------
// [SECTION] Materials
//-----------------------------------------------------------------------------

sf_materials* sf_materials_default(void) {
  sf_materials* out = nullptr;
  Guard([&] { out = new sf_materials{sandfall::io::DefaultMaterials()}; });
  return out;
}

sf_status sf_materials_parse(const char* text, size_t size, const char* name, sf_materials** out) {
  if (sf_status s = NeedOut(out, "materials"); s != SF_OK) return s;
  *out = nullptr;
  if (text == nullptr && size > 0) return Fail(SF_ERROR_INPUT, "materials: no text");
  return Guard([&] {
    auto table = sandfall::io::ParseMaterials(std::string_view(text == nullptr ? "" : text, size),
                                              NameOr(name, "materials"));
    *out = new sf_materials{std::move(table)};
  });
}

void sf_materials_free(sf_materials* materials) {
  delete materials;
}

int sf_materials_count(const sf_materials* materials) {
  return materials != nullptr ? materials->table->Size() : 0;
}

int sf_materials_find(const sf_materials* materials, const char* name) {
  if (materials == nullptr || name == nullptr) return -1;
  return materials->table->Find(name);
}

namespace {
const sandfall::MaterialDef* DefOf(const sf_materials* materials, int id) {
  if (materials == nullptr || id < 0 || id >= materials->table->Size()) return nullptr;
  return &materials->table->Def(id);
}
}  // namespace

const char* sf_materials_name(const sf_materials* materials, int id) {
  const sandfall::MaterialDef* d = DefOf(materials, id);
  return d != nullptr ? d->name.c_str() : "";
}

const char* sf_materials_description(const sf_materials* materials, int id) {
  const sandfall::MaterialDef* d = DefOf(materials, id);
  return d != nullptr ? d->description.c_str() : "";
}

const char* sf_materials_behavior(const sf_materials* materials, int id) {
  const sandfall::MaterialDef* d = DefOf(materials, id);
  return d != nullptr ? d->behavior.c_str() : "";
}

const char* sf_materials_kind(const sf_materials* materials, int id) {
  const sandfall::MaterialDef* d = DefOf(materials, id);
  if (d == nullptr) return "";
  // Zero-ended copies of io's names, made once.
  static const std::array<std::string, 6> names = [] {
    std::array<std::string, 6> n;
    for (size_t k = 0; k < n.size(); ++k)
      n[k] = std::string(sandfall::io::KindName(static_cast<sandfall::Kind>(k)));
    return n;
  }();
  return names[static_cast<size_t>(d->kind)].c_str();
}

uint32_t sf_materials_color(const sf_materials* materials, int id) {
  const sandfall::MaterialDef* d = DefOf(materials, id);
  return d != nullptr ? d->color : 0;
}

//-----------------------------------------------------------------------------
// [SECTION] Worlds
//-----------------------------------------------------------------------------

sf_world_def sf_default_world_def(void) {
  const sandfall::WorldDef engine = sandfall::DefaultWorldDef();
  sf_world_def def{};
  def.width = engine.width;
  def.height = engine.height;
  def.seed = engine.seed;
  def.bodies = engine.bodies ? 1 : 0;
  def.internal_value = kWorldDefMade;
  return def;
}

sf_status sf_world_create(const sf_materials* materials, const sf_world_def* def, sf_world** out) {
  if (sf_status s = NeedOut(out, "world"); s != SF_OK) return s;
  *out = nullptr;
  sandfall::WorldDef d;
  if (sf_status s = ToDef(materials, def, d); s != SF_OK) return s;
  if (sf_status s = CheckSize("world", d, "world", "cells"); s != SF_OK) return s;
  return Guard([&] { *out = new sf_world(sandfall::World(d), d.bodies); });
}

sf_status sf_world_from_png(const sf_materials* materials, const uint8_t* png, size_t size,
                            const char* name, const sf_world_def* def, sf_world** out) {
  if (sf_status s = NeedOut(out, "world"); s != SF_OK) return s;
  *out = nullptr;
  sandfall::WorldDef d;
  if (sf_status s = ToDef(materials, def, d); s != SF_OK) return s;
  const std::string n = NameOr(name, "scene.png");
  if (png == nullptr && size > 0) return Fail(SF_ERROR_INPUT, n + ": no bytes");
  return Guard([&] {
    sandfall::io::Image image = sandfall::io::DecodePng({png, size}, n);
    *out = new sf_world(sandfall::io::SceneFromImage(image, d, n), d.bodies);
  });
}

sf_status sf_world_from_rgba(const sf_materials* materials, const uint8_t* rgba, const char* name,
                             const sf_world_def* def, sf_world** out) {
  if (sf_status s = NeedOut(out, "world"); s != SF_OK) return s;
  *out = nullptr;
  sandfall::WorldDef d;
  if (sf_status s = ToDef(materials, def, d); s != SF_OK) return s;
  const std::string n = NameOr(name, "scene");
  if (sf_status s = CheckSize(n, d, "scene", "pixels"); s != SF_OK) return s;
  if (rgba == nullptr) return Fail(SF_ERROR_INPUT, n + ": no pixels");
  return Guard([&] {
    sandfall::io::Image image(d.width, d.height);
    std::memcpy(image.rgba.data(), rgba, image.rgba.size());
    *out = new sf_world(sandfall::io::SceneFromImage(image, d, n), d.bodies);
  });
}

sf_status sf_world_with_materials(const sf_world* world, const sf_materials* materials,
                                  int64_t* dropped, sf_world** out) {
  if (world == nullptr) return Fail(SF_ERROR_INPUT, "no world");
  if (sf_status s = NeedOut(out, "world"); s != SF_OK) return s;
  *out = nullptr;
  if (materials == nullptr) return Fail(SF_ERROR_INPUT, "world: no materials table");
  return Guard([&] {
    int64_t n = 0;
    sandfall::WorldDef def = BaseDef(materials);
    def.seed = world->W().Seed();
    def.bodies = world->bodies;  // the same world, with or without bodies as it was
    *out = new sf_world(sandfall::io::WithMaterials(world->W(), def, &n), def.bodies);
    if (dropped != nullptr) *dropped = n;
  });
}

void sf_world_free(sf_world* world) {
  if (world != nullptr && world->game != nullptr) return;  // a game's world goes with the game
  delete world;
}

int sf_world_bodies(const sf_world* world) {
  if (world == nullptr) return 0;
  return (world->game ? world->game->options.bodies : world->bodies) ? 1 : 0;
}

int sf_world_body_count(const sf_world* world) {
  if (world == nullptr) return 0;
  int n = -1;
  Guard([&] { n = static_cast<int>(world->W().Bodies().size()); });
  return n;
}

const sf_materials* sf_world_materials(const sf_world* world) {
  if (world == nullptr) return nullptr;
  world->materials.table = world->W().MaterialsPtr();  // a game's world may be another by now
  return &world->materials;
}
int sf_world_width(const sf_world* world) {
  if (world == nullptr) return 0;
  return world->W().Width();
}
int sf_world_height(const sf_world* world) {
  if (world == nullptr) return 0;
  return world->W().Height();
}
uint64_t sf_world_seed(const sf_world* world) {
  if (world == nullptr) return 0;
  return world->W().Seed();
}
uint64_t sf_world_steps(const sf_world* world) {
  if (world == nullptr) return 0;
  return world->W().StepCount();
}

sf_status sf_world_step(sf_world* world, int steps) {
  if (world == nullptr) return Fail(SF_ERROR_INPUT, "no world");
  world->bodies_refused = 0;
  return Guard([&] {
    for (int i = 0; i < steps; ++i) {
      if (world->player) world->player->ApplyDue(world->W(), world->history);
      world->W().Step();
      world->bodies_refused += world->W().LastStepStats().bodies_refused;
    }
    // Events due at the step just reached show at once, as at the end of a replay.
    if (world->player) world->player->ApplyDue(world->W(), world->history);
  });
}

const char* sf_world_step_note(sf_world* world) {
  if (world == nullptr) return "";
  return Text(world, [&] {
    return world->bodies_refused > 0
               ? sandfall::io::BodiesRefused(world->W(), world->bodies_refused)
               : std::string();
  });
}

//-----------------------------------------------------------------------------
// [SECTION] Painting and history
//-----------------------------------------------------------------------------

void sf_world_begin_stroke(sf_world* world) {
  if (world == nullptr) return;
  Edit(world, Event(Type::kBegin));
}

namespace {

// A line of material from (x0, y0) to (x1, y1): painted (kLine) or one loose body (kBody).
sf_status Stroke(sf_world* world, Type type, int x0, int y0, int x1, int y1, int material,
                 const sf_brush* brush) {
  if (world == nullptr) return Fail(SF_ERROR_INPUT, "no world");
  sandfall::io::ReplayEvent e = Event(type);
  if (sf_status s = CheckMaterial(world, material); s != SF_OK) return s;
  if (sf_status s = ToBrush(world, brush, e.brush); s != SF_OK) return s;
  e.material = material;
  e.x0 = x0, e.y0 = y0, e.x1 = x1, e.y1 = y1;
  return Edit(world, e);
}

}  // namespace

sf_status sf_world_line(sf_world* world, int x0, int y0, int x1, int y1, int material,
                        const sf_brush* brush) {
  return Stroke(world, Type::kLine, x0, y0, x1, y1, material, brush);
}

sf_status sf_world_body(sf_world* world, int x0, int y0, int x1, int y1, int material,
                        const sf_brush* brush) {
  return Stroke(world, Type::kBody, x0, y0, x1, y1, material, brush);
}

sf_status sf_world_rect(sf_world* world, int x0, int y0, int x1, int y1, int material,
                        const sf_brush* brush) {
  if (world == nullptr) return Fail(SF_ERROR_INPUT, "no world");
  sandfall::io::ReplayEvent e = Event(Type::kRect);
  if (sf_status s = CheckMaterial(world, material); s != SF_OK) return s;
  if (sf_status s = ToBrush(world, brush, e.brush); s != SF_OK) return s;
  e.material = material;
  e.x0 = x0, e.y0 = y0, e.x1 = x1, e.y1 = y1;
  return Edit(world, e);
}

sf_status sf_world_blow(sf_world* world, int x0, int y0, int x1, int y1, float wind_x, float wind_y,
                        int radius) {
  if (world == nullptr) return Fail(SF_ERROR_INPUT, "no world");
  const float most = sandfall::io::kMaxReplayWind;
  if (!(wind_x >= -most && wind_x <= most && wind_y >= -most && wind_y <= most))
    return Fail(SF_ERROR_INPUT, "blow: a wind is -16 to 16 cells per step each way");
  if (radius < 0 || radius > sandfall::io::kMaxReplayRadius)
    return Fail(SF_ERROR_INPUT,
                "blow: radius " + std::to_string(radius) + " is not within 0 to 1024 cells");
  sandfall::io::ReplayEvent e = Event(Type::kBlow);
  e.x0 = x0, e.y0 = y0, e.x1 = x1, e.y1 = y1;
  e.wind_x = wind_x, e.wind_y = wind_y;
  e.brush.radius = radius;
  return Edit(world, e);
}

sf_status sf_world_spark(sf_world* world, int x0, int y0, int x1, int y1, const sf_brush* brush) {
  if (world == nullptr) return Fail(SF_ERROR_INPUT, "no world");
  sandfall::io::ReplayEvent e = Event(Type::kSpark);
  if (sf_status s = ToBrush(world, brush, e.brush); s != SF_OK) return s;
  e.x0 = x0, e.y0 = y0, e.x1 = x1, e.y1 = y1;
  return Edit(world, e);
}

sf_status sf_world_fill(sf_world* world, int x, int y, int material) {
  if (world == nullptr) return Fail(SF_ERROR_INPUT, "no world");
  sandfall::io::ReplayEvent e = Event(Type::kFill);
  if (sf_status s = CheckMaterial(world, material); s != SF_OK) return s;
  e.material = material;
  e.x0 = x, e.y0 = y;
  return Edit(world, e);
}

void sf_world_clear(sf_world* world) {
  if (world == nullptr) return;
  Edit(world, Event(Type::kClear));
}

int sf_world_undo(sf_world* world) {
  if (world == nullptr) return 0;
  const int before = world->history.UndoSteps();
  Edit(world, Event(Type::kUndo));
  return world->history.UndoSteps() < before ? 1 : 0;
}

int sf_world_redo(sf_world* world) {
  if (world == nullptr) return 0;
  const int before = world->history.RedoSteps();
  Edit(world, Event(Type::kRedo));
  return world->history.RedoSteps() < before ? 1 : 0;
}

int sf_world_undo_steps(const sf_world* world) {
  if (world == nullptr) return 0;
  return world->history.UndoSteps();
}
int sf_world_redo_steps(const sf_world* world) {
  if (world == nullptr) return 0;
  return world->history.RedoSteps();
}

//-----------------------------------------------------------------------------
// [SECTION] Pixels and figures
//-----------------------------------------------------------------------------

namespace {

/// Draws `view` into the world's pixels; false for no such view.
bool Draw(sf_world* world, int view) {
  const sandfall::World& w = world->W();
  world->pixels.resize(static_cast<size_t>(w.Width()) * w.Height() * 4);
  switch (view) {
    case SF_VIEW_MATERIALS:
      sandfall::render::Render(w, world->pixels);
      break;
    case SF_VIEW_HEAT: {
      sandfall::render::RenderOptions options;
      options.view = sandfall::render::View::kHeat;
      sandfall::render::Render(w, world->pixels, options);
      break;
    }
    case SF_VIEW_SCENE:
      world->pixels = sandfall::io::SceneImage(w).rgba;
      break;
    case SF_VIEW_AIR:
    case SF_VIEW_ELECTRIC: {
      sandfall::render::RenderOptions options;
      options.view =
          view == SF_VIEW_AIR ? sandfall::render::View::kAir : sandfall::render::View::kElectric;
      sandfall::render::Render(w, world->pixels, options);
      break;
    }
    default:
      return false;
  }
  return true;
}

}  // namespace

const uint8_t* sf_world_render(sf_world* world, int view) {
  if (world == nullptr) return nullptr;
  bool drawn = false;
  if (Guard([&] { drawn = Draw(world, view); }) != SF_OK) return nullptr;
  if (!drawn) {
    Fail(SF_ERROR_INPUT, "render: " + std::to_string(view) + " is no view");
    return nullptr;
  }
  return world->pixels.data();
}

sf_status sf_render_legend(int view, int width, uint8_t* out) {
  static_assert(SF_LEGEND_ROWS == sandfall::render::kLegendRows);
  if (out == nullptr) return Fail(SF_ERROR_INPUT, "legend: no buffer");
  if (view != SF_VIEW_HEAT && view != SF_VIEW_AIR)
    return Fail(SF_ERROR_INPUT, "legend: view " + std::to_string(view) + " has none");
  if (width < 16 || width > sandfall::kMaxWorldSide)
    return Fail(SF_ERROR_INPUT,
                "legend: a width is 16 to 8192 pixels, not " + std::to_string(width));
  const auto v =
      view == SF_VIEW_HEAT ? sandfall::render::View::kHeat : sandfall::render::View::kAir;
  return Guard([&] {
    sandfall::render::RenderLegend(v, width,
                                   std::span(out, static_cast<size_t>(width) * SF_LEGEND_ROWS * 4));
  });
}

int sf_world_material_at(const sf_world* world, int x, int y) {
  if (world == nullptr) return -1;
  return world->W().Inside(x, y) ? world->W().At(x, y).material : -1;
}

float sf_world_temperature_at(const sf_world* world, int x, int y) {
  if (world == nullptr) return 0;
  return world->W().Inside(x, y) ? world->W().SensedTemperature(x, y) : 0.0f;
}

float sf_world_pressure_at(const sf_world* world, int x, int y) {
  if (world == nullptr || !world->W().Inside(x, y)) return 0;
  return world->W().AirAt(x, y).pressure;
}

float sf_world_wind_at(const sf_world* world, int x, int y, int axis) {
  if (world == nullptr || !world->W().Inside(x, y)) return 0;
  const sandfall::AirSample a = world->W().AirAt(x, y);
  return axis == 0 ? a.wind_x : axis == 1 ? a.wind_y : 0.0f;
}

int sf_world_charge_at(const sf_world* world, int x, int y) {
  if (world == nullptr || !world->W().Inside(x, y)) return -1;
  switch (world->W().ChargeAt(x, y)) {
    case sandfall::Charge::kPulse:
      return 1;
    case sandfall::Charge::kResting:
      return 2;
    case sandfall::Charge::kNone:
      break;
  }
  return 0;
}

int64_t sf_world_count(const sf_world* world, int id) {
  if (world == nullptr) return 0;
  if (!ValidMaterial(world, id)) return 0;
  int64_t n = -1;
  Guard([&] { n = world->W().Counts()[static_cast<size_t>(id)]; });
  return n;
}

int64_t sf_world_particles(const sf_world* world) {
  if (world == nullptr) return 0;
  return world->W().Particles();
}

uint64_t sf_world_hash(const sf_world* world) {
  if (world == nullptr) return 0;
  return world->W().Hash();
}

const char* sf_world_hash_hex(sf_world* world) {
  if (world == nullptr) return "";
  return Text(world, [&] { return sandfall::io::HashHex(world->W().Hash()); });
}

const char* sf_world_stats_json(sf_world* world) {
  if (world == nullptr) return "";
  return Text(world, [&] { return sandfall::io::StatsJson(world->W()); });
}

//-----------------------------------------------------------------------------
// [SECTION] Save files
//-----------------------------------------------------------------------------

const uint8_t* sf_buffer_data(const sf_buffer* buffer) {
  if (buffer == nullptr) return nullptr;
  return buffer->bytes.data();
}
size_t sf_buffer_size(const sf_buffer* buffer) {
  if (buffer == nullptr) return 0;
  return buffer->bytes.size();
}
void sf_buffer_free(sf_buffer* buffer) {
  delete buffer;
}

sf_status sf_world_save(const sf_world* world, sf_buffer** out) {
  if (world == nullptr) return Fail(SF_ERROR_INPUT, "no world");
  if (sf_status s = NeedOut(out, "save"); s != SF_OK) return s;
  *out = nullptr;
  return Guard([&] { *out = new sf_buffer{sandfall::io::EncodeWorld(world->W())}; });
}

sf_status sf_world_load(const sf_materials* materials, const uint8_t* bytes, size_t size,
                        const char* name, const sf_world_def* def, sf_world** out) {
  if (sf_status s = NeedOut(out, "world"); s != SF_OK) return s;
  *out = nullptr;
  sandfall::WorldDef d;
  if (sf_status s = ToDef(materials, def, d); s != SF_OK) return s;
  const std::string n = NameOr(name, "world.sand");
  if (bytes == nullptr && size > 0) return Fail(SF_ERROR_INPUT, n + ": no bytes");
  return Guard([&] {
    *out = new sf_world(sandfall::io::DecodeWorld({bytes, size}, n, d), d.bodies);
  });
}

int sf_is_save(const uint8_t* bytes, size_t size) {
  return bytes != nullptr && size >= sizeof sandfall::io::kSaveMagic &&
         std::memcmp(bytes, sandfall::io::kSaveMagic, sizeof sandfall::io::kSaveMagic) == 0;
}

sf_status sf_world_creation(const sf_world* world, const uint8_t* picture, size_t size,
                            const char* title, sf_buffer** out) {
  if (world == nullptr) return Fail(SF_ERROR_INPUT, "no world");
  if (sf_status s = NeedOut(out, "creation"); s != SF_OK) return s;
  *out = nullptr;
  if (picture == nullptr && size > 0) return Fail(SF_ERROR_INPUT, "creation: no picture bytes");
  return Guard([&] {
    std::vector<uint8_t> drawn;
    if (picture == nullptr) {
      sandfall::io::Image image(world->W().Width(), world->W().Height());
      sandfall::render::Render(world->W(), image.rgba);
      drawn = sandfall::io::EncodePng(image);
    }
    const std::span<const uint8_t> png =
        picture ? std::span<const uint8_t>(picture, size) : std::span<const uint8_t>(drawn);
    *out = new sf_buffer{sandfall::io::EncodeCreation(png, world->W(), {title ? title : "", ""})};
  });
}

sf_status sf_world_from_creation(const sf_materials* materials, const uint8_t* png, size_t size,
                                 const char* name, const sf_world_def* def, sf_world** out) {
  if (sf_status s = NeedOut(out, "world"); s != SF_OK) return s;
  *out = nullptr;
  sandfall::WorldDef d;
  if (sf_status s = ToDef(materials, def, d); s != SF_OK) return s;
  const std::string n = NameOr(name, "creation.png");
  if (png == nullptr && size > 0) return Fail(SF_ERROR_INPUT, n + ": no bytes");
  return Guard([&] {
    sandfall::io::LoadOptions load;
    load.creation_materials = materials == nullptr;
    *out = new sf_world(sandfall::io::DecodeCreation({png, size}, n, d, load), d.bodies);
  });
}

int sf_is_creation(const uint8_t* bytes, size_t size) {
  if (bytes == nullptr) return 0;
  try {
    return sandfall::io::FindCreation({bytes, size}, "creation.png").has_value();
  } catch (const std::exception&) {
    return 1;  // one, but damaged or stripped: opening it says how
  }
}

sf_status sf_world_link(const sf_world* world, sf_buffer** out) {
  if (world == nullptr) return Fail(SF_ERROR_INPUT, "no world");
  if (sf_status s = NeedOut(out, "link"); s != SF_OK) return s;
  *out = nullptr;
  return Guard([&] {
    const std::string text = sandfall::io::EncodeLink(world->W());
    *out = new sf_buffer{std::vector<uint8_t>(text.begin(), text.end())};
  });
}

sf_status sf_world_from_link(const sf_materials* materials, const char* text, size_t size,
                             const char* name, const sf_world_def* def, sf_world** out) {
  if (sf_status s = NeedOut(out, "world"); s != SF_OK) return s;
  *out = nullptr;
  sandfall::WorldDef d;
  if (sf_status s = ToDef(materials, def, d); s != SF_OK) return s;
  const std::string n = NameOr(name, "link");
  if (text == nullptr && size > 0) return Fail(SF_ERROR_INPUT, n + ": no text");
  return Guard([&] {
    *out = new sf_world(sandfall::io::DecodeLink({text, size}, n, d), d.bodies);
  });
}

//-----------------------------------------------------------------------------
// [SECTION] Replays
//-----------------------------------------------------------------------------

sf_status sf_replay_parse(const sf_materials* materials, const char* text, size_t size,
                          const char* name, sf_replay** out) {
  if (sf_status s = NeedOut(out, "replay"); s != SF_OK) return s;
  *out = nullptr;
  const std::string n = NameOr(name, "replay");
  if (text == nullptr && size > 0) return Fail(SF_ERROR_INPUT, n + ": no text");
  if (size > sandfall::io::kMaxReplayBytes)
    return Fail(SF_ERROR_INPUT, n + ": larger than a replay can be (64 MiB)");
  return Guard([&] {
    auto table = materials != nullptr ? materials->table : sandfall::io::DefaultMaterials();
    *out = new sf_replay{
        sandfall::io::ParseReplay(std::string_view(text == nullptr ? "" : text, size), n, *table),
        n, table};
  });
}

void sf_replay_free(sf_replay* replay) {
  delete replay;
}
const char* sf_replay_scene(const sf_replay* replay) {
  if (replay == nullptr) return "";
  return replay->replay.scene.c_str();
}
int sf_replay_width(const sf_replay* replay) {
  if (replay == nullptr) return 0;
  return replay->replay.width;
}
int sf_replay_height(const sf_replay* replay) {
  if (replay == nullptr) return 0;
  return replay->replay.height;
}
uint64_t sf_replay_seed(const sf_replay* replay) {
  if (replay == nullptr) return 0;
  return replay->replay.seed;
}
uint64_t sf_replay_end(const sf_replay* replay) {
  if (replay == nullptr) return 0;
  return replay->replay.end;
}

sf_status sf_replay_start(const sf_replay* replay, const sf_world* scene, const sf_world_def* def,
                          sf_world** out) {
  if (replay == nullptr) return Fail(SF_ERROR_INPUT, "no replay");
  if (sf_status s = NeedOut(out, "replay"); s != SF_OK) return s;
  *out = nullptr;
  sandfall::WorldDef d;
  if (sf_status s = ToDef(nullptr, def, d); s != SF_OK) return s;
  const sandfall::io::Replay& r = replay->replay;
  if (!r.scene.empty()) {
    if (scene == nullptr)
      return Fail(SF_ERROR_INPUT, "the replay begins from the scene " + r.scene + ": open it too");
    if (scene->W().StepCount() != scene->made_at)
      return Fail(SF_ERROR_INPUT, r.scene + ": the replay's scene must not have been stepped " +
                                      "since it was made or loaded");
  }
  return Guard([&] {
    if (!r.scene.empty()) sandfall::io::CheckReplaySeed(r, scene->W(), replay->name);
    // The work it asks for is bounded as the command line bounds it, before anything is made.
    if (r.scene.empty())
      sandfall::io::CheckReplayWork(r, r.width, r.height, replay->name);
    else
      sandfall::io::CheckReplayWork(r, scene->W().Width(), scene->W().Height(), replay->name);
    // Under the materials the replay was read with, whose ids its events hold: a scene's world
    // is matched to them by name.
    d.seed = r.seed;
    d.materials = replay->table;
    d.bodies = r.bodies.value_or(d.bodies);
    std::unique_ptr<sf_world> w;
    if (r.scene.empty()) {
      d.width = r.width;
      d.height = r.height;
      w = std::make_unique<sf_world>(sandfall::World(d), d.bodies);
    } else {
      // A save and its load are exact: the copy goes on as the scene's world would.
      w = std::make_unique<sf_world>(
          sandfall::io::DecodeWorld(sandfall::io::EncodeWorld(scene->W()), r.scene, d), d.bodies);
    }
    w->player = std::make_unique<sandfall::io::ReplayPlayer>(r);
    w->player->ApplyDue(w->W(), w->history);
    *out = w.release();
  });
}

int sf_world_replay_done(const sf_world* world) {
  if (world == nullptr) return 1;
  return world->player == nullptr || world->player->Done(world->W()) ? 1 : 0;
}

uint64_t sf_world_replay_finish(sf_world* world) {
  if (world == nullptr) return 0;
  if (world->player == nullptr) return 0;
  const uint64_t from = world->W().StepCount();
  const uint64_t end = world->player->replay().end;
  // In chunks an int can count.
  while (world->W().StepCount() < end)
    if (sf_world_step(world, static_cast<int>(std::min<uint64_t>(end - world->W().StepCount(),
                                                                 1 << 20))) != SF_OK)
      return world->W().StepCount() - from;
  Guard([&] { world->player->ApplyDue(world->W(), world->history); });
  return world->W().StepCount() - from;
}

//-----------------------------------------------------------------------------
// [SECTION] Games
//-----------------------------------------------------------------------------

}  // extern "C"

namespace {

// The game's world from a world handle the caller gives up (freed here whatever happens): a
// replay it plays goes on, with the undo steps its events so far made.
sf_status TakeWorld(sf_world* world, std::unique_ptr<sandfall::World>& into,
                    std::unique_ptr<sandfall::io::ReplayPlayer>& player,
                    sandfall::io::History& history) {
  if (world == nullptr) return Fail(SF_ERROR_INPUT, "no world");
  if (world->game != nullptr) return Fail(SF_ERROR_INPUT, "that world is a game's already");
  std::unique_ptr<sf_world> owned(world);
  into = std::move(owned->own);
  player = std::move(owned->player);
  history = std::move(owned->history);
  return SF_OK;
}

// What a replay's world brought with it: the game plays it on, from the events already done.
void GoOnPlaying(sandfall::game::Game& g, std::unique_ptr<sandfall::io::ReplayPlayer> player,
                 sandfall::io::History history) {
  if (!player) return;
  const sandfall::io::Replay& r = player->replay();
  size_t done = 0;
  while (done < r.events.size() && r.events[done].step <= g.world->StepCount()) ++done;
  g.PlayReplay(r, done, std::move(history));
}

// A pointer's cell, kept to where a replay's coordinates may go.
int Cell(int v) {
  return std::clamp(v, -sandfall::io::kMaxReplayCoordinate, sandfall::io::kMaxReplayCoordinate);
}

template <typename Body>
sf_status OnGame(sf_game* game, Body&& body) {
  if (game == nullptr) return Fail(SF_ERROR_INPUT, "no game");
  return Guard([&] { body(game->game); });
}

const sandfall::game::KeyBinding* Binding(int index) {
  const auto map = sandfall::game::Keymap();
  if (index < 0 || static_cast<size_t>(index) >= map.size()) return nullptr;
  return &map[static_cast<size_t>(index)];
}

}  // namespace

extern "C" {

sf_status sf_game_create(sf_world* world, sf_game** out) {
  if (sf_status s = NeedOut(out, "game"); s != SF_OK) {
    if (world && !world->game) sf_world_free(world);
    return s;
  }
  *out = nullptr;
  std::unique_ptr<sandfall::World> w;
  std::unique_ptr<sandfall::io::ReplayPlayer> player;
  sandfall::io::History history;
  const bool bodies = world != nullptr && world->bodies;
  if (sf_status s = TakeWorld(world, w, player, history); s != SF_OK) return s;
  return Guard([&] {
    sandfall::game::GameOptions o;
    o.threads = 1;
    o.bodies = bodies;
    auto g = std::make_unique<sf_game>(std::move(w), o);
    GoOnPlaying(g->game, std::move(player), std::move(history));
    *out = g.release();
  });
}

void sf_game_free(sf_game* game) {
  delete game;
}

sf_world* sf_game_world(sf_game* game) {
  return game == nullptr ? nullptr : &game->view;
}

uint64_t sf_game_worlds(const sf_game* game) {
  return game == nullptr ? 0 : game->game.worlds;
}

sf_status sf_game_open_world(sf_game* game, sf_world* world, const char* name) {
  if (game == nullptr) {
    if (world && !world->game) sf_world_free(world);
    return Fail(SF_ERROR_INPUT, "no game");
  }
  std::unique_ptr<sandfall::World> w;
  std::unique_ptr<sandfall::io::ReplayPlayer> player;
  sandfall::io::History history;
  if (world == &game->view) return Fail(SF_ERROR_INPUT, "that world is the game's own");
  if (sf_status s = TakeWorld(world, w, player, history); s != SF_OK) return s;
  return OnGame(game, [&](sandfall::game::Game& g) {
    const std::string n = NameOr(name, "a world");
    g.OpenWorld(std::move(w), n);
    GoOnPlaying(g, std::move(player), std::move(history));
    g.Say("opened " + n);
  });
}

sf_status sf_game_new_world(sf_game* game, int width, int height) {
  if (game == nullptr) return Fail(SF_ERROR_INPUT, "no game");
  if (width < 1 || height < 1 || width > sandfall::kMaxWorldSide ||
      height > sandfall::kMaxWorldSide)
    return Fail(SF_ERROR_INPUT, std::to_string(width) + "x" + std::to_string(height) +
                                    " is no world size: 1 to " +
                                    std::to_string(sandfall::kMaxWorldSide) + " cells each way");
  return OnGame(game, [&](sandfall::game::Game& g) { g.NewWorld(width, height); });
}

sf_status sf_game_save(const sf_game* game, sf_buffer** out) {
  if (game == nullptr) return Fail(SF_ERROR_INPUT, "no game");
  if (sf_status s = NeedOut(out, "save"); s != SF_OK) return s;
  *out = nullptr;
  return Guard([&] {
    const sandfall::game::Game& g = game->game;
    *out = new sf_buffer{g.step_shift == 0 ? sandfall::io::EncodeWorld(*g.world)
                                           : sandfall::io::EncodeWorld(g.Shown())};
  });
}

void sf_game_set_bodies(sf_game* game, int on) {
  OnGame(game, [&](sandfall::game::Game& g) { g.SetBodies(on != 0); });
}

sf_status sf_game_set_tool(sf_game* game, const char* tool) {
  if (game == nullptr) return Fail(SF_ERROR_INPUT, "no game");
  const std::string name = NameOr(tool, "");
  if (!sandfall::game::ToolByName(name, game->game.tool))
    return Fail(SF_ERROR_INPUT, "no tool called \"" + name + "\"");
  return SF_OK;
}

const char* sf_game_tool(const sf_game* game) {
  return game == nullptr ? "" : sandfall::game::ToolName(game->game.tool);
}

void sf_game_set_material(sf_game* game, int id) {
  if (game != nullptr) game->game.Select(id);
}
int sf_game_material(const sf_game* game) {
  return game == nullptr ? 0 : game->game.material;
}
int sf_game_hotbar(const sf_game* game, int slot) {
  if (game == nullptr || slot < 0 || slot >= static_cast<int>(game->game.hotbar.size())) return 0;
  return game->game.hotbar[static_cast<size_t>(slot)];
}
void sf_game_pick(sf_game* game, int x, int y) {
  if (game != nullptr) game->game.Pick(x, y);
}
int sf_game_search(const sf_game* game, const char* text) {
  return game == nullptr ? 0 : game->game.Search(NameOr(text, ""));
}

void sf_game_set_brush(sf_game* game, int radius, int square) {
  if (game == nullptr) return;
  game->game.brush.radius = std::clamp(radius, 0, 64);
  game->game.brush.square = square != 0;
}
int sf_game_brush_radius(const sf_game* game) {
  return game == nullptr ? 0 : game->game.brush.radius;
}
int sf_game_brush_square(const sf_game* game) {
  return game != nullptr && game->game.brush.square ? 1 : 0;
}
void sf_game_set_density(sf_game* game, float density) {
  if (game != nullptr && density >= 0 && density <= 1) game->game.density = density;
}
float sf_game_density(const sf_game* game) {
  return game == nullptr ? 0 : game->game.density;
}
void sf_game_set_over(sf_game* game, int only_over) {
  if (game == nullptr || only_over >= game->game.table->Size()) return;
  using sandfall::game::Over;
  game->game.over = only_over < 0    ? Over::kAnything
                    : only_over == 0 ? Over::kEmpty
                                     : Over::kMaterial;
  game->game.over_material = std::max(0, only_over);
}
int sf_game_over(const sf_game* game) {
  if (game == nullptr) return -1;
  return game->game.StrokeBrush(0).only_over;
}
void sf_game_set_fan_direction(sf_game* game, int direction) {
  if (game != nullptr) game->game.fan_direction = ((direction % 8) + 8) % 8;
}
int sf_game_fan_direction(const sf_game* game) {
  return game == nullptr ? 0 : game->game.fan_direction;
}

sf_status sf_game_pointer_down(sf_game* game, int x, int y, int erase, int shift, double seconds) {
  return OnGame(game, [&](sandfall::game::Game& g) {
    g.PointerDown(Cell(x), Cell(y), erase != 0, shift != 0, seconds);
  });
}
sf_status sf_game_pointer_move(sf_game* game, int x, int y, double seconds) {
  return OnGame(game, [&](sandfall::game::Game& g) { g.PointerMove(Cell(x), Cell(y), seconds); });
}
sf_status sf_game_pointer_up(sf_game* game, int x, int y, double seconds) {
  return OnGame(game, [&](sandfall::game::Game& g) { g.PointerUp(Cell(x), Cell(y), seconds); });
}
sf_status sf_game_pointer_frame(sf_game* game, double seconds) {
  return OnGame(game, [&](sandfall::game::Game& g) { g.PointerFrame(seconds); });
}
void sf_game_wind_of_drag(float dx, float dy, double seconds, float* wind_x, float* wind_y) {
  float wx = 0, wy = 0;
  sandfall::game::WindOfDrag(dx, dy, seconds, wx, wy);
  if (wind_x) *wind_x = wx;
  if (wind_y) *wind_y = wy;
}

sf_status sf_game_step(sf_game* game, int steps) {
  return OnGame(game, [&](sandfall::game::Game& g) {
    for (int i = 0; i < steps && !g.ReplayDone(); ++i) g.Step();
    g.ApplyDueReplay();  // events due at the step just reached show at once
  });
}
int sf_game_paused(const sf_game* game) {
  return game != nullptr && game->game.paused ? 1 : 0;
}
void sf_game_set_paused(sf_game* game, int paused) {
  if (game != nullptr) game->game.paused = paused != 0;
}
int sf_game_take_single_steps(sf_game* game) {
  if (game == nullptr) return 0;
  return std::exchange(game->game.single_steps, 0);
}
int sf_game_muted(const sf_game* game) {
  return game != nullptr && game->game.muted ? 1 : 0;
}
uint64_t sf_game_shown_step(const sf_game* game) {
  return game == nullptr ? 0 : game->game.ShownStep();
}
int sf_game_replay_done(const sf_game* game) {
  return game == nullptr || !game->game.replaying || game->game.ReplayDone() ? 1 : 0;
}

const char* sf_game_key(sf_game* game, const char* key, int mods) {
  if (game == nullptr) return "";
  if (OnGame(game, [&](sandfall::game::Game& g) {
        game->text = g.Key(NameOr(key, ""), (mods & SF_KEY_CTRL) != 0, (mods & SF_KEY_SHIFT) != 0);
      }) != SF_OK)
    game->text.clear();
  return game->text.c_str();
}
int sf_game_undo(sf_game* game) {
  if (game == nullptr) return 0;
  const int before = game->game.UndoSteps();
  OnGame(game, [&](sandfall::game::Game& g) { g.Undo(); });
  return game->game.UndoSteps() < before ? 1 : 0;
}
int sf_game_redo(sf_game* game) {
  if (game == nullptr) return 0;
  const int before = game->game.RedoSteps();
  OnGame(game, [&](sandfall::game::Game& g) { g.Redo(); });
  return game->game.RedoSteps() < before ? 1 : 0;
}
int sf_game_undo_steps(const sf_game* game) {
  return game == nullptr ? 0 : game->game.UndoSteps();
}
int sf_game_redo_steps(const sf_game* game) {
  return game == nullptr ? 0 : game->game.RedoSteps();
}
void sf_game_clear(sf_game* game) {
  OnGame(game, [&](sandfall::game::Game& g) { g.Clear(); });
}

const char* sf_game_message(const sf_game* game) {
  return game == nullptr ? "" : game->game.message.c_str();
}
uint64_t sf_game_messages(const sf_game* game) {
  return game == nullptr ? 0 : game->game.messages;
}

int sf_keymap_count(void) {
  return static_cast<int>(sandfall::game::Keymap().size());
}
const char* sf_keymap_label(int index) {
  thread_local std::string label;  // the keys as the help writes them
  const sandfall::game::KeyBinding* b = Binding(index);
  if (b == nullptr) return "";
  label = sandfall::game::KeyLabel(*b);
  return label.c_str();
}
const char* sf_keymap_words(int index) {
  const sandfall::game::KeyBinding* b = Binding(index);
  return b == nullptr ? "" : b->words;
}
const char* sf_keymap_action(int index) {
  const sandfall::game::KeyBinding* b = Binding(index);
  return b == nullptr ? "" : b->action;
}

}  // extern "C"
