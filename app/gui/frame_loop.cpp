// frame_loop: layout + panels + central view for one frame. No GL calls here: the central view is
// drawn by render::Renderer, text and panels go through Dear ImGui.
#include "gui/frame_loop.hpp"

#include "gui/lessons/lesson.hpp"
#include "gui/panels.hpp"
#include "gui/presenter.hpp"
#include "lessons/story.hpp"
#include "render/camera.hpp"
#include "render/palette.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace skewlab::gui {

LessonView describeCentralView(const AppState& s) { return describeCurrentView(s); }

void applyAppStyle(float scale) {
  ImGui::StyleColorsLight();
  ImGuiStyle& style = ImGui::GetStyle();
  style = ImGuiStyle();
  ImGui::StyleColorsLight(&style);
  style.WindowRounding = 0.0f;
  // Square frames and grabs: ImGui draws a rounded one as a polygon with a one-pixel
  // anti-aliased fringe (some twenty thin triangles), a square one as two triangles; the panels
  // have a hundred-odd fields, buttons and sliders, and llvmpipe rasterises them on the CPU.
  style.FrameRounding = 0.0f;
  style.GrabRounding = 0.0f;
  style.WindowBorderSize = 1.0f;
  style.FramePadding = ImVec2(6.0f, 3.0f);
  style.ItemSpacing = ImVec2(7.0f, 5.0f);
  const glm::vec4 panel = render::palette::kPanelBackground;  // the hosts clear to it (see widgets.cpp, beginFixedWindow)
  style.Colors[ImGuiCol_WindowBg] = ImVec4(panel.r, panel.g, panel.b, 1.0f);
  style.Colors[ImGuiCol_TitleBgActive] = style.Colors[ImGuiCol_TitleBg];
  style.ScaleAllSizes(scale);
}

void drawCentralView(AppState& state, render::Renderer& renderer, const render::OverlayFonts& fonts, render::Viewport v,
                     int width, int height) {
  const LessonView view = describeCentralView(state);
  const std::vector<render::FrameDesc>& panels = view.panels;
  const int viewX = v.x, viewY = v.y, viewW = v.width, viewH = v.height;
  const float top = static_cast<float>(viewY), bottom = static_cast<float>(viewY + viewH);
  render::WorldBounds shared;
  for (const render::FrameDesc& f : panels) shared.add(render::frameBounds(f));
  for (const render::FrameDesc& f : view.framing) shared.add(render::frameBounds(f));
  const render::TextOverlay overlay{ImGui::GetBackgroundDrawList(), &fonts};
  const int count = static_cast<int>(panels.size());
  // Only the central view is multisampled (4x, an offscreen target the size of the view); the
  // framebuffer itself is single-sampled, so the ImGui panels cost a quarter of the fill.
  const render::PanelGrid grid = render::panelGrid(count);
  const render::Viewport area{viewX, viewY, viewW, viewH};
  renderer.beginView(area, {width, height}, 4);
  for (int i = 0; i < count; ++i)
    renderer.drawFrame(panels[static_cast<std::size_t>(i)], render::panelViewport(grid, i, area), {width, height}, overlay, shared);
  renderer.endView();
  state.viewText = renderer.textReports();
  // Dividers between the panels (render's), clipped to the view (the status bar below draws no
  // background quad that would hide the line's end).
  overlay.drawList->PushClipRect(ImVec2(static_cast<float>(viewX), top), ImVec2(static_cast<float>(viewX + viewW), bottom));
  for (int i = 0; i < count; ++i) render::drawPanelDividers(overlay.drawList, grid, i, area, {width, height}, render::kViewDividerPx);
  overlay.drawList->PopClipRect();
}

void drawAppFrame(AppState& state, render::Renderer& renderer, const render::OverlayFonts& fonts, int width, int height,
                  float dtSeconds) {
  ImGui::PushFont(fonts.ui);
  if (lessons::stateOf<lessons::StoryState>(state).presenting) {  // F5 / --story: the view large, the narration under it, nothing else
    drawPresenterFrame(state, renderer, fonts, width, height, dtSeconds);
    ImGui::PopFont();
    ++state.frameIndex;
    return;
  }
  handleShortcuts(state);
  advanceLessons(state, dtSeconds);
  evaluate(state);

  const float W = static_cast<float>(width), H = static_cast<float>(height);
  const float s = H / render::kReferenceHeight;
  const float text = s * fonts.uiScale;  // the side panels grow with their text, up to a cap
  const float bar = ImGui::GetFrameHeight();
  const float leftW = std::round(std::clamp(285.0f * text, 200.0f, W * 0.28f));
  const float rightW = std::round(std::clamp(410.0f * text, 260.0f, W * 0.36f));
  const float top = bar, bottom = H - bar;
  const float bodyH = bottom - top;

  showMainMenuBar(state);
  const float hierarchyH = std::round(bodyH * 0.36f);
  showHierarchyPanel(state, {0.0f, top, leftW, hierarchyH});
  showInspectorPanel(state, {0.0f, top + hierarchyH, leftW, bodyH - hierarchyH});
  const float policyH = std::round(bodyH * 0.31f * std::max(1.0f, fonts.uiScale));  // its summary must show
  showPolicyPanel(state, {W - rightW, top, rightW, policyH});
  showLessonTabs(state, {W - rightW, top + policyH, rightW, bodyH - policyH});
  showStatusBar(state, {0.0f, bottom, W, bar});
  showFilePopups(state);
  showHelpOverlay(state);

  // Edits made by the panels this frame show in this frame's view.
  evaluate(state);
  drawCentralView(state, renderer, fonts,
                  {static_cast<int>(leftW), static_cast<int>(top), std::max(1, width - static_cast<int>(leftW) - static_cast<int>(rightW)),
                   std::max(1, static_cast<int>(bodyH))},
                  width, height);
  ImGui::PopFont();
  ++state.frameIndex;
}

}  // namespace skewlab::gui
