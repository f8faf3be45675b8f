// glass view's overlay (view_overlay.hpp).
#include "view_overlay.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <thread>

#include <pipeline/options.hpp>
#include <scene/scene.hpp>
#include <scene/settings.hpp>
#include <image.hpp>

#include "overrides.hpp"

namespace glass_cli {

namespace {

// A linear colour as the window shows it (encode_srgb8_table, as the image's bytes are).
ImU32 window_color(const glass::vec4& c, int alpha = 255) {
  return IM_COL32(glass::encode_srgb8_table(c.r), glass::encode_srgb8_table(c.g), glass::encode_srgb8_table(c.b), alpha);
}

std::string triple(const glass::vec3& v) {
  return glass::number_text(v.x) + ", " + glass::number_text(v.y) + ", " + glass::number_text(v.z);
}

void row(const char* name, const std::string& value) {
  ImGui::TableNextRow();
  ImGui::TableSetColumnIndex(0);
  ImGui::TextUnformatted(name);
  ImGui::TableSetColumnIndex(1);
  ImGui::TextUnformatted(value.c_str());
}

bool tab(const char* label, OverlayTab which, std::optional<OverlayTab> select) {
  return ImGui::BeginTabItem(label, nullptr, select == which ? ImGuiTabItemFlags_SetSelected : 0);
}

void frame_tab(const ViewState& s) {
  ImGui::Text("%s, %dx%d", s.name.c_str(), s.width, s.height);
  if (!s.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 110, 100, 255));
    ImGui::TextWrapped("The scene file has an error; the last good scene stays on screen:\n%s", s.error.c_str());
    ImGui::PopStyleColor();
  }
  if (!s.warnings.empty()) {  // what loading let pass, as glass render prints it
    ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(240, 200, 90, 255));
    ImGui::Text("%zu warning%s (also on stderr):", s.warnings.size(), s.warnings.size() == 1 ? "" : "s");
    for (const std::string& w : s.warnings) ImGui::TextWrapped("%s", w.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::Separator();
  if (s.frame.samples > 0)
    ImGui::Text("this image: %d sample%s per pixel, %.1f ms (render %.1f)", s.frame.samples,
                s.frame.samples == 1 ? "" : "s", 1000 * s.frame.seconds, 1000 * s.frame.render_seconds);
  if (!s.moving_seconds.empty()) {
    double sum = 0;
    for (const double t : s.moving_seconds) sum += t;
    const double mean = sum / double(s.moving_seconds.size());
    ImGui::Text("moving, 1 sample: %.1f ms a frame, %.1f fps (the last %zu)", 1000 * mean, 1 / mean, s.moving_seconds.size());
  }
  if (ImGui::BeginTable("settings", 2, ImGuiTableFlags_RowBg)) {
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    row("view", glass::view_name(s.view));
    row("shading", s.shading < 0 ? "as the scene says" : glass::shading_model_name(kShadingModels[std::size_t(s.shading)]));
    row("filter", s.filter < 0 ? "as the scene says" : std::string(kFilters[std::size_t(s.filter)]));
    row("rasterizer", std::string(rasterizer_name(s.rasterizer)));
    row("colour target", glass::color_format_name(s.scene.settings.color_format));
    row("threads", s.threads == 1 ? "1 (the single-threaded mode)"
                                  : s.threads == 0 ? "all cores (" + std::to_string(cores) + ")" : std::to_string(s.threads));
    const int tile = glass::DrawOptions{}.tile_size;  // render() draws with the default
    row("tiles", s.threads == 1 ? "none (one thread draws in order)"
                                : std::to_string(tile) + " x " + std::to_string(tile) + " pixels");
    row("samples at rest", std::to_string(s.rest_samples));
    row("eye", triple(s.scene.camera.eye));
    row("target", triple(s.scene.camera.target));
    if (s.has_light) row("first light", triple(s.scene.lights.points.front().position));
    ImGui::EndTable();
  }
  ImGui::Separator();
  ImGui::TextUnformatted("shader variant of each object (only what its material uses)");
  if (ImGui::BeginTable("variants", 2, ImGuiTableFlags_RowBg)) {
    for (std::size_t i = 0; i < s.frame.variants.size(); ++i) {
      std::string name = i < s.scene.objects.size() ? s.scene.objects[i].name : std::string();
      if (name.empty()) name = "object " + std::to_string(i);
      row(name.c_str(), s.frame.variants[i]);
    }
    ImGui::EndTable();
  }
}

void statistics_tab(const ViewState& s) {
  ImGui::Text("the last frame (%d sample%s per pixel)", s.frame.samples, s.frame.samples == 1 ? "" : "s");
  ImGui::TextUnformatted("pipeline");
  if (ImGui::BeginTable("stats", 2, ImGuiTableFlags_RowBg)) {
    for (const auto& [name, member] : glass::kDrawStatFields) row(name, std::to_string(s.frame.stats.*member));
    ImGui::EndTable();
  }
  ImGui::TextUnformatted("simulated effects (0: the scene does not use it)");
  if (ImGui::BeginTable("counters", 2, ImGuiTableFlags_RowBg)) {
    for (const auto& [name, member] : glass::kCounterFields) row(name, std::to_string(s.frame.counters.*member));
    ImGui::EndTable();
  }
}

// The pixels about the selected one, a cell each: the pixel's colour; a dot at its centre in the
// colour of the triangle that owns the centre (the triangle_ids view; none: a hollow ring); the
// edges of every triangle that reached the selected pixel (white: the last one written). A centre
// exactly on a shared edge goes to one triangle only: the top-left rule, made visible.
void magnifier(const Selection& sel) {
  constexpr float kCell = 22;
  const int n = 2 * kMagnifierRadius + 1;
  const ImVec2 o = ImGui::GetCursorScreenPos();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float side = kCell * float(n);
  ImGui::Dummy(ImVec2(side, side));
  draw->PushClipRect(o, ImVec2(o.x + side, o.y + side), true);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::size_t k = std::size_t(j * n + i);
      const ImVec2 a(o.x + kCell * float(i), o.y + kCell * float(j)), b(a.x + kCell, a.y + kCell);
      const glass::vec4 c = sel.colors[k];
      draw->AddRectFilled(a, b, c.a > 0 || c != glass::vec4(0) ? window_color(c) : IM_COL32(40, 40, 40, 255));
      draw->AddRect(a, b, IM_COL32(0, 0, 0, 90));
      const ImVec2 centre(a.x + kCell / 2, a.y + kCell / 2);
      if (sel.owners[k].a > 0) {
        draw->AddCircleFilled(centre, 5.0f, IM_COL32(255, 255, 255, 255));
        draw->AddCircleFilled(centre, 3.8f, window_color(sel.owners[k]));
      } else {  // no triangle owns this centre: a small cross
        draw->AddLine(ImVec2(centre.x - 3, centre.y - 3), ImVec2(centre.x + 3, centre.y + 3), IM_COL32(160, 160, 160, 255));
        draw->AddLine(ImVec2(centre.x - 3, centre.y + 3), ImVec2(centre.x + 3, centre.y - 3), IM_COL32(160, 160, 160, 255));
      }
    }
  const float r = float(kMagnifierRadius);
  const ImVec2 mid(o.x + kCell * r, o.y + kCell * r);
  draw->AddRect(mid, ImVec2(mid.x + kCell, mid.y + kCell), IM_COL32(255, 220, 0, 255), 0, 0, 2);
  // Window coordinates: the selected pixel's top left corner is (x, y), its centre (x + 0.5, y + 0.5).
  const auto at = [&](const glass::vec2& w) {
    return ImVec2(o.x + kCell * (w.x - float(sel.pixel.x) + r), o.y + kCell * (w.y - float(sel.pixel.y) + r));
  };
  int last_written = -1;
  for (std::size_t f = 0; f < sel.trace.fragments.size(); ++f)
    if (sel.trace.fragments[f].written) last_written = int(f);
  for (std::size_t f = 0; f < sel.trace.fragments.size(); ++f) {
    const auto& w = sel.trace.fragments[f].window;
    const ImU32 color = int(f) == last_written ? IM_COL32(255, 255, 255, 255) : IM_COL32(150, 150, 150, 200);
    for (int e = 0; e < 3; ++e) draw->AddLine(at(w[std::size_t(e)]), at(w[std::size_t((e + 1) % 3)]), color, 1.5f);
  }
  draw->PopClipRect();
}

OverlayAction pixel_tab(const ViewState& s) {
  if (!s.selection) {
    ImGui::TextWrapped("Click a pixel of the image to read its history: every fragment that reached it, in draw order "
                       "(triangle, barycentrics, depth test, varyings, the shader's trace() values, the colour written).");
    return OverlayAction::none;
  }
  const Selection& sel = *s.selection;
  const glass::vec4 c = sel.colors[sel.colors.size() / 2];
  ImGui::Text("pixel %d, %d: %zu fragment%s; colour %s, %s, %s", sel.pixel.x, sel.pixel.y, sel.trace.fragments.size(),
              sel.trace.fragments.size() == 1 ? "" : "s", glass::number_text(c.r).c_str(), glass::number_text(c.g).c_str(),
              glass::number_text(c.b).c_str());
  OverlayAction action = OverlayAction::none;
  if (ImGui::Button("Save as JSON (j)")) action = OverlayAction::save_trace;
  if (s.selection_stale) {
    ImGui::SameLine();
    ImGui::TextUnformatted("(updating when the view rests)");
  }
  magnifier(sel);
  ImGui::TextWrapped("dots: the triangle that owns each pixel centre, in the triangle_ids view's colours (none: a cross); lines: the edges of the triangles "
                     "that reached this pixel (white: the last written)");
  ImGui::BeginChild("trace", ImVec2(0, 0), true, ImGuiWindowFlags_HorizontalScrollbar);
  ImGui::TextUnformatted(sel.text.c_str());
  ImGui::EndChild();
  return action;
}

void keys_tab() {
  // The keys as wide as the longest; what they do takes the rest of the panel and wraps there.
  // (A table fitted to its content gave the wrapped column no width: one character a line.)
  if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
    ImGui::TableSetupColumn("keys", ImGuiTableColumnFlags_WidthFixed);
    ImGui::TableSetupColumn("what", ImGuiTableColumnFlags_WidthStretch);
    for (const KeyHelp& k : kKeyHelp) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextUnformatted(k.keys);
      ImGui::TableSetColumnIndex(1);
      ImGui::TextWrapped("%s", k.what);
    }
    ImGui::EndTable();
  }
}

}  // namespace

std::string view_help() {
  std::string text = "glass view: the mouse and the keys\n";
  for (const KeyHelp& k : kKeyHelp) {
    std::string keys = k.keys;
    keys.resize(std::max<std::size_t>(keys.size(), 24), ' ');
    text += "  " + keys + " " + k.what + "\n";
  }
  return text;
}

OverlayAction draw_overlay(const ViewState& s, std::optional<OverlayTab> select) {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(float(s.width), 0));
  ImGui::SetNextWindowSize(ImVec2(float(kPanelWidth), io.DisplaySize.y));
  ImGui::Begin("Glass", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoBringToFrontOnFocus);
  OverlayAction action = OverlayAction::none;
  if (ImGui::BeginTabBar("tabs")) {
    if (tab("Frame", OverlayTab::frame, select)) frame_tab(s), ImGui::EndTabItem();
    if (tab("Statistics", OverlayTab::statistics, select)) statistics_tab(s), ImGui::EndTabItem();
    if (tab("Pixel", OverlayTab::pixel, select)) action = pixel_tab(s), ImGui::EndTabItem();
    if (tab("Keys", OverlayTab::keys, select)) keys_tab(), ImGui::EndTabItem();
    ImGui::EndTabBar();
  }
  ImGui::End();
  if (s.selection) {  // the selected pixel, marked on the image (the overlay's: grab leaves it out)
    const ImVec2 p(float(s.selection->pixel.x), float(s.selection->pixel.y));
    ImGui::GetBackgroundDrawList()->AddRect(ImVec2(p.x - 3, p.y - 3), ImVec2(p.x + 4, p.y + 4), IM_COL32(255, 220, 0, 255));
  }
  return action;
}

}  // namespace glass_cli
