// panels: the one table of lesson panels (see lesson.hpp): a lesson's model id and the function
// that draws its tab. A new lesson's panel is one row here.
#include "gui/lessons/lesson.hpp"
#include "gui/widgets.hpp"

#include <array>

namespace skewlab::gui {

// Each is defined in its lesson's panel file, app/gui/lessons/lesson_*.cpp.
void showMatricesPanel(AppState& state);
void showFactorChainPanel(AppState& state);
void showPolarPanel(AppState& state);
void showSnugglePanel(AppState& state);
void showStoryPanel(AppState& state);

namespace {
const std::array<LessonPanel, 5> kPanels{{
    {"scene", showMatricesPanel},
    {"factor-chain", showFactorChainPanel},
    {"polar", showPolarPanel},
    {"snuggle", showSnugglePanel},
    {"story", showStoryPanel},
}};
}  // namespace

std::span<const LessonPanel> lessonPanels() { return kPanels; }

void drawLessonPanel(AppState& state, const LessonModel& lesson) {
  for (const LessonPanel& p : kPanels)
    if (p.id == lesson.id) return p.draw(state);
  ImGui::TextWrapped("%s", tr(lesson.help));
}

}  // namespace skewlab::gui
