#pragma once
// lesson: the lesson registry. Every lesson is one row of one table (lessons/registry.cpp): its
// id, its title, the function that draws its tab, the function that describes the central view,
// and its keyboard behaviour. The View menu, the tabs, `--lesson`, `--help`, the dump and the
// tests iterate the table; none of them lists lessons. Adding a lesson: one file
// lessons/lesson_NAME.cpp defining `const LessonInfo kNameLesson`, and one row in registry.cpp.
// It does NOT hold lesson state (AppState does) or draw anything itself.
#include "gui/app_state.hpp"
#include "render/describe_scene.hpp"
#include "text/catalogue.hpp"

#include <span>
#include <string_view>
#include <vector>

namespace skewlab::gui {

/// What a lesson shows in the central view.
struct LessonView {
  std::vector<render::FrameDesc> panels;    // 1 or 2 side by side, or a grid (compare all); empty: the plain scene view
  std::vector<render::FrameDesc> framing;   // further frames the camera must fit (held still)
};

struct LessonInfo {
  std::string_view id;   // `--lesson ID`, the dump's "lesson", widget IDs ("tab/ID", "menu/lesson-ID")
  text::TextId title;    // the tab and the View menu item
  text::TextId help;     // the tab's tooltip and the `--help` line
  void (*drawPanel)(AppState&);                  // the tab's body
  LessonView (*describeView)(const AppState&);  // the central view (called with a valid selection)
  /// ← / → (direction -1 / +1). Null: the arrows open the playable lesson and step it.
  void (*step)(AppState&, int direction);
  /// Space. Null: Space opens the playable lesson (the first with playPause) and plays it.
  void (*playPause)(AppState&);
  /// Time-driven lessons: advance by dt seconds every frame, whichever lesson is open. May be null.
  void (*advance)(AppState&, float dtSeconds);
};

/// Every lesson, in tab order. The first is the start-up lesson (the plain scene view).
std::span<const LessonInfo* const> lessons();

/// The lesson with this id, or null.
const LessonInfo* findLesson(std::string_view id);

/// The lesson `state.lesson` names (the first lesson if it names none).
const LessonInfo& currentLesson(const AppState& state);

/// Opens lesson `id` and selects its tab on the next frame. False if there is no such lesson.
bool openLesson(AppState& state, std::string_view id);

/// The plain scene view (the scene lesson's, and every lesson's without a selection): the
/// hierarchy under the policy, and the second policy split or as a ghost (lesson_scene.cpp).
LessonView describeSceneView(const AppState& state);

/// Advances every time-driven lesson (advance) by dt seconds.
void advanceLessons(AppState& state, float dtSeconds);

/// Every lesson's id in table order, joined by `separator` ("scene, factor-chain, ..."), for
/// messages and --help.
std::string lessonIdsJoined(std::string_view separator);

/// The lesson Space and the arrows fall back to: the first with a playPause (the factor chain).
const LessonInfo* playableLesson();

}  // namespace skewlab::gui
