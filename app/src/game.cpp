// Game: the world, the brush, the undo history and the recording, and every action a player
// can take. Each edit is recorded as a replay event, so `sandfall run --replay` can redo it.
#include "game.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>

#include "sandfall/creation.h"
#include "sandfall/io.h"
#include "sandfall/render.h"
#include "sandfall/save.h"

namespace sandfall::app {

const char* ToolName(Tool t) {
  switch (t) {
    case Tool::kBrush:
      return "brush";
    case Tool::kLine:
      return "line";
    case Tool::kRect:
      return "rect";
    case Tool::kFill:
      return "fill";
    case Tool::kWind:
      return "wind";
    case Tool::kSpark:
      return "spark";
    case Tool::kBody:
      return "body";
  }
  return "brush";
}

void WindOfDrag(float dx, float dy, double seconds, float& wind_x, float& wind_y) {
  // At least one step's time: a drag the clock did not see take time is a quick one, not an
  // infinitely fast one.
  const float steps = static_cast<float>(std::max(seconds * 60.0, 1.0));
  wind_x = dx / steps * kWindPerDrag, wind_y = dy / steps * kWindPerDrag;
  const float speed = std::hypot(wind_x, wind_y);
  if (speed > kMaxBrushWind) wind_x *= kMaxBrushWind / speed, wind_y *= kMaxBrushWind / speed;
}

std::string ChargeText(const World& world, int x, int y) {
  if (!world.Inside(x, y)) return "";
  const MaterialDef& m = world.Materials().Def(world.At(x, y).material);
  if (m.conducts <= 0.0f) return "";
  switch (world.ChargeAt(x, y)) {
    case Charge::kPulse:
      return "pulse";
    case Charge::kResting:
      return "resting";
    case Charge::kNone:
      break;
  }
  // Only a solid's: a wire or a lamp is built to carry charge, a pool of water is not.
  return m.kind == Kind::kStatic ? "no charge" : "";
}

std::string AirText(const World& world, int x, int y) {
  if (!world.Inside(x, y)) return "";
  const AirSample a = world.AirAt(x, y);
  if (a.blocked) return "no air (a solid)";
  char buf[96];
  const float speed = std::hypot(a.wind_x, a.wind_y);
  std::snprintf(buf, sizeof buf, "pressure %+.1f, wind %.2f", static_cast<double>(a.pressure),
                static_cast<double>(speed));
  std::string text = buf;
  if (speed < 0.005f) return text;
  // The way it blows, in the eight directions a player names; y grows downward.
  const bool right = a.wind_x > 0.38f * speed, left = a.wind_x < -0.38f * speed;
  const bool down = a.wind_y > 0.38f * speed, up = a.wind_y < -0.38f * speed;
  std::string way = right ? "right" : left ? "left" : "";
  const char* vertical = down ? "down" : up ? "up" : "";
  if (*vertical) way += way.empty() ? vertical : std::string(" and ") + vertical;
  return text + " " + way;
}

const char* StateName(Kind kind) {
  switch (kind) {
    case Kind::kEmpty:
      return "empty";
    case Kind::kStatic:
      return "solid";
    case Kind::kPowder:
      return "powder";
    case Kind::kLiquid:
      return "liquid";
    case Kind::kGas:
      return "gas";
    case Kind::kFire:
      return "flame";
  }
  return "";
}

Census CountCells(const World& world) {
  Census c;
  const std::vector<int64_t> counts = world.Counts();
  const MaterialTable& t = world.Materials();
  for (int id = 1; id < t.Size() && id < static_cast<int>(counts.size()); ++id) {
    const Kind k = t.Def(id).kind;
    if (k == Kind::kStatic)
      c.fixed += counts[static_cast<size_t>(id)];
    else if (k != Kind::kEmpty)
      c.moving += counts[static_cast<size_t>(id)];
  }
  c.bodies = static_cast<int64_t>(world.Bodies().size());
  return c;
}

void Average::Add(double value, double now) {
  if (start_ < 0) start_ = now;
  sum_ += value;
  ++count_;
  if (now - start_ >= span_ || !published_) {
    value_ = sum_ / count_;
    if (now - start_ >= span_) {
      published_ = true;
      start_ = now, sum_ = 0, count_ = 0;
    }
  }
}

std::vector<int> PaletteOrder(const MaterialTable& t) {
  std::vector<int> ids;
  for (Kind k : {Kind::kPowder, Kind::kLiquid, Kind::kGas, Kind::kFire, Kind::kStatic})
    for (int id = 1; id < t.Size(); ++id)
      if (t.Def(id).kind == k) ids.push_back(id);
  return ids;
}

namespace {

// What keys 1..9 hold on a first run: a bit of everything. Names the table lacks are skipped
// and the palette's first materials take their places.
constexpr const char* kFirstHotbar[9] = {"sand", "water", "wall",   "fire",     "oil",
                                         "wood", "lava",  "cement", "gunpowder"};

}  // namespace

Game::Game(const PlayOptions& o, std::unique_ptr<World> start)
    : options(o), rate(o.rate < 0 ? 60 : o.rate), muted(o.mute) {
  table = o.materials.empty() ? io::DefaultMaterials() : io::LoadMaterials(o.materials);
  WorldDef def = DefaultWorldDef();
  def.threads = o.threads;
  def.materials = table;
  def.seed = o.seed;
  def.bodies = o.bodies;
  if (start) {
    world = std::move(start);
    table = world->MaterialsPtr();
  } else if (!o.replay.empty()) {
    replay = io::LoadReplay(o.replay, *table);
    replaying = true;
    if (replay.bodies) options.bodies = *replay.bodies;  // the worlds it opens are of its kind
    world = std::make_unique<World>(io::ReplayWorld(replay, o.replay, def));
    recording = replay;
    recording.events.clear();
  } else if (!o.scene.empty()) {
    // A creation made under a materials file of its own opens under it, unless --materials.
    io::CreationInfo carried;
    io::LoadOptions load;
    load.creation_materials = o.materials.empty();
    load.creation = &carried;
    world = std::make_unique<World>(io::LoadAny(o.scene, def, load));
    table = world->MaterialsPtr();
    materials_text_ = carried.materials_text;
    recording.scene = o.scene;
  } else {
    def.width = o.width;
    def.height = o.height;
    world = std::make_unique<World>(def);
  }
  recording.width = world->Width();
  recording.height = world->Height();
  recording.seed = world->Seed();
  recording.bodies = options.bodies;
  std::vector<std::string> first(std::begin(kFirstHotbar), std::end(kFirstHotbar));
  SetHotbar(first);
  material = hotbar[0];
  brush.radius = 6;
}

void Game::SetHotbar(const std::vector<std::string>& names) {
  std::vector<int> ids;
  for (const std::string& n : names) {
    const int id = table->Find(n);
    if (id > 0 && std::find(ids.begin(), ids.end(), id) == ids.end() && ids.size() < 9)
      ids.push_back(id);
  }
  for (int id : PaletteOrder(*table))
    if (ids.size() < 9 && std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
  hotbar.fill(0);
  // As if used in the order of the keys, 1 last: a new material takes key 9's place first.
  for (size_t i = 0; i < hotbar.size(); ++i) hotbar_used[i] = hotbar.size() - i;
  selections = hotbar.size();
  for (size_t i = 0; i < ids.size(); ++i) hotbar[i] = ids[i];
}

std::vector<std::string> Game::HotbarNames() const {
  std::vector<std::string> names;
  for (int id : hotbar)
    if (id > 0) names.push_back(table->Def(id).name);
  return names;
}

void Game::Say(const std::string& text, double seconds) {
  message = text;
  message_until = std::chrono::steady_clock::now() +
                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>(seconds));
}

bool Game::PaintsFan() const {
  return table->Def(material).behavior == "fan";
}

void Game::TurnFans(int eighths) {
  fan_direction = ((fan_direction + eighths) % 8 + 8) % 8;
  Say(std::string("fans painted blow ") + io::kDirectionNames[fan_direction] +
      " (painted over a fan, a fan turns it)");
}

Brush Game::StrokeBrush(int painted) const {
  Brush b = brush;
  b.direction = table->Def(painted).behavior == "fan" ? fan_direction : 0;
  // Powders, liquids and gases are sprinkled, so a stroke of sand looks poured; solids and
  // erasing are laid down whole.
  const Kind kind = table->Def(painted).kind;
  const bool sprinkled = painted != 0 && kind != Kind::kStatic && kind != Kind::kFire;
  b.density = sprinkled ? density : 1.0f;
  b.only_over = over == Over::kAnything ? -1 : over == Over::kEmpty ? 0 : over_material;
  return b;
}

void Game::Select(int id) {
  if (id <= 0 || id >= table->Size()) return;
  material = id;
  ++selections;
  for (size_t i = 0; i < hotbar.size(); ++i)
    if (hotbar[i] == id) {
      hotbar_used[i] = selections;
      return;
    }
  size_t oldest = 0;
  for (size_t i = 1; i < hotbar.size(); ++i)
    if (hotbar_used[i] < hotbar_used[oldest]) oldest = i;
  hotbar[oldest] = id;
  hotbar_used[oldest] = selections;
}

void Game::SelectSlot(int slot) {
  if (slot < 0 || slot >= static_cast<int>(hotbar.size())) return;
  const size_t i = static_cast<size_t>(slot);
  if (hotbar[i] <= 0) return;
  material = hotbar[i];
  hotbar_used[i] = ++selections;
}

void Game::Pick(int x, int y) {
  if (!world->Inside(x, y)) return Say("the eyedropper (i) takes the material under the mouse");
  const int id = world->At(x, y).material;
  if (id == 0) return Say("nothing to pick up here: it is empty");
  Select(id);
  Say("picked " + table->Def(id).name);
}

void Game::Apply(const io::ReplayEvent& e) {
  const size_t undo_before = static_cast<size_t>(history.UndoSteps());
  const size_t redo_before = static_cast<size_t>(history.RedoSteps());
  const uint64_t shown = ShownStep();
  io::Apply(*world, history, e);
  ++changes;
  const size_t undo_after = static_cast<size_t>(history.UndoSteps());
  const size_t redo_after = static_cast<size_t>(history.RedoSteps());
  auto show = [&](uint64_t step) {
    step_shift = static_cast<int64_t>(world->StepCount()) - static_cast<int64_t>(step);
  };
  switch (e.type) {
    case io::ReplayEvent::Type::kLine:  // parts of a stroke: its begin took the snapshot
    case io::ReplayEvent::Type::kBlow:
    case io::ReplayEvent::Type::kSpark:
    case io::ReplayEvent::Type::kBody:
      break;
    case io::ReplayEvent::Type::kUndo:
      if (undo_after < undo_before && !undo_steps_.empty()) {
        redo_steps_.push_back(shown);
        show(undo_steps_.back());
        undo_steps_.pop_back();
      }
      break;
    case io::ReplayEvent::Type::kRedo:
      if (redo_after < redo_before && !redo_steps_.empty()) {
        undo_steps_.push_back(shown);
        show(redo_steps_.back());
        redo_steps_.pop_back();
      }
      break;
    default:  // the history took a snapshot and forgot what could be redone
      if (redo_after == 0) redo_steps_.clear();
      undo_steps_.push_back(shown);
      break;
  }
  // The history drops its oldest snapshots past its bounds: drop their steps too.
  while (undo_steps_.size() > undo_after) undo_steps_.erase(undo_steps_.begin());
  while (redo_steps_.size() > redo_after) redo_steps_.erase(redo_steps_.begin());
}

void Game::ResetHistory() {
  history = io::History();
  undo_steps_.clear();
  redo_steps_.clear();
}

void Game::Record(io::ReplayEvent e) {
  e.step = world->StepCount();
  recording.events.push_back(e);
  Apply(e);
}

void Game::Edit(io::ReplayEvent::Type type, bool erase, int x0, int y0, int x1, int y1) {
  io::ReplayEvent e;
  e.type = type;
  e.material = erase ? 0 : material;
  e.x0 = x0, e.y0 = y0, e.x1 = x1, e.y1 = y1;
  e.brush = StrokeBrush(e.material);
  Record(e);
}

void Game::BeginStroke() {
  stroke_wind_x_ = stroke_wind_y_ = 0;
  Edit(io::ReplayEvent::Type::kBegin);
}

void Game::StrokeTo(int x0, int y0, int x1, int y1, bool erase) {
  Edit(io::ReplayEvent::Type::kLine, erase, x0, y0, x1, y1);
}

void Game::Rect(int x0, int y0, int x1, int y1, bool erase) {
  Edit(io::ReplayEvent::Type::kRect, erase, x0, y0, x1, y1);
}

void Game::FloodFill(int x, int y, bool erase) {
  Edit(io::ReplayEvent::Type::kFill, erase, x, y);
}

void Game::Blow(int x0, int y0, int x1, int y1, float wind_x, float wind_y) {
  io::ReplayEvent e;
  e.type = io::ReplayEvent::Type::kBlow;
  e.x0 = x0, e.y0 = y0, e.x1 = x1, e.y1 = y1;
  e.wind_x = std::clamp(wind_x, -io::kMaxReplayWind, io::kMaxReplayWind);
  e.wind_y = std::clamp(wind_y, -io::kMaxReplayWind, io::kMaxReplayWind);
  e.brush.radius = brush.radius;
  stroke_wind_x_ = e.wind_x, stroke_wind_y_ = e.wind_y;
  acted_step_ = world->StepCount();
  Record(e);
}

void Game::SparkAlong(int x0, int y0, int x1, int y1) {
  io::ReplayEvent e;
  e.type = io::ReplayEvent::Type::kSpark;
  e.x0 = x0, e.y0 = y0, e.x1 = x1, e.y1 = y1;
  e.brush.radius = brush.radius;
  e.brush.square = brush.square;
  acted_step_ = world->StepCount();
  Record(e);
}

void Game::Hold(Tool held, int x, int y) {
  if (world->StepCount() == acted_step_) return;
  if (held == Tool::kSpark) SparkAlong(x, y, x, y);
  if (held == Tool::kWind && (stroke_wind_x_ != 0 || stroke_wind_y_ != 0))
    Blow(x, y, x, y, stroke_wind_x_, stroke_wind_y_);
}

void Game::BodyStrokeTo(int x0, int y0, int x1, int y1) {
  body_stroke.push_back(Segment{x0, y0, x1, y1});
}

std::string Game::RigidNames() const {
  std::string names;
  for (int id = 1; id < table->Size(); ++id)
    if (table->Def(id).rigid) names += (names.empty() ? "" : ", ") + table->Def(id).name;
  return names.empty() ? "none in this materials file" : names;
}

void Game::DropBody() {
  if (body_stroke.empty()) return;
  // Every part is painted before the next step, which makes what they painted one piece.
  BeginStroke();
  for (const Segment& s : body_stroke)
    Edit(io::ReplayEvent::Type::kBody, false, s.x0, s.y0, s.x1, s.y1);
  body_stroke.clear();
  if (!options.bodies)
    Say("bodies are off, so this stays put: the bodies button (or play --bodies) turns them on",
        8.0);
  else if (!table->Def(material).rigid)
    Say(table->Def(material).name +
            " is not rigid and was painted as the brush paints; bodies are " + RigidNames(),
        8.0);
}

void Game::Clear() {
  Edit(io::ReplayEvent::Type::kClear);
  Say("cleared (ctrl+z brings it back)");
}

void Game::Undo() {
  if (history.UndoSteps() == 0) return Say("nothing to undo");
  Edit(io::ReplayEvent::Type::kUndo);
}

void Game::Redo() {
  if (history.RedoSteps() == 0) return Say("nothing to redo");
  Edit(io::ReplayEvent::Type::kRedo);
}

void Game::ApplyDueReplay() {
  if (!replaying) return;
  while (replay_next < replay.events.size() &&
         replay.events[replay_next].step <= world->StepCount())
    Apply(replay.events[replay_next++]);
}

void Game::Step() {
  ApplyDueReplay();
  const auto t0 = std::chrono::steady_clock::now();
  world->Step();
  const auto t1 = std::chrono::steady_clock::now();
  if (const int refused = world->LastStepStats().bodies_refused; refused > 0)
    Say(io::BodiesRefused(*world, refused), 8.0);
  step_ms.Add(std::chrono::duration<double, std::milli>(t1 - t0).count(),
              std::chrono::duration<double>(t1.time_since_epoch()).count());
}

void Game::Started() {
  step_shift = 0;
  body_stroke.clear();
  recording = io::Replay();
  recording.width = world->Width(), recording.height = world->Height();
  recording.seed = world->Seed();
  recording.bodies = options.bodies;
  ++changes;
}

WorldDef Game::NextWorldDef() const {
  WorldDef def = DefaultWorldDef();
  def.threads = options.threads;
  def.materials = table;
  def.seed = world->Seed();
  def.bodies = options.bodies;
  return def;
}

void Game::Replace(std::unique_ptr<World> next) {
  // The old world can be had back with ctrl+z if it had the same size; not while recording,
  // since a recording begins with the world it opens.
  if (next->Width() != world->Width() || next->Height() != world->Height() ||
      !options.record.empty()) {
    ResetHistory();
  } else {
    undo_steps_.push_back(ShownStep());
    history.Push(*world);
    redo_steps_.clear();
    while (undo_steps_.size() > static_cast<size_t>(history.UndoSteps()))
      undo_steps_.erase(undo_steps_.begin());
  }
  world = std::move(next);
  Started();
}

bool Game::Open(const std::string& path) {
  try {
    int64_t bodies_dropped = 0;
    io::LoadOptions load;
    load.bodies_dropped = &bodies_dropped;
    load.creation_materials = false;  // the palette's table goes on; materials match by name
    Replace(std::make_unique<World>(io::LoadAny(path, NextWorldDef(), load)));
    recording.scene = path;
    if (bodies_dropped > 0)
      Say("opened " + path + "; " + io::BodiesDropped(bodies_dropped), 10.0);
    else
      Say("opened " + path);
    return true;
  } catch (const std::exception& e) {
    Say(e.what(), 8.0);  // the world stays as it was
    return false;
  }
}

void Game::NewWorld(int width, int height) {
  if (width < 1 || height < 1 || width > kMaxWorldSide || height > kMaxWorldSide)
    return Say("a world is 1 to " + std::to_string(kMaxWorldSide) + " cells each way", 8.0);
  WorldDef def = NextWorldDef();
  def.width = width, def.height = height;
  std::unique_ptr<World> made;
  try {
    made = std::make_unique<World>(def);
  } catch (const std::exception& e) {
    return Say(e.what(), 8.0);
  }
  Replace(std::move(made));
  Say("new world, " + std::to_string(width) + "x" + std::to_string(height));
}

void Game::SetBodies(bool on) {
  if (on == options.bodies) return;
  if (!options.record.empty() || replaying)
    return Say(std::string("a recording keeps the bodies it began with: sandfall play ") +
                   (options.bodies ? "--no-bodies" : "--bodies") + " starts one without",
               8.0);
  try {
    WorldDef def = DefaultWorldDef();
    def.threads = options.threads;
    def.materials = table;
    def.bodies = on;
    // A save and its load are exact: the world goes on as it was, bodies and all.
    auto changed =
        std::make_unique<World>(io::DecodeWorld(io::EncodeWorld(*world), "the world", def));
    world = std::move(changed);
    options.bodies = on;
    recording.bodies = on;
    body_stroke.clear();
    ResetHistory();  // its snapshots were of a world of the other kind
    ++changes;
    Say(on ? "rigid bodies on: loose pieces of rigid solids fall (d drops one)"
           : "rigid bodies off: rigid solids stay where they are");
  } catch (const std::exception& e) {
    Say(e.what(), 8.0);  // the world stays as it was
  }
}

void Game::ReloadMaterials() {
  if (options.materials.empty()) {
    Say("F5 reloads a materials file: start with sandfall play --materials FILE", 8.0);
    return;
  }
  try {
    WorldDef def = DefaultWorldDef();
    def.threads = options.threads;
    def.materials = io::LoadMaterials(options.materials);
    def.bodies = options.bodies;
    int64_t dropped = 0, bodies_dropped = 0;
    auto changed =
        std::make_unique<World>(io::WithMaterials(*world, def, &dropped, &bodies_dropped));
    const std::string selected = table->Def(material).name;
    const std::string over_name = table->Def(over_material).name;
    const std::vector<std::string> keys = HotbarNames();
    world = std::move(changed);
    table = world->MaterialsPtr();
    SetHotbar(keys);
    material = std::max(0, table->Find(selected));
    if (material == 0) material = hotbar[0];
    over_material = std::max(0, table->Find(over_name));
    ResetHistory();  // its snapshots hold the old table's ids
    ++changes;
    std::string said =
        "reloaded " + options.materials + ": " + std::to_string(table->Size()) + " materials";
    if (dropped > 0)
      said += "; warning: " + std::to_string(dropped) +
              " cells of materials no longer in the file are now empty";
    if (bodies_dropped > 0) said += "; " + io::BodiesDropped(bodies_dropped);
    Say(said, dropped > 0 || bodies_dropped > 0 ? 10.0 : 4.0);
  } catch (const std::exception& e) {
    Say(e.what(), 10.0);  // the world and its materials stay as they were
  }
}

World Game::Shown() const {
  WorldDef def = DefaultWorldDef();
  def.width = world->Width(), def.height = world->Height();
  def.seed = world->Seed();
  def.materials = table;
  def.bodies = options.bodies;
  World copy(def);
  const CellView view = world->Cells();
  const TemperatureView heat = world->Temperatures();
  std::vector<Cell> cells;
  std::vector<float> temps;
  cells.reserve(static_cast<size_t>(view.width) * view.height);
  temps.reserve(cells.capacity());
  for (int y = 0; y < view.height; ++y) {
    cells.insert(cells.end(), view.Row(y).begin(), view.Row(y).end());
    temps.insert(temps.end(), heat.Row(y).begin(), heat.Row(y).end());
  }
  copy.Restore(cells, ShownStep(), world->Edits());
  copy.RestoreTemperatures(temps);
  copy.RestoreBodies(world->Bodies());
  return copy;
}

bool Game::Save(const std::string& path) {
  try {
    if (!io::IsSaveFile(path))
      io::WritePng(path, io::SceneImage(*world));
    else if (step_shift == 0)
      io::SaveWorld(path, *world);
    else
      io::SaveWorld(path, Shown());  // after an undo, the world at the step the player sees
    Say("saved " + path);
    return true;
  } catch (const std::exception& e) {
    Say(e.what(), 8.0);
    return false;
  }
}

namespace {

/// folder/creation-YYYYMMDD-HHMMSS.png, or with -2, -3, ... if that is taken.
std::string CreationPath(const std::string& folder) {
  char stamp[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&t));
  const std::string base = (folder.empty() ? "." : folder) + "/creation-" + stamp;
  std::string path = base + ".png";
  for (int n = 2; ::access(path.c_str(), F_OK) == 0; ++n)
    path = base + "-" + std::to_string(n) + ".png";
  return path;
}

/// "demo" for scenes/demo.png: a world's title from the file it came from.
std::string TitleOf(const std::string& path) {
  std::string name = path.substr(path.find_last_of('/') + 1);
  name = name.substr(0, std::min(name.find_last_of('.'), name.size()));
  return name.empty() ? "a sandfall world" : name.substr(0, io::kMaxTitleBytes);
}

}  // namespace

std::string Game::Share(const std::string& folder) {
  try {
    const std::unique_ptr<World> copy =
        step_shift == 0 ? nullptr : std::make_unique<World>(Shown());
    const World& shown = copy ? *copy : *world;
    io::Image picture(shown.Width(), shown.Height());
    render::Render(shown, picture.rgba);
    io::CreationInfo info{TitleOf(recording.scene), materials_text_};
    if (!options.materials.empty()) {
      const std::vector<uint8_t> text =
          io::ReadFile(options.materials, io::kMaxCreationMaterialsBytes);
      info.materials_text.assign(text.begin(), text.end());
    }
    const std::string path = CreationPath(folder);
    io::WriteFileAtomic(path, io::EncodeCreation(io::EncodePng(picture), shown, info));
    Say("shared " + path + ": a picture that opens as this world (sandfall run, ctrl+o)", 8.0);
    return path;
  } catch (const std::exception& e) {
    Say(e.what(), 8.0);
    return "";
  }
}

void Game::SaveRecording() const {
  if (options.record.empty()) return;
  io::Replay r = recording;
  r.end = world->StepCount();
  io::SaveReplay(options.record, r, *table);
}

std::string Game::StatsJson() const {
  return io::StatsJson(*world);
}

}  // namespace sandfall::app
