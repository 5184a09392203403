// presenter: presenter mode's keys and layout (see presenter.hpp). Text sizes at 1080 lines: the
// title in the caption font (28 px at 720, so 42 px), the narration in the label font (22 px at
// 720, so 33 px: at least 28 px, as a room needs), the view's own captions in the renderer's
// caption font.
#include "gui/presenter.hpp"

#include "gui/frame_loop.hpp"
#include "gui/lessons/lesson.hpp"
#include "gui/panels.hpp"
#include "gui/widgets.hpp"
#include "text/columns.hpp"
#include "lessons/story.hpp"

#include <GLFW/glfw3.h>  // key code constants only (io.KeysDown is indexed by GLFW key codes)
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace skewlab::gui {

using lessons::goToStoryStep;
using lessons::StorySlider;
using lessons::storyMovingNode;

namespace {

bool pressed(int key) { return ImGui::IsKeyPressed(key, false); }

/// Prose broken into lines no wider than `width` in the current font: at spaces (ImGui's own
/// wrapping also breaks after '.', which splits "-2.000"); a run without spaces wider than a line
/// (a long formula, or Chinese, which has none) breaks between UTF-8 characters.
std::vector<std::string> proseLines(const std::string& text, float width) {
  const auto fits = [&](const std::string& t) { return ImGui::CalcTextSize(t.c_str()).x <= width; };
  std::vector<std::string> lines;
  std::string line;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t space = text.find(' ', at);
    const std::string word = text.substr(at, space == std::string::npos ? std::string::npos : space - at);
    at = space == std::string::npos ? text.size() : space + 1;
    const std::string joined = line.empty() ? word : line + " " + word;
    if (fits(joined)) {
      line = joined;
      continue;
    }
    if (!line.empty()) lines.push_back(line);
    line.clear();
    for (std::size_t i = 0; i < word.size();) {  // the word alone: whole if it fits, else by characters
      const std::size_t next = i + text::codepointBytes(word, i);  // app/text's one decoder
      const std::string ch = word.substr(i, next - i);
      if (!line.empty() && !fits(line + ch)) {
        lines.push_back(line);
        line.clear();
      }
      line += ch;
      i = next;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

void presenterKeys(AppState& state) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.KeyCtrl) {
    if (pressed(GLFW_KEY_Q)) requestQuit(state);
    return;
  }
  if (pressed(GLFW_KEY_ESCAPE) || pressed(GLFW_KEY_F5)) {
    stopPresenting(state);
    return;
  }
  if (pressed(GLFW_KEY_F12)) requestScreenshot(state);
  if (pressed(GLFW_KEY_RIGHT) || pressed(GLFW_KEY_SPACE) || pressed(GLFW_KEY_PAGE_DOWN)) goToStoryStep(state, +1);
  if (pressed(GLFW_KEY_LEFT) || pressed(GLFW_KEY_PAGE_UP)) goToStoryStep(state, -1);
}

/// "step k of n", the keys, and the slider of the step's animation (dragging it moves the scene).
void footer(AppState& state, const render::OverlayFonts& fonts, float width) {
  lessons::StoryState& story = lessons::stateOf<lessons::StoryState>(state);
  const int n = static_cast<int>(lessons::storySteps().size());
  ImGui::TextUnformatted(text::trf(TextId::story_step_of, story.step + 1, n).c_str());
  const auto [lo, hi] = lessons::storyMotionRange(state);
  if (hi > lo) {
    ImGui::SameLine(0.0f, ImGui::GetFontSize() * 1.5f);
    const lessons::StoryMotion& motion = *lessons::currentStoryStep(state).motion;
    float value = lessons::storyMotionValue(state);
    bool changed = false;
    if (motion.slider == StorySlider::iterate) {
      int i = static_cast<int>(std::lround(value));
      ImGui::SetNextItemWidth(width * 0.32f);
      changed = ImGui::SliderInt("###story-slider", &i, static_cast<int>(lo), static_cast<int>(hi), tr(motion.sliderFormat));
      value = static_cast<float>(i);
    } else if (motion.slider == StorySlider::time) {
      ImGui::SetNextItemWidth(width * 0.32f);
      changed = ImGui::SliderFloat("###story-slider", &value, lo, hi, tr(motion.sliderFormat));
    } else if (motion.slider == StorySlider::rotation && storyMovingNode(state) != kNoParent) {
      ImGui::TextUnformatted(text::verbatim(state.scene.hierarchy[storyMovingNode(state)].name).c_str());
      ImGui::SameLine();
      ImGui::SetNextItemWidth(width * 0.32f);
      changed = ImGui::SliderFloat("###story-slider", &value, lo, hi, tr(motion.sliderFormat));
    }
    if (changed) lessons::setStoryMotionValue(state, value);
    remember(state, "presenter/slider");
  }
  ImGui::PushFont(fonts.ui);
  ImGui::SameLine(0.0f, ImGui::GetFontSize() * 2.0f);
  ImGui::TextColored(kMuted, "%s", tr(TextId::story_keys_hint));
  ImGui::PopFont();
}

}  // namespace

float presenterBandHeight(int height) { return std::round(static_cast<float>(height) * 0.34f); }

void startPresenting(AppState& state) {
  openLesson(state, lessons::StoryState::kLessonId);
  lessons::stateOf<lessons::StoryState>(state).presenting = true;
  lessons::ensureStoryStep(state);
}

void stopPresenting(AppState& state) {
  lessons::stateOf<lessons::StoryState>(state).presenting = false;
  state.lessonTabRequested = true;
}

void drawPresenterFrame(AppState& state, render::Renderer& renderer, const render::OverlayFonts& fonts, int width, int height,
                        float dtSeconds) {
  presenterKeys(state);
  if (!lessons::stateOf<lessons::StoryState>(state).presenting) return;  // Esc: the next frame draws the panels
  advanceLessons(state, dtSeconds);      // the story's step set up and animated (app/lessons/story.cpp)
  evaluate(state);
  const float W = static_cast<float>(width), H = static_cast<float>(height);
  const float band = presenterBandHeight(height);
  const float pad = std::round(H / 1080.0f * 36.0f);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(pad, pad * 0.6f));
  beginFixedWindow("###presenter", {0.0f, H - band, W, band},
                   ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  ImGui::PushFont(fonts.caption);
  ImGui::PushStyleColor(ImGuiCol_Text, kHighlight);
  ImGui::TextUnformatted(lessons::storyTitle(lessons::stateOf<lessons::StoryState>(state).step).c_str());
  ImGui::PopStyleColor();
  ImGui::PopFont();
  ImGui::PushFont(fonts.label);
  for (const std::string& line : proseLines(lessons::storyNarration(state), ImGui::GetContentRegionAvail().x))
    ImGui::TextUnformatted(line.c_str());
  ImGui::SetCursorPosY(band - ImGui::GetFrameHeight() - pad * 0.6f);
  footer(state, fonts, W);
  ImGui::PopFont();
  ImGui::End();
  ImGui::PopStyleVar();
  showFilePopups(state);  // Ctrl+Q with unsaved changes asks here too
  drawCentralView(state, renderer, fonts, {0, 0, width, std::max(1, height - static_cast<int>(band))}, width, height);
}

}  // namespace skewlab::gui
