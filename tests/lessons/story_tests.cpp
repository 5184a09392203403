// The story lesson's step table (lessons/story.hpp) on the lessons library alone (no ImGui, no GL): every step complete in both
// catalogue files, the narrations' numbers equal to core's, the steps' setups and motions.
#include <doctest/doctest.h>

#include "lessons/lesson.hpp"
#include "lessons/story.hpp"
#include "lessons/factor_chain.hpp"
#include "lessons/polar.hpp"
#include "lessons/snuggle.hpp"
#include "text/catalogue.hpp"
#include "text/number_format.hpp"

#include <skewlab/decompose/affine.hpp>
#include <skewlab/decompose/snuggle.hpp>
#include <skewlab/diagnostics.hpp>
#include <skewlab/factor_chain.hpp>
#include <skewlab/policy.hpp>
#include <skewlab/scene.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

using namespace skewlab;
using namespace skewlab::lessons;

namespace {

std::string keyOf(text::TextId id) { return std::string(text::catalogueRows()[static_cast<std::size_t>(id)].key); }

int stepIndex(std::string_view id) {
  const auto steps = storySteps();
  for (std::size_t i = 0; i < steps.size(); ++i)
    if (steps[i].id == id) return static_cast<int>(i);
  FAIL("no story step " << id);
  return -1;
}

Workspace storyAt(std::string_view id) {
  Workspace state = makeWorkspace(*makePreset("abc"));
  state.lesson = "story";
  applyStoryStep(state, stepIndex(id));
  return state;
}

float angleUnder(const Scene& scene, std::string_view policy, std::string_view node) {
  const WorldMatrices<float> w = evaluateWorld(scene.hierarchy, policy);
  return diagnoseBasis(w.world[static_cast<std::size_t>(*scene.hierarchy.find(node))]).angleXYDeg;
}

/// "126.0°": an angle as a narration prints it.
std::string degreeText(double v) { return text::fixed(v, 1) + "\xC2\xB0"; }

}  // namespace

TEST_CASE("story: the source text's nine steps at least, each complete, in its order") {
  const auto steps = storySteps();
  REQUIRE(steps.size() >= 9);
  std::set<std::string_view> ids;
  for (const StoryStep& s : steps) {
    CAPTURE(s.id);
    CHECK(ids.insert(s.id).second);
    CHECK(std::string(text::tr(s.title)).size() > 0);
    CHECK(std::string(text::tr(s.narration)).size() > 0);
    CHECK((s.setup != nullptr));
    CHECK((s.narrate != nullptr));
    const LessonModel* view = findLesson(s.viewLesson);
    REQUIRE(view != nullptr);
    CHECK(view->id != "story");
  }
  // The text's order (the issue's list): these ideas come in this sequence.
  const std::vector<std::string_view> order = {"chain", "skew", "deep", "trs", "decompose", "polar", "snuggle", "swap", "mirror"};
  int last = -1;
  for (std::string_view id : order) {
    const int i = stepIndex(id);
    CHECK(i > last);
    last = i;
  }
  REQUIRE(findLesson("story") != nullptr);
}

TEST_CASE("story: every step's title and narration are catalogue rows in both languages") {
  // The catalogue test (tests/text) holds every row to the same printf placeholders in both languages.
  for (const StoryStep& s : storySteps()) {
    for (const text::TextId id : {s.title, s.narration}) {
      const text::CatalogueRow& row = text::catalogueRows()[static_cast<std::size_t>(id)];
      CAPTURE(keyOf(id));
      CHECK_FALSE(row.en.empty());
      CHECK_FALSE(row.zh.empty());
    }
  }
}

TEST_CASE("story: step 2's angle is core's diagnoseBasis of B under chain (the text's 126°)") {
  const Workspace state = storyAt("skew");
  const float angle = angleUnder(*makePreset("abc"), "chain", "B");
  CHECK(std::abs(angle - 126.0f) < 0.5f);  // the source text's figure, as the issue states it
  const std::string narration = storyNarration(state);
  CAPTURE(narration);
  CHECK(narration.find(degreeText(angle)) != std::string::npos);
  CHECK(narration.find("38.0\xC2\xB0") != std::string::npos);  // B's own rotation, read from the scene
  CHECK(state.policy == "chain");
  CHECK(state.scene.hierarchy[state.selected].name == "B");
}

TEST_CASE("story: step 1 is rigid, step 4 puts chain and trs side by side with core's angles") {
  const Workspace first = storyAt("chain");
  CHECK(storyNarration(first).find(degreeText(diagnoseBasis(first.world.world[static_cast<std::size_t>(first.selected)]).angleXYDeg)) !=
        std::string::npos);
  CHECK(std::abs(diagnoseBasis(first.world.world[static_cast<std::size_t>(first.selected)]).angleXYDeg - 90.0f) < 1e-3f);

  const Workspace trs = storyAt("trs");
  CHECK(trs.splitView);
  CHECK(trs.policy == "chain");
  CHECK(trs.comparePolicy == "trs");
  const Scene& scene = trs.scene;
  const std::string narration = storyNarration(trs);
  CAPTURE(narration);
  CHECK(narration.find(degreeText(angleUnder(scene, "chain", "B"))) != std::string::npos);
  CHECK(narration.find(degreeText(angleUnder(scene, "trs", "B"))) != std::string::npos);
}

TEST_CASE("story: step 3's angles are core's for the deep chain's N1 and last node") {
  const Workspace state = storyAt("deep");
  const Scene deep = *makePreset("deep");
  const std::string narration = storyNarration(state);
  CAPTURE(narration);
  CHECK(narration.find(degreeText(angleUnder(deep, "chain", "N1"))) != std::string::npos);
  CHECK(narration.find(degreeText(angleUnder(deep, "chain", deep.hierarchy[deep.hierarchy.size() - 1].name))) != std::string::npos);
}

TEST_CASE("story: steps 5, 7 and 9 print core's decomposition of B") {
  // Each expectation is core's affineDecompose of B's world matrix, evaluated here by the step's
  // policy through evaluateWorld (not through Workspace), and printed as the narration prints it.
  const auto worldOfB = [](const Workspace& s) {
    return evaluateWorld(s.scene.hierarchy, s.policy).world[static_cast<std::size_t>(*s.scene.hierarchy.find("B"))];
  };
  const Workspace chain = storyAt("decompose");
  REQUIRE(chain.scene.hierarchy[chain.selected].name == "B");
  const AffineDecomposition<float> d = affineDecompose(worldOfB(chain));
  CHECK_MESSAGE(storyNarration(chain).find("k = (" + text::fixed(d.k.x, 3) + ", " + text::fixed(d.k.y, 3) + ", " +
                                           text::fixed(d.k.z, 3) + "), f = " + text::formatShown("%+.0f", d.f)) != std::string::npos,
                storyNarration(chain));
  CHECK(currentLesson(chain).id == "story");

  // Step 7: the candidate count, the chosen candidate and its angle, snuggled towards I (Shoemake).
  const Workspace snuggle = storyAt("snuggle");
  REQUIRE(!lessons::stateOf<lessons::SnuggleState>(snuggle).previousFrameReference);
  const AffineDecomposition<float> s = affineDecompose(worldOfB(snuggle));
  const std::string chosen = std::to_string(kSnuggleCandidateCount) + " candidates";
  const std::string index = "#" + std::to_string(s.snuggleIndex) + ", " + degreeText(degrees(s.snuggleAngleRad));
  CHECK_MESSAGE(storyNarration(snuggle).find(chosen) != std::string::npos, storyNarration(snuggle));
  CHECK_MESSAGE(storyNarration(snuggle).find(index) != std::string::npos, storyNarration(snuggle) << " lacks " << index);

  const Workspace mirror = storyAt("mirror");
  REQUIRE(mirror.scene.hierarchy[mirror.selected].name == "B");
  const Mat4<float> b = worldOfB(mirror);
  const AffineDecomposition<float> m = affineDecompose(b);
  CHECK(diagnoseBasis(b).det < 0.0f);
  CHECK(m.f == -1.0f);
  CHECK(storyNarration(mirror).find("det of B's world matrix = " + text::fixed(diagnoseBasis(b).det, 3) +
                                    ", f = " + text::formatShown("%+.0f", m.f)) != std::string::npos);
}

TEST_CASE("story: past 45 degrees the identity snuggle swaps B's axes and the temporal one keeps them") {
  Workspace state = storyAt("swap");
  CHECK(state.policy == "decompose");
  CHECK(state.comparePolicy == "decompose-temporal");
  CHECK(state.splitView);
  // Sweep to 60 degrees a frame at a time (the temporal policy needs the frames in between).
  while (storyMotionValue(state) < 60.0f) {
    advanceStory(state, 1.0f / 30.0f);
    evaluate(state);
  }
  const float left = diagnoseBasis(state.world.world[static_cast<std::size_t>(state.selected)]).axisLengths.x;
  const float right = diagnoseBasis(state.compareWorld.world[static_cast<std::size_t>(state.selected)]).axisLengths.x;
  CHECK(std::abs(left - 1.0f) < 1e-3f);   // swapped: x carries A's 1
  CHECK(std::abs(right - 2.0f) < 1e-3f);  // kept: x carries A's 2
  const std::string narration = storyNarration(state);
  CHECK(narration.find(text::fixed(left, 3) + " long on the left, " + text::fixed(right, 3)) != std::string::npos);
}

TEST_CASE("story: motions loop, pause, and follow the slider") {
  // The factor chain, a frame at a time for 30 s: it runs up to M (t = 5), holds, and starts over
  // from I (t = 0) once per loop; never outside [0, 5 + the hold].
  Workspace state = storyAt("decompose");
  const float loop = storyMotionSeconds(state);
  REQUIRE(loop > 0.0f);
  int startsOver = 0;
  float previous = storyMotionValue(state), highest = previous;
  for (int i = 0; i < 60 * 30; ++i) {
    advanceStory(state, 1.0f / 60.0f);
    const float t = storyMotionValue(state);
    REQUIRE(t >= 0.0f);
    REQUIRE(t < static_cast<float>(kFactorChainSteps) + 1.0f);
    if (t < previous) {
      ++startsOver;
      CHECK(highest >= static_cast<float>(kFactorChainSteps));  // it reached M before starting over
      CHECK(t < 0.05f);                                          // and starts over from I
      highest = t;
    }
    highest = std::max(highest, t);
    previous = t;
  }
  CHECK(startsOver == static_cast<int>(30.0f / loop));  // once per loop: 2 in 30 s at 12 s a loop
  // Every moving step: one loop later the pose is the same, half a loop later it is not.
  for (const char* id : {"chain", "decompose", "polar", "swap"}) {
    CAPTURE(id);
    Workspace moving = storyAt(id);
    const float period = storyMotionSeconds(moving);
    REQUIRE(period > 0.0f);
    advanceStory(moving, 1.3f);
    const float at = storyMotionValue(moving);
    advanceStory(moving, 0.5f * period);
    const float half = storyMotionValue(moving);
    advanceStory(moving, 0.5f * period);
    CHECK(std::abs(storyMotionValue(moving) - at) < 0.01f);  // 0.01: float Euler round trip slack (degrees)
    CHECK(std::abs(half - at) > 0.5f);
  }
  setStoryMotionValue(state, 2.5f);
  CHECK(std::abs(storyMotionValue(state) - 2.5f) < 1e-4f);
  lessons::stateOf<lessons::StoryState>(state).paused = true;
  advanceStory(state, 1.0f);
  CHECK(std::abs(storyMotionValue(state) - 2.5f) < 1e-4f);

  Workspace spin = storyAt("chain");
  const float before = storyMotionValue(spin);
  advanceStory(spin, 1.0f);
  CHECK(std::abs(storyMotionValue(spin) - before - 30.0f) < 0.01f);  // 30°/s; 0.01° is float Euler round trip slack
  setStoryMotionValue(spin, 10.0f);
  CHECK(std::abs(storyMotionValue(spin) - 10.0f) < 0.01f);

  Workspace still = storyAt("skew");
  CHECK(storyMotionRange(still).first == storyMotionRange(still).second);  // no motion, no slider

  Workspace steps = storyAt("chain");
  goToStoryStep(steps, -1);
  CHECK(lessons::stateOf<lessons::StoryState>(steps).step == 0);
  for (int i = 0; i < 20; ++i) goToStoryStep(steps, +1);
  CHECK(lessons::stateOf<lessons::StoryState>(steps).step == static_cast<int>(storySteps().size()) - 1);
  CHECK(lessons::stateOf<lessons::StoryState>(steps).appliedStep == lessons::stateOf<lessons::StoryState>(steps).step);
}

TEST_CASE("story: leaving the story puts the teacher's document back, unsaved changes included") {
  Workspace state = makeWorkspace(*makePreset("deep"));
  state.scene.hierarchy[2].local.position.x = 7.0f;  // an unsaved edit
  state.dirty = true;
  state.selected = 3;
  state.policy = "trs";
  state.lesson = "story";
  applyStoryStep(state, stepIndex("swap"));
  CHECK(state.scene.name == "abc");
  CHECK(state.policy == "decompose");
  advanceLessons(state, 1.0f / 60.0f);  // still on the story: nothing comes back
  CHECK(state.scene.name == "abc");
  CHECK(openLesson(state, "polar"));
  advanceLessons(state, 1.0f / 60.0f);
  CHECK(state.scene.name == "deep");
  CHECK(state.scene.hierarchy[2].local.position.x == 7.0f);
  CHECK(state.dirty);
  CHECK(state.selected == 3);
  CHECK(state.policy == "trs");
  CHECK(lessons::stateOf<lessons::StoryState>(state).appliedStep == -1);
}

TEST_CASE("story: quitting from presenter mode over unsaved work asks about that work") {
  Workspace state = makeWorkspace(*makePreset("deep"));
  state.dirty = true;
  lessons::stateOf<lessons::StoryState>(state).presenting = true;
  state.lesson = "story";
  applyStoryStep(state, 0);
  CHECK(!state.dirty);  // the story's preset, not the document
  returnFromStoryIfUnsaved(state);
  CHECK(!lessons::stateOf<lessons::StoryState>(state).presenting);
  CHECK(state.scene.name == "deep");
  CHECK(state.dirty);

  Workspace clean = makeWorkspace(*makePreset("deep"));
  lessons::stateOf<lessons::StoryState>(clean).presenting = true;
  clean.lesson = "story";
  applyStoryStep(clean, 0);
  returnFromStoryIfUnsaved(clean);  // nothing unsaved underneath: the story stays
  CHECK(lessons::stateOf<lessons::StoryState>(clean).presenting);
  CHECK(clean.scene.name == "abc");
}
