// The panels. The palette lists every material of the table, grouped by kind; the HUD shows
// the frame's figures and the cell under the mouse; the help lists every key.
#include "panels.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <ctime>

#include "imgui.h"
#include "sandfall/gif.h"

namespace sandfall::app {
namespace {

ImVec4 Color(uint32_t rgb) {
  return ImVec4(((rgb >> 16) & 0xFF) / 255.0f, ((rgb >> 8) & 0xFF) / 255.0f, (rgb & 0xFF) / 255.0f,
                1.0f);
}

const char* KindTitle(Kind k) {
  switch (k) {
    case Kind::kPowder:
      return "Powders";
    case Kind::kLiquid:
      return "Liquids";
    case Kind::kGas:
      return "Gases";
    case Kind::kFire:
      return "Fire";
    case Kind::kStatic:
      return "Solids";
    default:
      return "Other";
  }
}

bool Matches(const std::string& name, const char* search) {
  std::string s = search;
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s.empty() || name.find(s) != std::string::npos;
}

/// Materials in palette order: by kind, then as in the file; empty is the eraser, not listed.
std::vector<int> PaletteOrder(const MaterialTable& t) {
  std::vector<int> ids;
  for (Kind k : {Kind::kPowder, Kind::kLiquid, Kind::kGas, Kind::kFire, Kind::kStatic})
    for (int id = 1; id < t.Size(); ++id)
      if (t.Def(id).kind == k) ids.push_back(id);
  return ids;
}

struct Key {
  const char* keys;
  const char* what;
};
constexpr Key kKeys[] = {
    {"left drag", "paint the selected material"},
    {"right drag", "erase"},
    {"shift + drag", "a straight line"},
    {"B / L / R / F", "brush, line, rectangle, flood fill"},
    {"wheel, [ ]", "brush size (0 to 64)"},
    {"tab", "round or square brush"},
    {"1 .. 9", "select the n-th material of the palette"},
    {"space", "pause or go on"},
    {".", "one step"},
    {"c", "clear the world"},
    {"ctrl+z / ctrl+y", "undo / redo"},
    {"ctrl+s / ctrl+o", "save / open a scene PNG (or drop one on the window)"},
    {"h", "heat view: temperatures as colours, legend along the bottom"},
    {"F5", "reload the materials file (--materials), keeping the world"},
    {"F12", "screenshot (PNG)"},
    {"F9", "start or stop recording a GIF clip"},
    {"+ / - / 0", "zoom in, out, reset"},
    {"middle drag", "pan"},
    {"F1 or ?", "this help"},
    {"ctrl+q", "quit"},
};

}  // namespace

Panels::Panels() = default;
Panels::~Panels() = default;

void Panels::AskPath(PathPrompt kind) {
  prompt_ = kind;
  focus_path_ = true;
  if (kind == PathPrompt::kSave) {
    // A fresh name by default, so saving never overwrites an earlier world by accident.
    const std::time_t t = std::time(nullptr);
    std::strftime(path_, sizeof path_, "world-%Y%m%d-%H%M%S.sand", std::localtime(&t));
  }
}

void Panels::SelectNth(Game& g, int n) {
  std::vector<int> ids = PaletteOrder(*g.table);
  if (n >= 0 && n < static_cast<int>(ids.size())) g.material = ids[static_cast<size_t>(n)];
}

void Panels::Palette(Game& g) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(kSidebar, vp->Size.y), ImGuiCond_Always);
  ImGui::Begin("sandfall", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::SetNextItemWidth(200);
  ImGui::InputTextWithHint("##search", "search", search_, sizeof search_);
  const MaterialTable& t = *g.table;
  const std::vector<int> ids = PaletteOrder(t);
  Kind group = Kind::kEmpty;
  int n = 0;
  for (int id : ids) {
    const MaterialDef& m = t.Def(id);
    ++n;
    if (!Matches(m.name, search_)) continue;
    if (m.kind != group) {
      group = m.kind;
      ImGui::TextDisabled("%s", KindTitle(group));
    }
    ImGui::PushID(id);
    ImGui::ColorButton("##swatch", Color(m.color),
                       ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoBorder,
                       ImVec2(18, 18));
    ImGui::SameLine();
    char label[64];
    if (n <= 9)
      std::snprintf(label, sizeof label, "%d  %s", n, m.name.c_str());
    else
      std::snprintf(label, sizeof label, "   %s", m.name.c_str());
    if (ImGui::Selectable(label, g.material == id, 0, ImVec2(170, 18))) g.material = id;
    if (ImGui::IsItemHovered() && !m.description.empty())
      ImGui::SetTooltip("%s", m.description.c_str());
    ImGui::PopID();
  }

  ImGui::Separator();
  ImGui::TextDisabled("Brush");
  int tool = static_cast<int>(g.tool);
  ImGui::RadioButton("brush", &tool, 0);
  ImGui::SameLine();
  ImGui::RadioButton("line", &tool, 1);
  ImGui::SameLine();
  ImGui::RadioButton("rect", &tool, 2);
  ImGui::SameLine();
  ImGui::RadioButton("fill", &tool, 3);
  g.tool = static_cast<Tool>(tool);
  ImGui::SetNextItemWidth(140);
  ImGui::SliderInt("size", &g.brush.radius, 0, 64);
  ImGui::Checkbox("square", &g.brush.square);
  ImGui::SetNextItemWidth(140);
  ImGui::SliderFloat("density", &g.density, 0.05f, 1.0f, "%.2f");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("share of cells a stroke of powder or liquid fills");
  int over = static_cast<int>(g.over);
  ImGui::TextUnformatted("paint over");
  ImGui::RadioButton("anything", &over, 0);
  ImGui::SameLine();
  ImGui::RadioButton("empty", &over, 1);
  ImGui::SameLine();
  ImGui::RadioButton("only", &over, 2);
  g.over = static_cast<Over>(over);
  if (g.over == Over::kMaterial) {
    ImGui::SetNextItemWidth(140);
    if (ImGui::BeginCombo("##over", t.Def(g.over_material).name.c_str())) {
      for (int id = 0; id < t.Size(); ++id)
        if (ImGui::Selectable(t.Def(id).name.c_str(), g.over_material == id)) g.over_material = id;
      ImGui::EndCombo();
    }
  }

  ImGui::Separator();
  ImGui::TextDisabled("Simulation");
  if (ImGui::Button(g.paused ? "  go  " : "pause")) g.paused = !g.paused;
  ImGui::SameLine();
  if (ImGui::Button("step")) g.single_steps++;
  ImGui::SameLine();
  bool max = g.rate <= 0;
  if (ImGui::Checkbox("max", &max)) g.rate = max ? 0 : 60;
  if (!max) {
    ImGui::SetNextItemWidth(140);
    ImGui::SliderInt("steps/s", &g.rate, 1, 240);
  }
  if (ImGui::Button("undo")) g.Undo();
  ImGui::SameLine();
  if (ImGui::Button("redo")) g.Redo();
  ImGui::SameLine();
  if (ImGui::Button("clear")) g.Clear();
  if (ImGui::Button("open")) AskPath(PathPrompt::kOpen);
  ImGui::SameLine();
  if (ImGui::Button("save")) AskPath(PathPrompt::kSave);
  ImGui::SameLine();
  if (ImGui::Button("help")) show_help = !show_help;
  ImGui::End();
}

void Panels::Hud(Game& g, int cx, int cy) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(kSidebar + (vp->Size.x - kSidebar) / 2, vp->Size.y - 4),
                          ImGuiCond_Always, ImVec2(0.5f, 1));
  ImGui::SetNextWindowBgAlpha(0.6f);
  ImGui::Begin("##hud", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoFocusOnAppearing |
                   ImGuiWindowFlags_NoNav);
  std::string under = "outside";
  if (g.world->Inside(cx, cy)) {
    const Cell& c = g.world->At(cx, cy);
    under = g.table->Def(c.material).name + (c.Burning() ? " (burning)" : "");
  }
  ImGui::Text("%5.0f fps  %5.0f steps/s  step %5.2f ms  draw %4.1f ms  %lld particles  %dx%d%s",
              g.fps, g.steps_per_s, g.step_ms, g.render_ms, static_cast<long long>(g.particles),
              g.world->Width(), g.world->Height(), g.paused ? "  PAUSED" : "");
  ImGui::Text("(%d, %d) %s   step %llu   %s%s", cx, cy, under.c_str(),
              static_cast<unsigned long long>(g.world->StepCount()), gif_ ? "recording GIF  " : "",
              g.player && !g.replay_reported ? "replaying" : "");
  ImGui::End();
}

void Panels::Help() {
  ImGui::SetNextWindowPos(ImVec2(260, 40), ImGuiCond_FirstUseEver);
  ImGui::Begin("Keys", &show_help, ImGuiWindowFlags_AlwaysAutoResize);
  if (ImGui::BeginTable("keys", 2)) {
    for (const Key& k : kKeys) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(k.keys);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(k.what);
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

void Panels::Prompt(Game& g) {
  if (prompt_ == PathPrompt::kNone) return;
  const char* title = prompt_ == PathPrompt::kOpen ? "Open a scene" : "Save the world";
  ImGui::OpenPopup(title);
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Size.x / 2, vp->Size.y / 2), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("file: a world (.sand, everything) or a scene PNG (materials only)");
    if (focus_path_) ImGui::SetKeyboardFocusHere(), focus_path_ = false;
    ImGui::SetNextItemWidth(420);
    const bool enter =
        ImGui::InputText("##path", path_, sizeof path_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (enter || ImGui::Button(prompt_ == PathPrompt::kOpen ? "open" : "save")) {
      if (prompt_ == PathPrompt::kOpen)
        g.Open(path_);
      else
        g.Save(path_);
      prompt_ = PathPrompt::kNone;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
      prompt_ = PathPrompt::kNone;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

void Panels::Draw(Game& g, int cx, int cy, bool& quit) {
  (void)quit;
  Palette(g);
  Hud(g, cx, cy);
  if (show_help) Help();
  Prompt(g);
  if (!g.message.empty() && std::chrono::steady_clock::now() < g.message_until) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->Size.x / 2, 12), ImGuiCond_Always, ImVec2(0.5f, 0));
    ImGui::SetNextWindowBgAlpha(0.8f);
    ImGui::Begin("##message", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                     ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoFocusOnAppearing);
    ImGui::TextUnformatted(g.message.c_str());
    ImGui::End();
  }
}

void Panels::FrameGif(Game& g, const io::Image& pixels) {
  if (toggle_gif) {
    toggle_gif = false;
    if (gif_) {
      StopGif(g);
    } else {
      char buf[64];
      const std::time_t t = std::time(nullptr);
      std::strftime(buf, sizeof buf, "sandfall-%Y%m%d-%H%M%S.gif", std::localtime(&t));
      gif_name_ = buf;
      try {
        gif_ = std::make_unique<io::GifWriter>(gif_name_, pixels.width, pixels.height, 4);
        gif_frame_ = 0;
        g.Say("recording " + gif_name_ + " (F9 stops)");
      } catch (const std::exception& e) {
        g.Say(e.what(), 8.0);
      }
    }
  }
  // One frame in two: 30 frames per second of the window.
  if (gif_ && (gif_frame_++ & 1) == 0) {
    try {
      gif_->Add(pixels);
    } catch (const std::exception& e) {
      gif_.reset();
      g.Say(e.what(), 8.0);
    }
  }
}

void Panels::StopGif(Game& g) {
  if (!gif_) return;
  try {
    gif_->Finish();
    g.Say("saved " + gif_name_);
  } catch (const std::exception& e) {
    g.Say(e.what(), 8.0);
  }
  gif_.reset();
}

}  // namespace sandfall::app
