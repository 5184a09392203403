#pragma once
// lesson: the lesson registry. Every lesson is one row of one table (registry.cpp): its id, its
// title and help, its state, its evaluation (results from core only), the view it describes, its
// keys, and its motion for headless frames. The app's tabs, the View menu, `skewlab app --lesson`,
// `skewlab render --lesson`, the story and the tests iterate the table; none of them lists lessons.
// Adding a lesson: one file app/lessons/NAME.cpp defining `const LessonModel kNameLesson` (and a
// header only if a panel reads its state), one row in registry.cpp, and optionally its ImGui panel
// (app/gui/lessons/panels.cpp; a lesson without one shows its help text).
// It does NOT draw, know ImGui, GL or any host; views are render::FrameDesc data.
#include "lessons/workspace.hpp"
#include "render/frame_desc.hpp"
#include "text/catalogue.hpp"

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace skewlab::lessons {

/// What a lesson shows in the central view.
struct LessonView {
  std::vector<render::FrameDesc> panels;   // 1 or 2 side by side, or a grid (compare all); empty: the plain scene view
  std::vector<render::FrameDesc> framing;  // further frames the camera must fit (held still)
};

/// How a lesson moves in lesson time, for `skewlab render --lesson ID` (--frames N spreads N
/// frames over [0, duration]; --at T is one frame at T) and the story's motions.
struct LessonMotion {
  /// One pass in lesson time (the factor chain: 5 steps; polar: its last iterate). 0: a still.
  float (*duration)(const Workspace&) = nullptr;
  /// Poses the lesson at lesson time t in [0, duration] (its state only; evaluate() after).
  void (*seek)(Workspace&, float t) = nullptr;
  /// The headless frame at lesson time t, when it differs from describeView's (null: describeView).
  std::vector<render::FrameDesc> (*describeFrame)(const Workspace&, float t) = nullptr;
  /// Lesson time moves in whole steps (the polar iterates): a sequence is one frame per step.
  bool discrete = false;
};

/// One step of a lesson's narration: the handout's heading and paragraph for it (catalogue rows),
/// and the notation its alt texts name (the factor chain's formula).
struct NarrationStep {
  text::TextId title;
  text::TextId text;
  std::string_view term;
};

/// A lesson's narration rows, for `skewlab render --lesson ID --html`: step s of n pictures the
/// lesson at time duration * s / n and animates the time before it.
struct LessonNarration {
  text::TextId title;         // %s: the node's name
  text::TextId intro;         // %1$s: the node's name, %2$s: the policy
  text::TextId pictureAlt;    // %1$s: step number, %2$s: node, %3$s: term
  text::TextId animationAlt;  // the same arguments
  std::span<const NarrationStep> steps;
};

struct LessonModel {
  std::string_view id;  // `--lesson ID`, the dump's "lesson", widget IDs ("tab/ID", "menu/lesson-ID")
  text::TextId title;   // the tab and the View menu item
  text::TextId help;    // the tab's tooltip and the `--help` line
  std::unique_ptr<LessonState> (*makeState)();  // null: the lesson keeps no state
  /// After the policies: the lesson's own results from core. `inputsChanged`: the document, the
  /// policies or the selection changed since the last call. May be null.
  void (*evaluate)(Workspace&, bool inputsChanged);
  LessonView (*describeView)(const Workspace&);  // the central view (called with a valid selection)
  /// ← / → (direction -1 / +1). Null: the arrows open the playable lesson and step it.
  void (*step)(Workspace&, int direction);
  /// Space. Null: Space opens the playable lesson (the first with playPause) and plays it.
  void (*playPause)(Workspace&);
  /// Time-driven lessons: advance by dt seconds every frame, whichever lesson is open. May be null.
  void (*advance)(Workspace&, float dtSeconds);
  LessonMotion motion;
  /// Its handout's words (null: the handout is built from the frames' own captions and lines).
  const LessonNarration* narration;
};

/// Every lesson, in tab order. The first is the start-up lesson (the plain scene view).
std::span<const LessonModel* const> allLessons();

/// The lesson with this id, or null.
const LessonModel* findLesson(std::string_view id);

/// The lesson `w.lesson` names (the first lesson if it names none).
const LessonModel& currentLesson(const Workspace& w);

/// Opens lesson `id` and asks a tabbed host to select its tab. False if there is no such lesson.
bool openLesson(Workspace& w, std::string_view id);

/// The plain scene view (the scene lesson's, and every lesson's without a selection): the
/// hierarchy under the policy, and the second policy split or as a ghost (scene.cpp).
LessonView describeSceneView(const Workspace& w);

/// The view of the open lesson, or the plain scene view without a valid selection.
LessonView describeCurrentView(const Workspace& w);

/// Advances every time-driven lesson (advance) by dt seconds.
void advanceLessons(Workspace& w, float dtSeconds);

/// Every lesson's id in table order, joined by `separator` ("scene, factor-chain, ..."), for
/// messages and --help.
std::string lessonIdsJoined(std::string_view separator);

/// The lesson Space and the arrows fall back to: the first with a playPause (the factor chain).
const LessonModel* playableLesson();

/// A lesson's duration (0 without a motion).
float lessonDuration(const LessonModel& lesson, const Workspace& w);

}  // namespace skewlab::lessons
