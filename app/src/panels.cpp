// The panels. The tools sit above the palette so that they are always in view; the palette
// lists every material of the table, grouped by kind; the HUD under the world says what the
// brush holds, what is under the mouse and how the world goes; help lists every key.
//
// [SECTION] Helpers
// [SECTION] Tools and palette
// [SECTION] HUD, brush outline and messages
// [SECTION] Dialogs
// [SECTION] Log
#include "panels.h"

#include <limits.h>
#include <stdlib.h>

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <ctime>
#include <sstream>

#include "imgui.h"
#include "sandfall/keymap.h"
#include "sandfall/render.h"
#include "sandfall/save.h"

namespace sandfall::app {
namespace {

//-----------------------------------------------------------------------------
// [SECTION] Helpers
//-----------------------------------------------------------------------------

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

Box BoxOfWindow() {
  const ImVec2 p = ImGui::GetWindowPos(), s = ImGui::GetWindowSize();
  return Box{p.x, p.y, s.x, s.y};
}

/// Sizes a player is likely to want: small and quick, the default, and a screen's worth.
constexpr const char* kPresets[] = {"200x150", "320x240",  "400x300",  "600x600",
                                    "800x600", "1280x720", "1920x1080"};

bool ParseWxH(const char* text, int& w, int& h) {
  char x = 0, rest = 0;
  return std::sscanf(text, "%d %c %d %c", &w, &x, &h, &rest) == 3 && (x == 'x' || x == 'X');
}

std::string Fmt(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string Fmt(const char* format, ...) {
  char buf[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  return buf;
}

std::string Grouped(int64_t n) {
  std::string digits = std::to_string(n), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

}  // namespace

Panels::Panels(const GifClip& clip) : clip_(clip) {}
Panels::~Panels() = default;

Box Panels::Canvas(int window_w, int window_h) const {
  return Box{static_cast<float>(kSidebar), 0, static_cast<float>(window_w - kSidebar),
             std::max(1.0f, static_cast<float>(window_h) - hud_reserve_)};
}

bool Panels::Choice(const char* label, bool selected, float width) {
  const ImGuiStyle& style = ImGui::GetStyle();
  if (ImGui::CalcTextSize(label).x + 2 * style.FramePadding.x > width + 0.5f) clipped_ = true;
  if (selected) ImGui::PushStyleColor(ImGuiCol_Button, style.Colors[ImGuiCol_ButtonActive]);
  const bool pressed = ImGui::Button(label, ImVec2(width, 0));
  if (selected) ImGui::PopStyleColor();
  return pressed;
}

//-----------------------------------------------------------------------------
// [SECTION] Tools and palette
//-----------------------------------------------------------------------------

void Panels::Tools(Game& g) {
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSizeConstraints(ImVec2(kSidebar, 0), ImVec2(kSidebar, FLT_MAX));
  ImGui::Begin("Tools", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing);
  clipped_ = false;
  const float gap = ImGui::GetStyle().ItemSpacing.x;
  const float full = ImGui::GetContentRegionAvail().x;
  auto split = [&](int n) { return std::floor((full - gap * static_cast<float>(n - 1)) / n); };
  auto row = [&](int i) {
    if (i > 0) ImGui::SameLine();
  };

  // Two rows: the four that paint material where it is drawn, then the two that paint none
  // and the body brush.
  const Tool tools[] = {Tool::kBrush, Tool::kLine,  Tool::kRect, Tool::kFill,
                        Tool::kWind,  Tool::kSpark, Tool::kBody};
  for (int i = 0; i < 7; ++i) {
    row(i % 4);
    if (Choice(ToolName(tools[i]), g.tool == tools[i], split(4))) g.tool = tools[i];
    if (ImGui::IsItemHovered() && tools[i] == Tool::kBody)
      ImGui::SetTooltip("what one stroke paints falls as one rigid piece (d; %s)",
                        g.RigidNames().c_str());
    if (ImGui::IsItemHovered() && tools[i] == Tool::kWind)
      ImGui::SetTooltip("drag to blow the air the way and as fast as you drag (w)");
    if (ImGui::IsItemHovered() && tools[i] == Tool::kSpark)
      ImGui::SetTooltip("click or drag to spark the wires under the brush once (s)");
  }
  // Beside the body brush: the rigid bodies themselves, on or off.
  row(3);
  if (Choice("bodies", g.options.bodies, split(4))) g.SetBodies(!g.options.bodies);
  {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    bodies_button_ = Box{a.x, a.y, b.x - a.x, b.y - a.y};
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "rigid bodies on or off: loose pieces of rigid solids fall, tumble and float");
  ImGui::SetNextItemWidth(full);
  ImGui::SliderInt("##size", &g.brush.radius, 0, 64, "size %d");
  if (Choice("round", !g.brush.square, split(2))) g.brush.square = false;
  row(1);
  if (Choice("square", g.brush.square, split(2))) g.brush.square = true;
  ImGui::SetNextItemWidth(full);
  ImGui::SliderFloat("##density", &g.density, 0.05f, 1.0f, "density %.2f");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("share of cells a stroke of powder, liquid or gas fills");
  ImGui::TextDisabled("paint over");
  const char* overs[] = {"anything", "empty", "only"};
  for (int i = 0; i < 3; ++i) {
    row(i);
    if (Choice(overs[i], static_cast<int>(g.over) == i, split(3))) g.over = static_cast<Over>(i);
  }
  if (g.PaintsFan()) {
    // A fan blows the way it is painted to: eight ways, as the arrow at the cursor shows.
    ImGui::SetNextItemWidth(full);
    ImGui::SliderInt(
        "##fan", &g.fan_direction, 0, 7,
        Fmt("fan blows %s", io::kDirectionNames[std::clamp(g.fan_direction, 0, 7)]).c_str());
    {
      const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
      fan_slider_ = Box{a.x, a.y, b.x - a.x, b.y - a.y};
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("the way the fans painted blow (t turns it); paint over a fan to turn it");
  } else {
    fan_slider_ = Box{};
  }
  const MaterialTable& t = *g.table;
  if (g.over == Over::kMaterial) {
    ImGui::SetNextItemWidth(full);
    if (ImGui::BeginCombo("##over", t.Def(g.over_material).name.c_str())) {
      if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
      for (int id = 0; id < t.Size(); ++id)
        if (ImGui::Selectable(t.Def(id).name.c_str(), g.over_material == id)) g.over_material = id;
      ImGui::EndCombo();
    }
  }

  ImGui::Separator();
  const float w3 = split(3);
  if (Choice(g.paused ? "go" : "pause", g.paused, w3)) g.paused = !g.paused;
  row(1);
  if (Choice("step", false, w3)) g.single_steps++;
  row(2);
  ImGui::SetNextItemWidth(w3);
  int rate = g.rate <= 0 ? 241 : g.rate;
  if (ImGui::SliderInt("##rate", &rate, 1, 241, g.rate <= 0 ? "max" : "%d/s"))
    g.rate = rate > 240 ? 0 : rate;
  {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    rate_slider_ = Box{a.x, a.y, b.x - a.x, b.y - a.y};
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("steps a second (60 is real time); far right: max");
  const float w4 = split(4);
  if (Choice("undo", false, w4)) g.Undo();
  row(1);
  if (Choice("redo", false, w4)) g.Redo();
  row(2);
  if (Choice("clear", false, w4)) g.Clear();
  row(3);
  if (Choice("new", false, w4)) Ask(Dialog::kNew, g);
  if (Choice("open", false, w4)) Ask(Dialog::kOpen, g);
  row(1);
  if (Choice("save", false, w4)) Ask(Dialog::kSave, g);
  row(2);
  if (Choice("sound", !g.muted, w4)) g.muted = !g.muted;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("sound on or off (m)");
  row(3);
  if (Choice("help", show_help, w4)) show_help = !show_help;
  if (Choice("share", false, full)) g.Share(folder);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("a PNG of the world that opens as the world, in the folder (ctrl+shift+s)");

  // The hotbar: keys 1..9.
  ImGui::Separator();
  const float cell = std::floor((full - gap * 8) / 9);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (int i = 0; i < 9; ++i) {
    row(i);
    const int id = g.hotbar[static_cast<size_t>(i)];
    ImGui::PushID(i);
    const uint32_t rgb = id > 0 ? t.Def(id).color : 0x202020;
    if (ImGui::ColorButton("##key", Color(rgb), ImGuiColorEditFlags_NoTooltip, ImVec2(cell, cell)))
      g.SelectSlot(i);
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    const int lum =
        static_cast<int>(((rgb >> 16) & 255) * 3 + ((rgb >> 8) & 255) * 6 + (rgb & 255));
    const ImU32 ink = lum > 1400 ? IM_COL32(0, 0, 0, 230) : IM_COL32(255, 255, 255, 230);
    char digit[2] = {static_cast<char>('1' + i), 0};
    draw->AddText(ImVec2(a.x + 3, a.y + 2), ink, digit);
    if (id > 0 && id == g.material) draw->AddRect(a, b, IM_COL32(255, 255, 255, 255), 0, 0, 2.0f);
    if (ImGui::IsItemHovered() && id > 0)
      ImGui::SetTooltip("%d: %s", i + 1, t.Def(id).name.c_str());
    ImGui::PopID();
  }
  tools_scroll_ = ImGui::GetScrollMaxY();
  tools_ = BoxOfWindow();
  ImGui::End();
}

void Panels::Palette(Game& g) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float top = tools_.Bottom();
  ImGui::SetNextWindowPos(ImVec2(0, top), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(kSidebar, std::max(60.0f, vp->Size.y - top)), ImGuiCond_Always);
  ImGui::Begin("Materials", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoScrollbar);
  const MaterialTable& t = *g.table;
  const std::vector<int> ids = PaletteOrder(t);
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
  if (focus_search_) ImGui::SetKeyboardFocusHere(), focus_search_ = false;
  // Tab is the brush's shape, not a way into the search field: it is reached with /.
  ImGui::PushAllowKeyboardFocus(false);
  const bool searched = ImGui::InputTextWithHint("##search", "search (/)", search_, sizeof search_,
                                                 ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::PopAllowKeyboardFocus();
  if (searched) {
    for (int id : ids)
      if (NameMatches(t.Def(id).name, search_)) {
        g.Select(id);
        break;
      }
    search_[0] = 0;
  }
  Typed();
  ImGui::BeginChild("list");
  Kind group = Kind::kEmpty;
  for (int id : ids) {
    const MaterialDef& m = t.Def(id);
    if (!NameMatches(m.name, search_)) continue;
    if (m.kind != group) {
      group = m.kind;
      ImGui::TextDisabled("%s", KindTitle(group));
    }
    ImGui::PushID(id);
    ImGui::ColorButton("##swatch", Color(m.color),
                       ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoBorder,
                       ImVec2(18, 18));
    ImGui::SameLine();
    int key = 0;
    for (size_t i = 0; i < g.hotbar.size(); ++i)
      if (g.hotbar[i] == id) key = static_cast<int>(i) + 1;
    char label[96];
    if (key > 0)
      std::snprintf(label, sizeof label, "%d  %s", key, m.name.c_str());
    else
      std::snprintf(label, sizeof label, "   %s", m.name.c_str());
    if (ImGui::Selectable(label, g.material == id, 0, ImVec2(0, 18))) g.Select(id);
    if (ImGui::IsItemHovered() && !m.description.empty())
      ImGui::SetTooltip("%s", m.description.c_str());
    ImGui::PopID();
  }
  ImGui::EndChild();
  materials_ = BoxOfWindow();
  ImGui::End();
}

//-----------------------------------------------------------------------------
// [SECTION] HUD, brush outline and messages
//-----------------------------------------------------------------------------

std::vector<std::string> Panels::HudLines(const Game& g, const View& view, const Cursor& c) const {
  const MaterialTable& t = *g.table;
  std::vector<std::string> lines;
  std::string brush = Fmt("%s   %s   size %d %s", t.Def(g.material).name.c_str(), ToolName(g.tool),
                          g.brush.radius, g.brush.square ? "square" : "round");
  // The wind and the spark lay no material down: the brush's size is all they take from it.
  if (g.tool == Tool::kWind) brush = Fmt("wind brush   size %d", g.brush.radius);
  if (g.tool == Tool::kSpark)
    brush = Fmt("spark brush   size %d %s", g.brush.radius, g.brush.square ? "square" : "round");
  const bool paints = g.tool != Tool::kWind && g.tool != Tool::kSpark;
  if (g.tool == Tool::kBody && !g.options.bodies) brush += "   (bodies are off)";
  if (paints && g.PaintsFan())
    brush += std::string("   blows ") + io::kDirectionNames[g.fan_direction];
  if (paints && g.over == Over::kEmpty) brush += "   over empty";
  if (paints && g.over == Over::kMaterial) brush += "   over " + t.Def(g.over_material).name;
  lines.push_back(brush);
  if (g.world->Inside(c.cx, c.cy)) {
    const Cell& cell = g.world->At(c.cx, c.cy);
    const MaterialDef& m = t.Def(cell.material);
    const std::string state = m.kind == Kind::kEmpty ? "" : std::string(", ") + StateName(m.kind);
    std::string under =
        Fmt("(%d, %d)  %s%s%s, %.0f \xc2\xb0"
            "C",
            c.cx, c.cy, m.name.c_str(), state.c_str(), cell.Burning() ? ", burning" : "",
            static_cast<double>(g.world->SensedTemperature(c.cx, c.cy)));
    const std::string charge = ChargeText(*g.world, c.cx, c.cy);
    if (!charge.empty()) under += ", " + charge;
    if (view.look == Look::kAir) under += "   " + AirText(*g.world, c.cx, c.cy);
    lines.push_back(under);
  } else {
    lines.push_back("the mouse is outside the world");
  }
  const std::string bodies =
      g.options.bodies ? "   bodies " + Grouped(g.census.bodies) : std::string();
  lines.push_back(Fmt("moving %s   static %s%s   step %llu%s", Grouped(g.census.moving).c_str(),
                      Grouped(g.census.fixed).c_str(), bodies.c_str(),
                      static_cast<unsigned long long>(g.ShownStep()),
                      g.paused || Modal() ? "   PAUSED" : ""));
  std::string figures = Fmt("%.0f fps   %.0f steps/s   step %.2f ms   draw %.1f ms", g.fps,
                            g.steps_per_s, g.step_ms.value(), g.render_ms.value());
  std::string flags;
  if (view.look != Look::kMaterials) flags += std::string("   ") + LookName(view.look);
  if (clip_.Recording()) flags += "   recording GIF";
  if (g.muted) flags += "   muted";
  if (g.replaying && !g.replay_reported) flags += "   replaying";
  lines.push_back(figures + flags);
  return lines;
}

void Panels::Hud(Game& g, const View& view, const Cursor& cursor) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float w = std::max(40.0f, vp->Size.x - kSidebar);
  ImGui::SetNextWindowPos(ImVec2(kSidebar, vp->Size.y), ImGuiCond_Always, ImVec2(0, 1));
  ImGui::SetNextWindowSizeConstraints(ImVec2(w, 0), ImVec2(w, FLT_MAX));
  ImGui::Begin("##hud", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoFocusOnAppearing |
                   ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoBringToFrontOnFocus);
  // The heat and air views' legend, under the world and never over it: twice its pixels when
  // the HUD is wide enough. Its room is kept in every view, so the world does not move when a
  // view with a legend is shown.
  legend_box_ = Box{};
  const float k = std::clamp(std::floor((w - 16) / kLegendWidth), 1.0f, 2.0f);
  const ImVec2 size(kLegendWidth * k, render::kLegendRows * k);
  if (legend_) {
    ImGui::Image(legend_, size);
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    legend_box_ = Box{a.x, a.y, b.x - a.x, b.y - a.y};
  } else {
    ImGui::Dummy(size);
  }
  ImGui::PushTextWrapPos(0.0f);  // wrap at the window's edge
  for (const std::string& line : HudLines(g, view, cursor)) ImGui::TextUnformatted(line.c_str());
  ImGui::PopTextWrapPos();
  hud_ = BoxOfWindow();
  ImGui::End();
  // The world is fitted above the HUD; it only grows (until the window is resized), so that
  // the world does not jump when a line wraps.
  hud_reserve_ = std::max(hud_reserve_, hud_.h);
}

void Panels::DrawBrush(const Game& g, const View& view, const Cursor& c) {
  if (!c.on_canvas && !c.dragging) return;
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const ImU32 ink = IM_COL32(255, 255, 255, 230), shadow = IM_COL32(0, 0, 0, 170);
  const float s = view.scale;
  const float r = static_cast<float>(g.brush.radius);
  // The outline of one dab centred on the cell (x, y): every cell it paints lies inside.
  auto dab = [&](int x, int y) {
    const float cx = view.ScreenX(static_cast<float>(x) + 0.5f);
    const float cy = view.ScreenY(static_cast<float>(y) + 0.5f);
    const float half = std::max((r + 0.5f) * s, 3.0f);
    if (g.brush.square) {
      draw->AddRect(ImVec2(cx - half - 1, cy - half - 1), ImVec2(cx + half + 1, cy + half + 1),
                    shadow, 0, 0, 1.0f);
      draw->AddRect(ImVec2(cx - half, cy - half), ImVec2(cx + half, cy + half), ink, 0, 0, 1.0f);
    } else {
      draw->AddCircle(ImVec2(cx, cy), half + 1, shadow, 0, 1.0f);
      draw->AddCircle(ImVec2(cx, cy), half, ink, 0, 1.0f);
    }
  };
  if (c.dragging && c.drag_tool == Tool::kRect) {
    const float x0 = view.ScreenX(static_cast<float>(std::min(c.start_x, c.cx)));
    const float y0 = view.ScreenY(static_cast<float>(std::min(c.start_y, c.cy)));
    const float x1 = view.ScreenX(static_cast<float>(std::max(c.start_x, c.cx) + 1));
    const float y1 = view.ScreenY(static_cast<float>(std::max(c.start_y, c.cy) + 1));
    draw->AddRectFilled(ImVec2(x0, y0), ImVec2(x1, y1), IM_COL32(255, 255, 255, 40));
    draw->AddRect(ImVec2(x0 - 1, y0 - 1), ImVec2(x1 + 1, y1 + 1), shadow, 0, 0, 1.0f);
    draw->AddRect(ImVec2(x0, y0), ImVec2(x1, y1), ink, 0, 0, 1.0f);
    return;
  }
  if (c.dragging && c.drag_tool == Tool::kLine) {
    const ImVec2 a(view.ScreenX(static_cast<float>(c.start_x) + 0.5f),
                   view.ScreenY(static_cast<float>(c.start_y) + 0.5f));
    const ImVec2 b(view.ScreenX(static_cast<float>(c.cx) + 0.5f),
                   view.ScreenY(static_cast<float>(c.cy) + 0.5f));
    draw->AddLine(a, b, IM_COL32(255, 255, 255, 60), std::max((2 * r + 1) * s, 1.0f));
    draw->AddLine(a, b, ink, 1.0f);
    dab(c.start_x, c.start_y);
  }
  // The body being drawn, in its material's colour: it is painted when the button is let go.
  if (!g.body_stroke.empty()) {
    const uint32_t rgb = g.table->Def(g.material).color;
    const ImU32 fill = IM_COL32((rgb >> 16) & 255, (rgb >> 8) & 255, rgb & 255, 170);
    const float half = std::max((r + 0.5f) * s, 1.0f);
    for (const Game::Segment& seg : g.body_stroke) {
      const ImVec2 a(view.ScreenX(static_cast<float>(seg.x0) + 0.5f),
                     view.ScreenY(static_cast<float>(seg.y0) + 0.5f));
      const ImVec2 b(view.ScreenX(static_cast<float>(seg.x1) + 0.5f),
                     view.ScreenY(static_cast<float>(seg.y1) + 0.5f));
      draw->AddLine(a, b, fill, 2 * half);
      if (g.brush.square)
        draw->AddRectFilled(ImVec2(b.x - half, b.y - half), ImVec2(b.x + half, b.y + half), fill);
      else
        draw->AddCircleFilled(b, half, fill);
    }
  }
  const bool fan_tool = g.tool == Tool::kBrush || g.tool == Tool::kLine || g.tool == Tool::kRect;
  if (fan_tool && g.PaintsFan()) {
    // The way the fans painted here will blow: an arrow from the middle of the brush.
    static constexpr float kWays[8][2] = {
        {0, -1}, {0.7071f, -0.7071f}, {1, 0},  {0.7071f, 0.7071f},
        {0, 1},  {-0.7071f, 0.7071f}, {-1, 0}, {-0.7071f, -0.7071f}};
    const float* d = kWays[g.fan_direction & 7];
    const ImVec2 from(view.ScreenX(static_cast<float>(c.cx) + 0.5f),
                      view.ScreenY(static_cast<float>(c.cy) + 0.5f));
    const float len = std::max((r + 0.5f) * s, 6.0f) + 12.0f;
    const ImVec2 tip(from.x + d[0] * len, from.y + d[1] * len);
    const ImVec2 l(tip.x - d[0] * 7 - d[1] * 5, tip.y - d[1] * 7 + d[0] * 5);
    const ImVec2 rr(tip.x - d[0] * 7 + d[1] * 5, tip.y - d[1] * 7 - d[0] * 5);
    for (const auto& [col, w] : {std::pair{shadow, 4.0f}, std::pair{ink, 2.0f}}) {
      draw->AddLine(from, tip, col, w);
      draw->AddLine(tip, l, col, w);
      draw->AddLine(tip, rr, col, w);
    }
  }
  if (g.tool == Tool::kFill && !c.dragging) {
    const float cx = view.ScreenX(static_cast<float>(c.cx) + 0.5f);
    const float cy = view.ScreenY(static_cast<float>(c.cy) + 0.5f);
    draw->AddLine(ImVec2(cx - 8, cy), ImVec2(cx + 8, cy), ink, 1.0f);
    draw->AddLine(ImVec2(cx, cy - 8), ImVec2(cx, cy + 8), ink, 1.0f);
    return;
  }
  dab(c.cx, c.cy);
}

void Panels::Message(Game& g) {
  message_ = Box{};
  message_shown_.clear();
  if (g.message.empty() || std::chrono::steady_clock::now() >= g.message_until) {
    message_frames_ = 0;
    return;
  }
  // A window that fits its text takes its size from the frame before: the log reports a
  // message from its second frame, when it is drawn at its own size.
  message_frames_ = g.message == message_last_ && message_frames_ > 0 ? message_frames_ + 1 : 1;
  message_last_ = g.message;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float canvas_w = std::max(60.0f, vp->Size.x - kSidebar);
  const float pad = ImGui::GetStyle().WindowPadding.x;
  const float max_text = canvas_w - 16 - 2 * pad;
  const float text_w = std::min(ImGui::CalcTextSize(g.message.c_str()).x, max_text);
  ImGui::SetNextWindowPos(ImVec2(kSidebar + canvas_w / 2, 8), ImGuiCond_Always, ImVec2(0.5f, 0));
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("##message", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoFocusOnAppearing |
                   ImGuiWindowFlags_NoNav);
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + text_w + 1);
  ImGui::TextUnformatted(g.message.c_str());
  ImGui::PopTextWrapPos();
  if (message_frames_ >= 2) message_ = BoxOfWindow(), message_shown_ = g.message;
  ImGui::End();
}

void Panels::Help() {
  // As wide as the canvas allows, the descriptions wrapped, and scrolling if the window is too
  // short for them all: nothing is cut off.
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float w = std::min(620.0f, std::max(200.0f, vp->Size.x - kSidebar - 20));
  const float h = std::min(560.0f, std::max(100.0f, vp->Size.y - 50 - hud_reserve_));
  ImGui::SetNextWindowPos(ImVec2(kSidebar + 10, 40), ImGuiCond_Always);
  // As tall as the keys need (measured last frame), or as the window allows, then scrolling.
  const float need = help_content_ > 0 ? help_content_ : h;
  ImGui::SetNextWindowSize(ImVec2(w, std::min(need, h)), ImGuiCond_Always);
  ImGui::Begin("Keys", &show_help, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize);
  if (ImGui::BeginTable("keys", 2)) {
    ImGui::TableSetupColumn("key", ImGuiTableColumnFlags_WidthFixed,
                            ImGui::CalcTextSize("ctrl+z / ctrl+y").x);
    ImGui::TableSetupColumn("what", ImGuiTableColumnFlags_WidthStretch);
    for (const KeyBinding& k : Keymap()) {
      if (k.words[0] == '\0') continue;  // another binding's words say it
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(KeyLabel(k).c_str());
      ImGui::TableNextColumn();
      ImGui::TextWrapped("%s", k.words);
    }
    ImGui::EndTable();
  }
  help_content_ = ImGui::GetCursorPosY() + ImGui::GetStyle().WindowPadding.y;
  help_ = BoxOfWindow();
  ImGui::End();
}

void Panels::Draw(Game& g, View& view, const Cursor& cursor) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  if (vp->Size.x != window_.w || vp->Size.y != window_.h) {
    hud_reserve_ = hud_.h > 0 ? std::min(hud_reserve_, hud_.h) : hud_reserve_;
    window_ = Box{0, 0, vp->Size.x, vp->Size.y};
  }
  typing_ = false;
  Tools(g);
  Palette(g);
  Hud(g, view, cursor);
  if (show_help) Help();
  Dialogs(g);
  Message(g);
}

//-----------------------------------------------------------------------------
// [SECTION] Dialogs
//-----------------------------------------------------------------------------

void Panels::Ask(Dialog kind, const Game& g) {
  dialog_ = kind;
  focus_path_ = true;
  ++field_serial_;  // fresh fields: nothing typed in an earlier dialog comes back
  if (kind == Dialog::kSave) {
    // A fresh name by default, so saving never overwrites an earlier world by accident.
    const std::string prefix = folder.empty() || folder == "." ? "" : folder + "/";
    char name[64];
    const std::time_t t = std::time(nullptr);
    std::strftime(name, sizeof name, "world-%Y%m%d-%H%M%S.sand", std::localtime(&t));
    std::snprintf(path_, sizeof path_, "%s%s", prefix.c_str(), name);
  } else if (kind == Dialog::kOpen) {
    path_[0] = 0;
    ListFolder(g);
  } else if (kind == Dialog::kNew) {
    std::snprintf(size_, sizeof size_, "%dx%d", g.world->Width(), g.world->Height());
  }
}

void Panels::Typed() {
  typing_ |= ImGui::IsItemActive();
  if (ImGui::IsItemActivated()) ++focused_;
}

std::string Panels::InFolder(const std::string& path) const {
  if (path.empty() || path[0] == '/' || listed_.empty() || listed_ == ".") return path;
  return listed_ + "/" + path;
}

void Panels::ListFolder(const Game& g) {
  listed_ = folder.empty() ? "." : folder;
  files_ = ListWorlds(listed_, g.table);
  in_folder_ = files_.size();
  // Then sandfall's own scenes (and creations), unless they are the folder listed.
  char here[PATH_MAX], there[PATH_MAX];
  const bool listed_real = ::realpath(listed_.c_str(), here) != nullptr;
  for (const char* sub : {"", "/creations"}) {
    const std::string dir = std::string(SANDFALL_SCENES_DIR) + sub;
    if (!IsFolder(dir) ||
        (listed_real && ::realpath(dir.c_str(), there) && std::string(here) == there))
      continue;
    for (WorldFile& f : ListWorlds(dir, g.table)) {
      f.name = std::string("scenes") + sub + "/" + f.name;
      files_.push_back(std::move(f));
    }
  }
  if (free_textures) free_textures();
  thumbnails_.clear();
  for (const WorldFile& f : files_)
    thumbnails_.push_back(make_texture && f.thumbnail.width > 0 ? make_texture(f.thumbnail)
                                                                : nullptr);
  file_choice_ = -1;
}

std::string Panels::PathOfFile(size_t i) const {
  return i < in_folder_ ? files_[i].name : files_[i].path;
}

int Panels::PathCallback(ImGuiInputTextCallbackData* data) {
  // Up and down in the path field walk the file list, so the keyboard alone can pick a file.
  auto* self = static_cast<Panels*>(data->UserData);
  if (data->EventFlag != ImGuiInputTextFlags_CallbackHistory || self->files_.empty()) return 0;
  const int n = static_cast<int>(self->files_.size());
  int& i = self->file_choice_;
  if (data->EventKey == ImGuiKey_UpArrow) i = i <= 0 ? 0 : i - 1;
  if (data->EventKey == ImGuiKey_DownArrow) i = std::min(i + 1, n - 1);
  data->DeleteChars(0, data->BufTextLen);
  data->InsertChars(0, self->PathOfFile(static_cast<size_t>(i)).c_str());
  return 0;
}

/// One world of the open dialog's list: its thumbnail, name, size and time.
void Panels::FileRow(size_t i, bool enter, bool& go) {
  const WorldFile& f = files_[i];
  ImGui::TableNextRow(0, kThumbnailSide + 4);
  ImGui::TableNextColumn();
  if (void* t = thumbnails_[i])
    ImGui::Image(
        t, ImVec2(static_cast<float>(f.thumbnail.width), static_cast<float>(f.thumbnail.height)));
  ImGui::TableNextColumn();
  ImGui::PushID(static_cast<int>(i));
  const bool chosen = file_choice_ == static_cast<int>(i);
  if (ImGui::Selectable(f.name.c_str(), chosen,
                        ImGuiSelectableFlags_SpanAllColumns | ImGuiSelectableFlags_AllowDoubleClick,
                        ImVec2(0, kThumbnailSide))) {
    file_choice_ = static_cast<int>(i);
    std::snprintf(path_, sizeof path_, "%s", PathOfFile(i).c_str());
    if (ImGui::IsMouseDoubleClicked(0)) go = true;
  }
  if (chosen && enter) ImGui::SetScrollHereY();
  ImGui::PopID();
  ImGui::TableNextColumn();
  ImGui::Text("%dx%d", f.width, f.height);
  ImGui::TableNextColumn();
  char when[32];
  const std::time_t t = static_cast<std::time_t>(f.modified);
  std::strftime(when, sizeof when, "%Y-%m-%d %H:%M", std::localtime(&t));
  ImGui::TextUnformatted(when);
}

void Panels::OpenDialog(Game& g) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float w = std::min(560.0f, vp->Size.x - 40);
  ImGui::TextUnformatted("a world (.sand: everything) or a scene PNG (materials only)");
  if (focus_path_) ImGui::SetKeyboardFocusHere(), focus_path_ = false;
  ImGui::SetNextItemWidth(w);
  const bool enter = ImGui::InputTextWithHint(
      "##path", "a name in this folder, or any path", path_, sizeof path_,
      ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CallbackHistory,
      &Panels::PathCallback, this);
  Typed();
  bool go = enter;
  ImGui::TextDisabled("%s: %zu worlds, newest first; then sandfall's scenes (up/down)",
                      listed_.c_str(), in_folder_);
  const float list_h = std::clamp(vp->Size.y - 220, 60.0f, 360.0f);
  if (ImGui::BeginTable(
          "files", 4,
          ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersOuter,
          ImVec2(w, list_h))) {
    ImGui::TableSetupColumn("picture", ImGuiTableColumnFlags_WidthFixed, kThumbnailSide);
    ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("size", ImGuiTableColumnFlags_WidthFixed, 80);
    ImGui::TableSetupColumn("saved", ImGuiTableColumnFlags_WidthFixed, 110);
    for (size_t i = 0; i < files_.size(); ++i) FileRow(i, enter, go);
    ImGui::EndTable();
  }
  if (ImGui::Button("open")) go = true;
  if (go && path_[0] != 0) {
    const std::string path = InFolder(path_);
    if (IsFolder(path)) {
      folder = path;  // a folder typed in: list it
      ListFolder(g);
      path_[0] = 0;
      ++field_serial_;
      focus_path_ = true;
    } else {
      if (g.Open(path)) folder = FolderOf(path);
      dialog_ = Dialog::kNone;
      ImGui::CloseCurrentPopup();
    }
  }
}

void Panels::NewDialog(Game& g) {
  ImGui::TextUnformatted("a new, empty world: pick a size or type one (width x height)");
  int chosen_w = 0, chosen_h = 0;
  for (size_t i = 0; i < std::size(kPresets); ++i) {
    if (i % 4 != 0) ImGui::SameLine();
    if (ImGui::Button(kPresets[i], ImVec2(100, 0))) ParseWxH(kPresets[i], chosen_w, chosen_h);
  }
  if (focus_path_) ImGui::SetKeyboardFocusHere(), focus_path_ = false;
  ImGui::SetNextItemWidth(160);
  bool enter =
      ImGui::InputText("##size", size_, sizeof size_,
                       ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
  Typed();
  ImGui::SameLine();
  enter |= ImGui::Button("make");
  if (enter) {
    int w = 0, h = 0;
    if (ParseWxH(size_, w, h)) {
      chosen_w = w, chosen_h = h;
    } else {
      g.Say(std::string("a size is width x height, e.g. 800x600, not \"") + size_ + "\"", 8.0);
    }
  }
  if (chosen_w > 0) {
    g.NewWorld(chosen_w, chosen_h);
    dialog_ = Dialog::kNone;
    ImGui::CloseCurrentPopup();
  }
}

void Panels::Dialogs(Game& g) {
  if (dialog_ == Dialog::kNone) return;
  const char* title = dialog_ == Dialog::kOpen   ? "Open a world"
                      : dialog_ == Dialog::kSave ? "Save the world (the game waits)"
                                                 : "New world";
  ImGui::OpenPopup(title);
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Size.x / 2, vp->Size.y / 2), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(vp->Size.x - 10, vp->Size.y - 10));
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::PushID(field_serial_);
  if (dialog_ == Dialog::kOpen) {
    OpenDialog(g);
  } else if (dialog_ == Dialog::kNew) {
    NewDialog(g);
  } else {
    ImGui::TextUnformatted("file: a world (.sand, everything) or a scene PNG (materials only)");
    if (focus_path_) ImGui::SetKeyboardFocusHere(), focus_path_ = false;
    ImGui::SetNextItemWidth(std::min(420.0f, vp->Size.x - 40));
    const bool enter =
        ImGui::InputText("##path", path_, sizeof path_, ImGuiInputTextFlags_EnterReturnsTrue);
    Typed();
    if (enter || ImGui::Button("save")) {
      if (g.Save(path_)) folder = FolderOf(path_);
      dialog_ = Dialog::kNone;
      ImGui::CloseCurrentPopup();
    }
  }
  if (dialog_ != Dialog::kNone) {
    ImGui::SameLine();
    if (ImGui::Button("cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
      dialog_ = Dialog::kNone;
      ImGui::CloseCurrentPopup();
    }
  }
  ImGui::PopID();
  ImGui::EndPopup();
}

//-----------------------------------------------------------------------------
// [SECTION] Log
//-----------------------------------------------------------------------------

std::string Panels::Log(const Game& g, const View& view, const Cursor& c) const {
  std::ostringstream o;
  auto box = [&](const char* key, const Box& b) {
    o << key << "=" << std::lround(b.x) << " " << std::lround(b.y) << " " << std::lround(b.w) << " "
      << std::lround(b.h) << "\n";
  };
  const MaterialTable& t = *g.table;
  o << "world=" << g.world->Width() << " " << g.world->Height() << "\n";
  o << "step=" << g.ShownStep() << "\n";
  o << "paused=" << (g.paused || Modal() ? 1 : 0) << "\n";
  o << "material=" << t.Def(g.material).name << "\n";
  o << "tool=" << ToolName(g.tool) << "\n";
  o << "view=" << (view.look == Look::kMaterials ? "materials" : LookName(view.look)) << "\n";
  o << "size=" << g.brush.radius << "\n";
  o << "shape=" << (g.brush.square ? "square" : "round") << "\n";
  o << "fan_direction=" << io::kDirectionNames[g.fan_direction & 7] << "\n";
  o << "hotbar=";
  for (int id : g.hotbar) o << (id > 0 ? t.Def(id).name : "-") << " ";
  o << "\n";
  o << "cursor=" << c.cx << " " << c.cy << " " << (c.on_canvas ? 1 : 0) << "\n";
  o << "moving=" << g.census.moving << "\nstatic=" << g.census.fixed << "\n";
  o << "bodies=" << g.census.bodies << "\nbodies_on=" << (g.options.bodies ? 1 : 0) << "\n";
  o << "muted=" << (g.muted ? 1 : 0) << "\n";
  o << "rate=" << g.rate << "\n";
  box("rate_slider", rate_slider_);
  box("fan_slider", fan_slider_);
  box("bodies_button", bodies_button_);
  o << "gif=" << (clip_.Recording() ? 1 : 0) << "\n";
  o << "scale=" << view.scale << "\nfit=" << (view.fit ? 1 : 0) << "\nfitted=" << view.Fitted()
    << "\n";
  box("window", window_);
  box("canvas", view.canvas);
  box("world_rect", view.world);
  box("tools", tools_);
  o << "tools_scroll=" << tools_scroll_ << "\ntools_clipped=" << (clipped_ ? 1 : 0) << "\n";
  box("materials", materials_);
  box("hud", hud_);
  box("legend", legend_box_);
  const std::vector<std::string> lines = HudLines(g, view, c);
  for (size_t i = 0; i < lines.size(); ++i) o << "hud" << i + 1 << "=" << lines[i] << "\n";
  box("message", message_);
  box("help", show_help ? help_ : Box{});
  o << "message_text=" << message_shown_ << "\n";
  o << "dialog="
    << (dialog_ == Dialog::kOpen   ? "open"
        : dialog_ == Dialog::kSave ? "save"
        : dialog_ == Dialog::kNew  ? "new"
                                   : "none")
    << "\n";
  o << "typing=" << (typing_ ? 1 : 0) << "\nfocus=" << focused_ << "\n";
  o << "files=";
  for (const WorldFile& f : files_) o << f.name << ":" << f.width << "x" << f.height << " ";
  o << "\nfolder=" << folder << "\n";
  return o.str();
}

}  // namespace sandfall::app
