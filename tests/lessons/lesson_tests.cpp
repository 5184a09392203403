// The lesson models' registry and their rules on the lessons library alone: every row complete, the
// Snuggle table's row model against core's candidates, the factor-chain view's step at fractional t
// (core's rule), the temporal snuggle's reference (core's TemporalSnuggle).
#include <doctest/doctest.h>

#include "lessons/factor_chain.hpp"
#include "lessons/lesson.hpp"
#include "lessons/snuggle.hpp"
#include "render/factor_chain_caption.hpp"
#include "text/catalogue.hpp"

#include <skewlab/decompose/snuggle.hpp>
#include <skewlab/factor_chain.hpp>
#include <skewlab/policy.hpp>
#include <skewlab/scene.hpp>

#include <limits>
#include <set>
#include <string>

using namespace skewlab;
using namespace skewlab::lessons;


TEST_CASE("lesson registry: every row is complete, ids are unique and find themselves") {
  const auto all = allLessons();
  REQUIRE(!all.empty());
  std::set<std::string_view> ids;
  int playable = 0;
  for (const LessonModel* l : all) {
    CAPTURE(l->id);
    CHECK(!l->id.empty());
    CHECK(ids.insert(l->id).second);
    CHECK(findLesson(l->id) == l);
    CHECK((l->describeView != nullptr));
    // Its state exists in every workspace under its id, and a panel row names only registry ids.
    if (l->makeState != nullptr) CHECK(Workspace{}.lessonStates.count(l->id) == 1);
    CHECK(std::string(text::tr(l->title)).size() > 0);
    CHECK(std::string(text::tr(l->help)).size() > 0);
    if (l->playPause != nullptr) ++playable;
    // An id is a widget ID and a command-line word: lower case, digits and '-'.
    for (char c : l->id) CHECK(((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-'));
  }
  CHECK(findLesson("no-such-lesson") == nullptr);
  // Space and the arrows fall back to the first playable lesson, the factor chain; the story
  // lesson, after it in the table, has its own Space (it pauses the step's animation).
  CHECK(playable >= 1);
  REQUIRE(playableLesson() != nullptr);
  CHECK(playableLesson()->id == "factor-chain");
  REQUIRE(playableLesson() != nullptr);
  CHECK((playableLesson()->step != nullptr));
  CHECK(lessonIdsJoined(", ").find(std::string(all.back()->id)) != std::string::npos);
}
TEST_CASE("lesson registry: openLesson and currentLesson agree, and an unknown id changes nothing") {
  Workspace state;
  CHECK(&currentLesson(state) == allLessons().front());  // the default is the first lesson
  for (const LessonModel* l : allLessons()) {
    state.lessonTabRequested = false;
    CHECK(openLesson(state, l->id));
    CHECK(&currentLesson(state) == l);
  }
  const std::string before = state.lesson;
  CHECK(!openLesson(state, "no-such-lesson"));
  CHECK(state.lesson == before);
}

// What C_i says, read from the matrix core builds (not from the terms the panel reads): column j
// is sign_j * e_axis_j, so its one nonzero entry gives the axis letter and the sign.
static void rowFromMatrix(int i, std::string& axes, std::string& signs) {
  const Mat3<double> c = snuggleCandidate<double>(i);
  axes.clear();
  signs.clear();
  for (int j = 0; j < 3; ++j) {
    int nonzero = 0;
    for (int r = 0; r < 3; ++r) {
      if (c[j][r] == 0.0) continue;
      ++nonzero;
      axes += "xyz"[r];
      signs += c[j][r] > 0.0 ? '+' : '-';
    }
    REQUIRE(nonzero == 1);
  }
}
TEST_CASE("Snuggle tab: all 24 rows show core's candidate matrices C_i (axes and signs)") {
  for (int i = 0; i < kSnuggleCandidateCount; ++i) {
    CAPTURE(i);
    std::string axes, signs;
    rowFromMatrix(i, axes, signs);
    const SnuggleRowText row = snuggleRowText(i);
    CHECK(row.index == std::to_string(i));
    CHECK(row.axes == axes);
    CHECK(row.signs == signs);
    // And C_i is a rotation: det +1 (entries are exactly -1, 0, 1, so the determinant is exact).
    CHECK(glm::determinant(snuggleCandidate<double>(i)) == 1.0);
  }
}
TEST_CASE("Snuggle tab: known rows (the issue's candidate #8 is yxz with ---)") {
  CHECK(snuggleRowText(0).axes == "xyz");
  CHECK(snuggleRowText(0).signs == "+++");
  CHECK(snuggleRowText(8).axes == "yxz");
  CHECK(snuggleRowText(8).signs == "---");
  CHECK(snuggleRowText(4).axes == "xzy");
  CHECK(snuggleRowText(4).signs == "---");
  CHECK(snuggleRowText(12).axes == "yzx");
  CHECK(snuggleRowText(12).signs == "+++");
  CHECK(snuggleRowText(8, true).index == "\xE2\x86\x92 8");  // the chosen row's arrow
}
TEST_CASE("factor-chain lesson: the view's caption and chain line show core's step at fractional t") {
  // Core's factorChainFrame: at lesson time t the transition under way is step ceil(t) (at least 1),
  // so t = 2.5 is half-way to S ("step 3/5: U·K·Uᵀ = S"), 4.999 almost at M and 5 at M.
  Workspace state = makeWorkspace(*makePreset("abc"));
  REQUIRE(openLesson(state, "factor-chain"));
  evaluate(state);
  REQUIRE(state.selection.valid);
  const LessonModel* lesson = findLesson("factor-chain");
  REQUIRE(lesson != nullptr);
  const std::string& node = state.scene.hierarchy[state.selected].name;
  for (const std::pair<float, int>& at : {std::pair{2.5f, 3}, std::pair{4.999f, 5}, std::pair{5.0f, 5}}) {
    // Plain variables, not a structured binding: CAPTURE's lambda cannot capture one in clang 14.
    const float t = at.first;
    const int step = at.second;
    CAPTURE(t);
    REQUIRE(factorChainAt(state.selection.decomposition, t).step == step);  // core's rule, as documented
    lessons::stateOf<lessons::FactorChainState>(state).t = t;
    const LessonView view = lesson->describeView(state);
    REQUIRE(view.panels.size() == 1);
    const render::FrameDesc& f = view.panels.front();
    CHECK(f.caption == render::factorChainCaption(node, step));
    const std::string shown = "step " + std::to_string(step) + "/" + std::to_string(kFactorChainSteps) + ": " +
                              std::string(kFactorChainFormulas[static_cast<std::size_t>(step)]);
    CHECK_MESSAGE(f.caption.ends_with(shown), f.caption);
    REQUIRE(!f.panelLines.empty());
    CHECK(f.panelLines.front() == render::factorChainLine(step));
  }
}
TEST_CASE("Snuggle lesson: the previous-frame reference is core's TemporalSnuggle, gone after a not_finite result") {
  Workspace state = makeWorkspace(*makePreset("abc"));
  lessons::stateOf<lessons::SnuggleState>(state).previousFrameReference = true;
  evaluate(state);
  REQUIRE((lessons::stateOf<lessons::SnuggleState>(state).snuggled.status != DecomposeStatus::not_finite));
  REQUIRE(lessons::stateOf<lessons::SnuggleState>(state).history.reference().has_value());  // this frame's U is the next frame's reference
  CHECK(*lessons::stateOf<lessons::SnuggleState>(state).history.reference() == Mat3<double>(lessons::stateOf<lessons::SnuggleState>(state).snuggled.U));
  // B's world matrix stops being finite: its decomposition has no U to follow.
  Hierarchy& h = state.scene.hierarchy;
  const Vec3<float> scale = h[state.selected].local.scale;
  h[state.selected].local.scale.x = std::numeric_limits<float>::infinity();
  evaluate(state);
  REQUIRE((lessons::stateOf<lessons::SnuggleState>(state).snuggled.status == DecomposeStatus::not_finite));
  CHECK_FALSE(lessons::stateOf<lessons::SnuggleState>(state).history.reference().has_value());
  // Finite again: B is snuggled towards I, as if selected afresh.
  h[state.selected].local.scale = scale;
  evaluate(state);
  const AffineDecomposition<float> fresh = affineDecompose(evaluateWorld(h, state.policy).world[static_cast<std::size_t>(state.selected)]);
  CHECK(lessons::stateOf<lessons::SnuggleState>(state).snuggled.snuggleIndex == fresh.snuggleIndex);
  CHECK(lessons::stateOf<lessons::SnuggleState>(state).snuggled.U == fresh.U);
}

TEST_CASE("factor-chain lesson: the keyframe list highlights the keyframe the caption names, and the keys step to neighbours") {
  // t = 2.5 is half-way to S: the caption says step 3, so the list's arrow is at keyframe 3, not 2.
  CHECK(shownKeyframe(0.0f) == 0);
  CHECK(shownKeyframe(1e-3f) == 1);
  CHECK(shownKeyframe(2.0f) == 2);
  CHECK(shownKeyframe(2.5f) == 3);
  CHECK(shownKeyframe(4.999f) == 5);
  CHECK(shownKeyframe(5.0f) == 5);
  for (float t : {0.25f, 1.0f, 2.5f, 4.999f}) {
    CAPTURE(t);
    if (t > 0.0f) CHECK(shownKeyframe(t) == factorChainAt(affineDecompose(Mat4<float>(1.0f)), t).step);  // core's step
  }
  CHECK(neighbouringKeyframe(2.5f, +1) == 3.0f);
  CHECK(neighbouringKeyframe(2.5f, -1) == 2.0f);
  CHECK(neighbouringKeyframe(2.0f, +1) == 3.0f);
  CHECK(neighbouringKeyframe(2.0f, -1) == 1.0f);
  CHECK(neighbouringKeyframe(5.0f, +1) == 5.0f);
  CHECK(neighbouringKeyframe(0.0f, -1) == 0.0f);
}
