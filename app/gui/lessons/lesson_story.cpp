// lesson_story: the story lesson's panel: the steps of app/lessons/story (the current one with its
// narration), previous / next / pause, and presenter mode. The lesson (its steps, motions, view and
// keys) is app/lessons/story.
// It does NOT hold the steps or draw presenter mode (presenter.cpp).
#include "gui/lessons/lesson.hpp"
#include "gui/presenter.hpp"
#include "gui/widgets.hpp"
#include "lessons/story.hpp"

#include <string>

namespace skewlab::gui {

void showStoryPanel(AppState& state) {
  lessons::StoryState& story = lessons::stateOf<lessons::StoryState>(state);
  if (ImGui::Button(text::label(TextId::story_present, "present").c_str())) startPresenting(state);
  remember(state, "story/present");
  tip(TextId::story_present_tip);
  if (ImGui::Button(text::label(TextId::story_previous, "previous").c_str())) lessons::goToStoryStep(state, -1);
  remember(state, "story/previous");
  ImGui::SameLine();
  if (ImGui::Button(text::label(TextId::story_next, "next").c_str())) lessons::goToStoryStep(state, +1);
  remember(state, "story/next");
  ImGui::SameLine();
  if (ImGui::Button(text::label(story.paused ? TextId::story_play : TextId::story_pause, "pause").c_str())) story.paused = !story.paused;
  remember(state, "story/pause");
  ImGui::Separator();
  const int n = static_cast<int>(lessons::storySteps().size());
  for (int i = 0; i < n; ++i) {
    const bool on = i == story.step;
    const std::string id = "step-" + std::to_string(i + 1);
    if (ImGui::Selectable(text::label(lessons::storyTitle(i), id).c_str(), on)) {
      story.step = i;
      lessons::ensureStoryStep(state);
    }
    remember(state, "story/" + id);
    if (on) {
      ImGui::PushStyleColor(ImGuiCol_Text, kHighlight);
      ImGui::TextWrapped("%s", lessons::storyNarration(state).c_str());
      ImGui::PopStyleColor();
    }
  }
}

}  // namespace skewlab::gui
