// Unit tests of the app's data behind the panels (no window, no GL): the lesson registry, the
// Snuggle tab's row model against core's candidate matrices, the catalogue's pseudo-locale, and the
// evaluation behind the view (per-node inherit, compare all) against core's policies.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "gui/app_state.hpp"
#include "gui/lessons/lesson.hpp"
#include "lessons/snuggle.hpp"
#include "lessons/factor_chain.hpp"
#include "lessons/polar.hpp"
#include "lessons/story.hpp"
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
using namespace skewlab::gui;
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
  for (const LessonPanel& p : lessonPanels()) {
    CAPTURE(p.id);
    CHECK(findLesson(p.id) != nullptr);
    CHECK((p.draw != nullptr));
  }
}

TEST_CASE("lesson registry: openLesson and currentLesson agree, and an unknown id changes nothing") {
  AppState state;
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

TEST_CASE("catalogue: the pseudo-locale brackets every row, and labels keep their identity apart") {
  const auto rows = text::catalogueRows();
  REQUIRE(rows.size() == text::kTextCount);
  text::setLanguage(text::Language::pseudo);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    CAPTURE(rows[i].key);
    const std::string shown = text::tr(static_cast<text::TextId>(i));
    CHECK(shown == "\xE2\x9F\xA6" + std::string(rows[i].en) + "\xE2\x9F\xA7");
  }
  CHECK(text::verbatim("B") == "\xC2\xAB" "B\xC2\xBB");
  const std::string pseudoLabel = text::label(text::TextId::popup_cancel, "cancel");
  text::setLanguage(text::Language::en);
  CHECK(text::verbatim("B") == "B");
  const std::string englishLabel = text::label(text::TextId::popup_cancel, "cancel");
  CHECK(englishLabel == "Cancel###cancel");
  // ImGui hashes only what follows "###": the same widget in both languages.
  CHECK(pseudoLabel.substr(pseudoLabel.find("###")) == englishLabel.substr(englishLabel.find("###")));
}

TEST_CASE("catalogue: keys are unique and no row is empty") {
  std::set<std::string_view> keys;
  for (const text::CatalogueRow& r : text::catalogueRows()) {
    CAPTURE(r.key);
    CHECK(keys.insert(r.key).second);
    CHECK(!r.en.empty());
  }
}

TEST_CASE("app evaluation: node inherit applied when the policy accepts it, ignored otherwise; compare all is core's") {
  using namespace skewlab;
  Scene abc = *makePreset("abc");
  abc.hierarchy[1].inherit = "fbx-rrs";  // B
  gui::AppState state = gui::makeInitialState(abc);
  state.policy = "fbx-rsrs";
  gui::evaluate(state);
  // B follows fbx-rrs (A is a root, so that is fbx-rrs's B), A and C follow fbx-rsrs.
  const auto rrs = evaluateWorld(abc.hierarchy, "fbx-rrs").world;
  const auto rsrs = evaluateWorld(abc.hierarchy, "fbx-rsrs").world;
  CHECK(state.world.world[1] == rrs[1]);
  CHECK(state.world.world[1] != rsrs[1]);
  CHECK(state.world.world[0] == rsrs[0]);
  // Under a policy of another family the override is not applied (the Inspector says so).
  state.policy = "blender-none";
  gui::evaluate(state);
  CHECK(state.world.world[1] == evaluateWorld(abc.hierarchy, "blender-none").world[1]);
  CHECK(gui::appliedInherits(state.scene.hierarchy, "blender-none")[1].empty());
  CHECK(gui::appliedInherits(state.scene.hierarchy, "fbx-rrss")[1] == "fbx-rrs");
  // Compare all: one result per catalogue row, each the policy's own with the overrides it accepts.
  // The expectation comes from the catalogue's families (core's PolicyInfo::family: a per-node mode
  // stays within one family), not from appliedInherits: a policy of fbx-rrs's family evaluates B
  // with fbx-rrs, every other policy evaluates the scene without the override.
  state.compareAll = true;
  gui::evaluate(state);
  const auto catalog = policyCatalog();
  REQUIRE(state.allWorlds.size() == catalog.size());
  const PolicyInfo* rrsInfo = findPolicyInfo("fbx-rrs");
  REQUIRE(rrsInfo != nullptr);
  Scene plain = abc;
  plain.hierarchy[1].inherit.clear();
  int withOverride = 0, without = 0;
  for (std::size_t i = 0; i < catalog.size(); ++i) {
    CAPTURE(catalog[i].name);
    auto policy = makePolicy<float>(catalog[i].name);
    REQUIRE(policy != nullptr);
    if (catalog[i].family == rrsInfo->family) {
      ++withOverride;
      const std::string_view perNode[] = {"", "fbx-rrs", ""};  // A, B, C
      REQUIRE(abc.hierarchy.size() == 3);
      policy->setNodeInherit(perNode);
      CHECK(state.allWorlds[i].world == policy->evaluate(plain.hierarchy).world);
    } else {
      ++without;
      CHECK(state.allWorlds[i].world == policy->evaluate(plain.hierarchy).world);
    }
  }
  CHECK(withOverride > 1);  // fbx-rrs itself and at least one other mode of its family
  CHECK(without > 0);
}

TEST_CASE("factor-chain lesson: the app's caption and chain line show core's step at fractional t") {
  // Core's factorChainFrame: at lesson time t the transition under way is step ceil(t) (at least 1),
  // so t = 2.5 is half-way to S ("step 3/5: U·K·Uᵀ = S"), 4.999 almost at M and 5 at M.
  gui::AppState state = gui::makeInitialState(*makePreset("abc"));
  REQUIRE(openLesson(state, "factor-chain"));
  gui::evaluate(state);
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
  gui::AppState state = gui::makeInitialState(*makePreset("abc"));
  lessons::stateOf<lessons::SnuggleState>(state).previousFrameReference = true;
  gui::evaluate(state);
  REQUIRE((lessons::stateOf<lessons::SnuggleState>(state).snuggled.status != DecomposeStatus::not_finite));
  REQUIRE(lessons::stateOf<lessons::SnuggleState>(state).history.reference().has_value());  // this frame's U is the next frame's reference
  CHECK(*lessons::stateOf<lessons::SnuggleState>(state).history.reference() == Mat3<double>(lessons::stateOf<lessons::SnuggleState>(state).snuggled.U));
  // B's world matrix stops being finite: its decomposition has no U to follow.
  Hierarchy& h = state.scene.hierarchy;
  const Vec3<float> scale = h[state.selected].local.scale;
  h[state.selected].local.scale.x = std::numeric_limits<float>::infinity();
  gui::evaluate(state);
  REQUIRE((lessons::stateOf<lessons::SnuggleState>(state).snuggled.status == DecomposeStatus::not_finite));
  CHECK_FALSE(lessons::stateOf<lessons::SnuggleState>(state).history.reference().has_value());
  // Finite again: B is snuggled towards I, as if selected afresh.
  h[state.selected].local.scale = scale;
  gui::evaluate(state);
  const AffineDecomposition<float> fresh = affineDecompose(evaluateWorld(h, state.policy).world[static_cast<std::size_t>(state.selected)]);
  CHECK(lessons::stateOf<lessons::SnuggleState>(state).snuggled.snuggleIndex == fresh.snuggleIndex);
  CHECK(lessons::stateOf<lessons::SnuggleState>(state).snuggled.U == fresh.U);
}
