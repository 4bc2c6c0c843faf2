// The window's game: the world it starts with (a scene, a save, a replay or an empty world, from
// the command line), and the files it opens, saves, shares and records to.
#include "game.h"

#include <unistd.h>

#include <algorithm>
#include <ctime>
#include <memory>

#include "sandfall/creation.h"
#include "sandfall/io.h"
#include "sandfall/render.h"
#include "sandfall/save.h"

namespace sandfall::app {

/// What the game starts with, read from the files the command line names.
struct Game::Opening {
  std::unique_ptr<World> world;
  GameOptions options;
  io::Replay replay;
  bool replaying = false;
  std::string scene, materials_text;
};

Game::Opening Game::Read(const PlayOptions& o, std::unique_ptr<World> start) {
  Game::Opening opening;
  opening.options.threads = o.threads;
  opening.options.bodies = o.bodies;
  opening.options.recording = !o.record.empty();
  auto table = o.materials.empty() ? io::DefaultMaterials() : io::LoadMaterials(o.materials);
  WorldDef def = DefaultWorldDef();
  def.threads = o.threads;
  def.materials = table;
  def.seed = o.seed;
  def.bodies = o.bodies;
  if (start) {
    opening.world = std::move(start);
  } else if (!o.replay.empty()) {
    opening.replay = io::LoadReplay(o.replay, *table);
    opening.replaying = true;
    // The worlds it opens are of its kind.
    if (opening.replay.bodies) opening.options.bodies = *opening.replay.bodies;
    opening.world = std::make_unique<World>(io::ReplayWorld(opening.replay, o.replay, def));
  } else if (!o.scene.empty()) {
    // A creation made under a materials file of its own opens under it, unless --materials.
    io::CreationInfo carried;
    io::LoadOptions load;
    load.creation_materials = o.materials.empty();
    load.creation = &carried;
    opening.world = std::make_unique<World>(io::LoadAny(o.scene, def, load));
    opening.materials_text = carried.materials_text;
    opening.scene = o.scene;
  } else {
    def.width = o.width;
    def.height = o.height;
    opening.world = std::make_unique<World>(def);
  }
  return opening;
}

Game::Game(const PlayOptions& o, std::unique_ptr<World> start)
    : Game(o, Read(o, std::move(start))) {}

Game::Game(const PlayOptions& o, Opening opening)
    : game::Game(std::move(opening.world), opening.options),
      play(o),
      materials_text_(std::move(opening.materials_text)) {
  rate = o.rate < 0 ? 60 : o.rate;
  muted = o.mute;
  recording.scene = opening.scene;
  if (opening.replaying) PlayReplay(std::move(opening.replay));
}

bool Game::Open(const std::string& path) {
  try {
    int64_t bodies_dropped = 0;
    io::LoadOptions load;
    load.bodies_dropped = &bodies_dropped;
    load.creation_materials = false;  // the palette's table goes on; materials match by name
    OpenWorld(std::make_unique<World>(io::LoadAny(path, NextWorldDef(), load)), path);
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

void Game::ReloadMaterials() {
  if (play.materials.empty()) {
    Say("F5 reloads a materials file: start with sandfall play --materials FILE", 8.0);
    return;
  }
  try {
    WorldDef def = DefaultWorldDef();
    def.threads = options.threads;
    def.materials = io::LoadMaterials(play.materials);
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
        "reloaded " + play.materials + ": " + std::to_string(table->Size()) + " materials";
    if (dropped > 0)
      said += "; warning: " + std::to_string(dropped) +
              " cells of materials no longer in the file are now empty";
    if (bodies_dropped > 0) said += "; " + io::BodiesDropped(bodies_dropped);
    Say(said, dropped > 0 || bodies_dropped > 0 ? 10.0 : 4.0);
  } catch (const std::exception& e) {
    Say(e.what(), 10.0);  // the world and its materials stay as they were
  }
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
    if (!play.materials.empty()) {
      const std::vector<uint8_t> text =
          io::ReadFile(play.materials, io::kMaxCreationMaterialsBytes);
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
  if (play.record.empty()) return;
  io::Replay r = recording;
  r.end = world->StepCount();
  io::SaveReplay(play.record, r, *table);
}

}  // namespace sandfall::app
