// Unit tests of the app's data behind the panels (no window, no GL): the lesson registry, the
// Snuggle tab's row model against core's candidate matrices, the catalogue's pseudo-locale, and the
// evaluation behind the view (per-node inherit, compare all) against core's policies.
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

TEST_CASE("app evaluation: node inherit applied when the policy accepts it, ignored otherwise, compare all is core's") {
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

TEST_CASE("lesson panels: every panel row names a lesson of the registry") {
  for (const LessonPanel& p : lessonPanels()) {
    CAPTURE(p.id);
    CHECK(findLesson(p.id) != nullptr);
    CHECK((p.draw != nullptr));
  }
}
