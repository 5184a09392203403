// lesson_tabs: the right-hand tab group, one tab per row of the lesson registry (the open tab
// picks the central view). It does NOT know any lesson: it iterates allLessons().
#include "gui/lessons/lesson.hpp"
#include "gui/panels.hpp"
#include "gui/widgets.hpp"

namespace skewlab::gui {

void showLessonTabs(AppState& state, PanelRect rect) {
  beginFixedWindow(TextId::window_lessons, "lessons", rect, ImGuiWindowFlags_NoTitleBar);
  if (ImGui::BeginTabBar("lessons")) {
    const std::string_view open = currentLesson(state).id;
    for (const LessonModel* l : allLessons()) {
      const ImGuiTabItemFlags flags = state.lessonTabRequested && open == l->id ? ImGuiTabItemFlags_SetSelected : 0;
      const std::string id = "tab/" + std::string(l->id);
      const bool selected = ImGui::BeginTabItem(text::label(l->title, id).c_str(), nullptr, flags);
      remember(state, id);
      tip(l->help);
      if (selected) {
        if (!state.lessonTabRequested) state.lesson = std::string(l->id);
        ImGui::BeginChild("tab-body");
        drawLessonPanel(state, *l);
        ImGui::EndChild();
        ImGui::EndTabItem();
      }
    }
    state.lessonTabRequested = false;
    ImGui::EndTabBar();
  }
  ImGui::End();
}

}  // namespace skewlab::gui
