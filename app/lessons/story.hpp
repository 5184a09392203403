#pragma once
// story: the story lesson's one table of steps, the source text (accumulating-matrices.txt) in its
// order, one idea per row: its title and narration (catalogue rows), the scene state the step sets
// up for the teacher (preset, policies, split view or ghost, selection), the lesson whose view it
// shows, what moves (a StoryMotion, data), and the function that fills core's numbers into the
// narration. The story tab, presenter mode and `skewlab render --lesson story` all read this
// table; none of them lists steps.
// It does NOT draw (app/gui's presenter and story panel do) and computes no number itself: every
// number in a narration is core's (policies, diagnoseBasis, affineDecompose via the workspace).
#include "lessons/workspace.hpp"
#include "text/catalogue.hpp"

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>

namespace skewlab::lessons {

/// What the story shows and keeps: the step, presenter mode, the step's animation clock, and the
/// document it replaced.
struct StoryState : LessonState {
  static constexpr std::string_view kLessonId = "story";
  int step = 0;             // 0-based row of storySteps()
  int appliedStep = -1;     // the step whose scene setup is in place (-1: none yet)
  bool presenting = false;  // presenter mode (F5, `skewlab app --story`): the view large, the narration under it
  bool paused = false;      // the step's animation held (its slider still moves it)
  float clock = 0.0f;       // seconds of the step's animation so far
  // The document as it was before the first step replaced it (steps load presets), put back when
  // the story is left for another lesson (leaveStoryIfClosed).
  struct SavedDocument {
    Scene scene, originalScene;
    std::filesystem::path path;
    bool dirty = false;
    NodeIndex selected = kNoParent;
    std::string policy, comparePolicy;
    bool splitView = false, ghostOverlay = true;
  };
  std::optional<SavedDocument> saved;
};

/// How the presenter's slider shows a motion's value.
enum class StorySlider {
  none,       // no slider
  iterate,    // an integer (the polar iterate)
  time,       // the factor chain's t
  rotation,   // the moving node's rotation, labelled with its name
};

/// What moves while a step is shown: a small struct of data and four rules. Every motion loops,
/// so a projected step keeps playing. The clock is seconds since the step started.
struct StoryMotion {
  std::string_view id;                       // "spin", for tests and messages
  StorySlider slider;                         // how the presenter shows value()
  text::TextId sliderFormat;                  // the slider's printf row (unused for none)
  float (*seconds)(const Workspace&);         // one loop: the pose at clock t + seconds is the pose at t (0: still)
  std::pair<float, float> (*range)(const Workspace&);  // the slider's range (lo == hi: no slider)
  float (*value)(const Workspace&);           // the value the motion drives, as the slider shows it
  void (*pose)(Workspace&, float clock);      // the pose at `clock`
  float (*clockFor)(const Workspace&, float value);    // the clock at which value() is `value`
};

struct StoryStep {
  std::string_view id;          // "skew": for messages and tests
  text::TextId title;
  text::TextId narration;       // printf row; `narrate` fills its placeholders
  std::string_view viewLesson;  // the lesson registry id whose view the step shows ("scene", "polar", ...)
  const StoryMotion* motion;    // one of storyMotions()
  float handoutSeconds;         // handouts and stills: the animation's clock in the printed frame
  void (*setup)(Workspace&);    // preset, policies, split / ghost, selection (before evaluate())
  std::string (*narrate)(const Workspace&);  // the narration with core's numbers (after evaluate())
};

/// Every step, in the source text's order.
std::span<const StoryStep> storySteps();

/// Every motion the steps use (none, spin, sweep, factor chain, polar iterates).
std::span<const StoryMotion* const> storyMotions();

/// The step shown (state.step clamped to the table).
const StoryStep& currentStoryStep(const Workspace& w);

/// Shows step `index` (clamped): runs its setup, restarts its animation, evaluates.
void applyStoryStep(Workspace& w, int index);

/// When the story is no longer open (another lesson, not presenting) and a step replaced the
/// document, puts the document back as it was (scene, file, unsaved changes, selection, policies).
void leaveStoryIfClosed(Workspace& w);

/// Quitting from the story while the document it replaced has unsaved changes: leaves the story
/// (presenter mode, the story tab: the first lesson opens) and puts the document back, so the
/// unsaved-changes question is about it. Nothing when there is nothing unsaved underneath.
void returnFromStoryIfUnsaved(Workspace& w);

/// Applies the step if it is not the one set up yet (a step chosen by a key, a button or
/// `--step`); then evaluates.
void ensureStoryStep(Workspace& w);

/// The next (+1) or previous (-1) step, clamped to the table.
void goToStoryStep(Workspace& w, int direction);

/// Advances the current step's animation by dt seconds (nothing when paused or motionless).
void advanceStory(Workspace& w, float dtSeconds);

/// One loop of the current step's motion in seconds (0 when it does not move). Call after
/// applyStoryStep (the polar loop's length is core's iterate count).
float storyMotionSeconds(const Workspace& w);

/// The current step's narration, core's numbers filled in. Call after evaluate().
std::string storyNarration(const Workspace& w);

/// "3. Fix one: the pure TRS chain".
std::string storyTitle(int index);

/// The node whose rotation the spin and sweep motions drive ("B"), kNoParent if absent.
NodeIndex storyMovingNode(const Workspace& w);

/// The value the current step's motion drives (B's rotation z in degrees, the chain's t, the
/// polar iterate): the presenter's slider.
float storyMotionValue(const Workspace& w);

/// The slider's range for the current step's motion (lo == hi: no motion, no slider).
std::pair<float, float> storyMotionRange(const Workspace& w);

/// Sets the motion's value (the slider was dragged): the animation goes on from there. The scene
/// stays clean: turning B is the lesson's animation, not an edit of the document.
void setStoryMotionValue(Workspace& w, float value);

/// Shows step `index` as presenter mode does (the story open, presenting), its animation run
/// `seconds` in, in 1/30 s steps, so frame-coherent policies see the history a projector would.
void presentStoryStepAt(Workspace& w, int index, float seconds);

}  // namespace skewlab::lessons
