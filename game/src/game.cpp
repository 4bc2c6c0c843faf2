// Game: the world, the brush, the undo history and the recording, and every action a player
// can take. Each edit is recorded as a replay event, so `sandfall run --replay` can redo it.
#include "sandfall/game.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>

#include "sandfall/io.h"
#include "sandfall/keymap.h"
#include "sandfall/save.h"

namespace sandfall::game {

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

bool ToolByName(const std::string& name, Tool& tool) {
  for (Tool t : {Tool::kBrush, Tool::kLine, Tool::kRect, Tool::kFill, Tool::kWind, Tool::kSpark,
                 Tool::kBody})
    if (name == ToolName(t)) {
      tool = t;
      return true;
    }
  return false;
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

bool NameMatches(const std::string& name, const std::string& search) {
  std::string s = search;
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return name.find(s) != std::string::npos;
}

namespace {

// What keys 1..9 hold on a first run: a bit of everything. Names the table lacks are skipped
// and the palette's first materials take their places.
constexpr const char* kFirstHotbar[9] = {"sand", "water", "wall",   "fire",     "oil",
                                         "wood", "lava",  "cement", "gunpowder"};

}  // namespace

Game::Game(std::unique_ptr<World> start, const GameOptions& o)
    : options(o), table(start->MaterialsPtr()), world(std::move(start)) {
  recording.width = world->Width();
  recording.height = world->Height();
  recording.seed = world->Seed();
  recording.bodies = options.bodies;
  std::vector<std::string> first(std::begin(kFirstHotbar), std::end(kFirstHotbar));
  SetHotbar(first);
  material = hotbar[0];
  brush.radius = 6;
}

void Game::PlayReplay(io::Replay r, size_t next, io::History done) {
  replay = std::move(r);
  replaying = true;
  replay_next = next;
  if (next > 0) history = std::move(done);
  replay_reported = false;
  recording = replay;
  recording.events.clear();
  ApplyDueReplay();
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
  ++messages;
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
  if (id < 0 || id >= table->Size()) return;
  material = id;
  if (id == 0) return;  // the eraser keeps no key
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

int Game::Search(const std::string& search) const {
  for (int id : PaletteOrder(*table))
    if (NameMatches(table->Def(id).name, search)) return id;
  return 0;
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
      unparked_.clear();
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

void Game::Hold(Tool held, int x, int y, bool erase) {
  if (world->StepCount() == acted_step_) return;
  if (held == Tool::kBrush) {
    StrokeTo(x, y, x, y, erase);
    acted_step_ = world->StepCount();
  }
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
  if (history.UndoSteps() > 0) {
    Edit(io::ReplayEvent::Type::kUndo);
  } else if (!parked_.empty()) {
    Unpark(parked_, unparked_);
    Say("back to the world before (ctrl+y goes forward again)");
  } else {
    return Say("nothing to undo");
  }
  drag.restroke = drag.down;
}

void Game::Redo() {
  if (history.RedoSteps() > 0) {
    Edit(io::ReplayEvent::Type::kRedo);
  } else if (!unparked_.empty()) {
    Unpark(unparked_, parked_);
    Say("forward to the world after");
  } else {
    return Say("nothing to redo");
  }
  drag.restroke = drag.down;
}

int Game::UndoSteps() const {
  int n = history.UndoSteps();
  for (const Parked& p : parked_) n += 1 + p.history.UndoSteps();
  return n;
}

int Game::RedoSteps() const {
  int n = history.RedoSteps();
  for (const Parked& p : unparked_) n += 1 + p.history.RedoSteps();
  return n;
}

void Game::ApplyDueReplay() {
  if (!replaying) return;
  while (replay_next < replay.events.size() &&
         replay.events[replay_next].step <= world->StepCount())
    Apply(replay.events[replay_next++]);
}

void Game::Step() {
  ApplyDueReplay();
  // The pointer held still on the world: the brush acts again, once this step.
  const bool holds =
      drag.tool == Tool::kBrush || drag.tool == Tool::kSpark || drag.tool == Tool::kWind;
  if (drag.down && holds && !drag.moved && !replaying) {
    GoOnStroke();
    Hold(drag.tool, drag.last_x, drag.last_y, drag.erase);
  }
  drag.moved = false;
  const auto t0 = std::chrono::steady_clock::now();
  world->Step();
  const auto t1 = std::chrono::steady_clock::now();
  if (const int refused = world->LastStepStats().bodies_refused; refused > 0)
    Say(io::BodiesRefused(*world, refused), 8.0);
  step_ms.Add(std::chrono::duration<double, std::milli>(t1 - t0).count(),
              std::chrono::duration<double>(t1.time_since_epoch()).count());
}

void Game::Started() {
  ++worlds;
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
  // Not while recording, since a recording begins with the world it opens.
  if (options.recording) {
    ResetHistory();
  } else if (next->Width() == world->Width() && next->Height() == world->Height() &&
             next->MaterialsPtr() == table) {
    // The same size and materials: one snapshot of the old world is its undo step.
    undo_steps_.push_back(ShownStep());
    history.Push(*world);
    redo_steps_.clear();
    unparked_.clear();
    while (undo_steps_.size() > static_cast<size_t>(history.UndoSteps()))
      undo_steps_.erase(undo_steps_.begin());
  } else {
    history.ForgetRedo();
    redo_steps_.clear();
    parked_.push_back(ParkWorld());
    unparked_.clear();
    // A few worlds back are enough; each is kept whole.
    constexpr size_t kMostParked = 4;
    if (parked_.size() > kMostParked) parked_.erase(parked_.begin());
    ResetHistory();
  }
  world = std::move(next);
  table = world->MaterialsPtr();
  Started();
}

Game::Parked Game::ParkWorld() {
  Parked p;
  p.world = std::move(world);
  p.history = std::move(history);
  p.undo_steps = std::move(undo_steps_);
  p.redo_steps = std::move(redo_steps_);
  p.step_shift = step_shift;
  p.scene = recording.scene;
  return p;
}

void Game::Unpark(std::vector<Parked>& from, std::vector<Parked>& to) {
  Parked back = std::move(from.back());
  from.pop_back();
  const std::vector<std::string> keys = HotbarNames();
  const std::string selected = table->Def(material).name;
  to.push_back(ParkWorld());
  world = std::move(back.world);
  history = std::move(back.history);
  undo_steps_ = std::move(back.undo_steps);
  redo_steps_ = std::move(back.redo_steps);
  if (world->MaterialsPtr() != table) {
    table = world->MaterialsPtr();
    SetHotbar(keys);
    material = std::max(0, table->Find(selected));
  }
  Started();
  step_shift = back.step_shift;
  recording.scene = back.scene;
}

void Game::OpenWorld(std::unique_ptr<World> next, const std::string& name) {
  Replace(std::move(next));
  recording.scene = name;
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
  Say("new world, " + std::to_string(width) + "x" + std::to_string(height) +
      (options.recording ? "" : " (ctrl+z brings the last one back)"));
}

void Game::SetBodies(bool on) {
  if (on == options.bodies) return;
  if (options.recording || replaying)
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
    parked_.clear(), unparked_.clear();
    ++changes;
    Say(on ? "rigid bodies on: loose pieces of rigid solids fall (d drops one)"
           : "rigid bodies off: rigid solids stay where they are");
  } catch (const std::exception& e) {
    Say(e.what(), 8.0);  // the world stays as it was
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

//-----------------------------------------------------------------------------
// The pointer
//-----------------------------------------------------------------------------

void Game::PointerDown(int x, int y, bool erase, bool shift, double seconds) {
  if (drag.down) return;  // one pointer paints; others are ignored until it is up
  drag = Drag{};
  drag.down = true;
  drag.erase = erase;
  drag.start_x = drag.last_x = drag.to_x = hover_x = x;
  drag.start_y = drag.last_y = drag.to_y = hover_y = y;
  drag.tool = shift ? Tool::kLine : tool;
  drag.blown_at = seconds;
  drag.moved = true;  // the press itself acted this step
  // The right button erases with the brush whatever blows, sparks or drops a body.
  if (erase && (drag.tool == Tool::kWind || drag.tool == Tool::kSpark || drag.tool == Tool::kBody))
    drag.tool = Tool::kBrush;
  switch (drag.tool) {
    case Tool::kBrush:
      BeginStroke();
      StrokeTo(x, y, x, y, erase);
      break;
    case Tool::kWind:
      BeginStroke();  // it blows once the pointer moves: a wind needs a way to blow
      break;
    case Tool::kSpark:
      BeginStroke();
      SparkAlong(x, y, x, y);
      break;
    case Tool::kBody:
      body_stroke.clear();  // drawn as dragged, painted as one piece on release
      BodyStrokeTo(x, y, x, y);
      break;
    case Tool::kFill:
      FloodFill(x, y, erase);
      drag.down = false;
      break;
    default:
      break;  // lines and rectangles are painted on release
  }
}

void Game::GoOnStroke() {
  if (!drag.restroke) return;
  drag.restroke = false;
  BeginStroke();
}

void Game::PointerMove(int x, int y, double /*seconds*/) {
  hover_x = x, hover_y = y;
  if (!drag.down) return;
  drag.to_x = x, drag.to_y = y;
  // Every move extends the stroke: a fast drag is a continuous line. The wind brush blows once
  // a frame (PointerFrame).
  if (x == drag.last_x && y == drag.last_y) return;
  switch (drag.tool) {
    case Tool::kWind:
      return;
    case Tool::kSpark:
      GoOnStroke();
      SparkAlong(drag.last_x, drag.last_y, x, y);
      break;
    case Tool::kBody:
      BodyStrokeTo(drag.last_x, drag.last_y, x, y);
      break;
    case Tool::kBrush:
      GoOnStroke();
      StrokeTo(drag.last_x, drag.last_y, x, y, drag.erase);
      break;
    default:
      break;  // a line or rectangle follows the pointer, painted on release
  }
  drag.last_x = x, drag.last_y = y;
  drag.moved = true;
}

void Game::PointerFrame(double seconds) {
  if (!drag.down || drag.tool != Tool::kWind) return;
  if (drag.to_x == drag.last_x && drag.to_y == drag.last_y) return;
  float wind_x, wind_y;
  WindOfDrag(static_cast<float>(drag.to_x - drag.last_x),
             static_cast<float>(drag.to_y - drag.last_y), seconds - drag.blown_at, wind_x, wind_y);
  GoOnStroke();
  Blow(drag.last_x, drag.last_y, drag.to_x, drag.to_y, wind_x, wind_y);
  drag.last_x = drag.to_x, drag.last_y = drag.to_y, drag.blown_at = seconds;
  drag.moved = true;
}

void Game::PointerUp(int x, int y, double seconds) {
  if (!drag.down) return;
  PointerMove(x, y, seconds);
  const Drag d = drag;
  drag.down = false;
  switch (d.tool) {
    case Tool::kWind:
      drag.down = true;  // the last of the drag, since the frame before
      PointerFrame(seconds);
      drag.down = false;
      break;
    case Tool::kLine:
      BeginStroke();
      StrokeTo(d.start_x, d.start_y, x, y, d.erase);
      break;
    case Tool::kRect:
      Rect(d.start_x, d.start_y, x, y, d.erase);
      break;
    case Tool::kBody:
      DropBody();
      break;
    default:
      break;
  }
}

//-----------------------------------------------------------------------------
// Keys
//-----------------------------------------------------------------------------

std::string Game::Key(const std::string& key, bool ctrl, bool shift) {
  int index = 0;
  const KeyBinding* b = FindKey(key, ctrl, shift, &index);
  if (b == nullptr) return "";
  const std::string action = b->action;
  Tool t;
  if (ToolByName(action, t)) {
    tool = t;
  } else if (action == "pause") {
    paused = !paused;
  } else if (action == "step") {
    ++single_steps;
  } else if (action == "clear") {
    Clear();
  } else if (action == "undo") {
    Undo();
  } else if (action == "redo") {
    Redo();
  } else if (action == "smaller" || action == "larger") {
    brush.radius = std::clamp(brush.radius + (action == "larger" ? 1 : -1), 0, 64);
  } else if (action == "shape") {
    brush.square = !brush.square;
  } else if (action == "turn-fans" || action == "turn-fans-back") {
    TurnFans(action == "turn-fans" ? 1 : -1);
  } else if (action == "slot") {
    SelectSlot(index);
  } else if (action == "pick") {
    Pick(hover_x, hover_y);
  } else if (action == "mute") {
    muted = !muted;
    Say(muted ? "sound off (m turns it on)" : "sound on");
  }
  return action;
}

std::string Game::StatsJson() const {
  return io::StatsJson(*world);
}

}  // namespace sandfall::game
