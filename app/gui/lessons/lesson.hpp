#pragma once
// lesson (app side): each lesson's ImGui panel, registered under its model's id (panels.cpp), and
// the lesson registry's names (app/lessons/lesson.hpp) in the app's namespace. The window and the
// browser host share these panels. A lesson without a panel row shows its help text.
// It does NOT hold lesson state, evaluate or describe views (the models in app/lessons do).
#include "gui/app_state.hpp"
#include "lessons/lesson.hpp"

#include <span>
#include <string_view>

namespace skewlab::gui {

using lessons::advanceLessons;
using lessons::currentLesson;
using lessons::describeCurrentView;
using lessons::describeSceneView;
using lessons::findLesson;
using lessons::LessonModel;
using lessons::LessonView;
using lessons::lessonIdsJoined;
using lessons::allLessons;
using lessons::openLesson;
using lessons::playableLesson;

/// A lesson's tab body, by the lesson's registry id.
struct LessonPanel {
  std::string_view id;
  void (*draw)(AppState&);
};

/// Every panel row (panels.cpp).
std::span<const LessonPanel> lessonPanels();

/// Draws `lesson`'s tab body: its panel, or its help text when it has none.
void drawLessonPanel(AppState& state, const LessonModel& lesson);

}  // namespace skewlab::gui
