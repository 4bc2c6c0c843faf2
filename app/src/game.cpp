// Game: the world, the brush, the undo history and the recording, and every action a player
// can take. Each edit is recorded as a replay event, so `sandfall run --replay` can redo it.
#include "game.h"

#include <algorithm>

#include "sandfall/io.h"
#include "sandfall/save.h"

namespace sandfall::app {

Game::Game(const PlayOptions& o, std::unique_ptr<World> start) : options(o), rate(o.rate) {
  table = o.materials.empty() ? io::DefaultMaterials() : io::LoadMaterials(o.materials);
  WorldDef def = DefaultWorldDef();
  def.threads = o.threads;
  def.materials = table;
  def.seed = o.seed;
  if (start) {
    world = std::move(start);
    table = world->MaterialsPtr();
  } else if (!o.replay.empty()) {
    player = std::make_unique<io::ReplayPlayer>(io::LoadReplay(o.replay, *table));
    world = std::make_unique<World>(io::ReplayWorld(player->replay(), o.replay, def));
    recording = player->replay();
    recording.events.clear();
  } else if (!o.scene.empty()) {
    world = std::make_unique<World>(io::LoadAny(o.scene, def));
    recording.scene = o.scene;
  } else {
    def.width = o.width;
    def.height = o.height;
    world = std::make_unique<World>(def);
  }
  recording.width = world->Width();
  recording.height = world->Height();
  recording.seed = world->Seed();
  material = std::max(0, table->Find("sand"));
  brush.radius = 6;
}

void Game::Say(const std::string& text, double seconds) {
  message = text;
  message_until = std::chrono::steady_clock::now() +
                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>(seconds));
}

Brush Game::StrokeBrush(int painted) const {
  Brush b = brush;
  // Powders, liquids and gases are sprinkled, so a stroke of sand looks poured; solids and
  // erasing are laid down whole.
  const Kind kind = table->Def(painted).kind;
  const bool sprinkled = painted != 0 && kind != Kind::kStatic && kind != Kind::kFire;
  b.density = sprinkled ? density : 1.0f;
  b.only_over = over == Over::kAnything ? -1 : over == Over::kEmpty ? 0 : over_material;
  return b;
}

void Game::Record(io::ReplayEvent e) {
  e.step = world->StepCount();
  recording.events.push_back(e);
  io::Apply(*world, history, e);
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

void Game::Step() {
  if (player) player->ApplyDue(*world, history);
  const auto t0 = std::chrono::steady_clock::now();
  world->Step();
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  step_ms = step_ms == 0 ? ms : 0.9 * step_ms + 0.1 * ms;
}

void Game::Open(const std::string& path) {
  try {
    WorldDef def = DefaultWorldDef();
    def.threads = options.threads;
    def.materials = table;
    def.seed = world->Seed();
    auto opened = std::make_unique<World>(io::LoadAny(path, def));
    history.Push(*world);  // the old world can be had back only if it had the same size
    if (opened->Width() != world->Width() || opened->Height() != world->Height())
      history = io::History();
    world = std::move(opened);
    recording = io::Replay();
    recording.scene = path;
    recording.width = world->Width(), recording.height = world->Height();
    recording.seed = world->Seed();
    Say("opened " + path);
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
    int64_t dropped = 0;
    auto changed = std::make_unique<World>(io::WithMaterials(*world, def, &dropped));
    const std::string selected = table->Def(material).name;
    const std::string over_name = table->Def(over_material).name;
    world = std::move(changed);
    table = world->MaterialsPtr();
    material = std::max(0, table->Find(selected));
    over_material = std::max(0, table->Find(over_name));
    history = io::History();  // its snapshots hold the old table's ids
    std::string said =
        "reloaded " + options.materials + ": " + std::to_string(table->Size()) + " materials";
    if (dropped > 0)
      said += "; warning: " + std::to_string(dropped) +
              " cells of materials no longer in the file are now empty";
    Say(said, dropped > 0 ? 10.0 : 4.0);
  } catch (const std::exception& e) {
    Say(e.what(), 10.0);  // the world and its materials stay as they were
  }
}

void Game::Save(const std::string& path) {
  try {
    if (io::IsSaveFile(path))
      io::SaveWorld(path, *world);
    else
      io::WritePng(path, io::SceneImage(*world));
    Say("saved " + path);
  } catch (const std::exception& e) {
    Say(e.what(), 8.0);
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
