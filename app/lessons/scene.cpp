// scene: the start-up lesson's model: the plain hierarchy under the chosen policy, and the second
// one split or as a ghost, or every policy as small multiples (compare all). Its panel (Matrices)
// is in app/gui. It does NOT compute anything: world matrices are the policies' (evaluate()).
#include "lessons/lesson.hpp"

#include "render/describe_scene.hpp"

#include <skewlab/policy.hpp>

namespace skewlab::lessons {

LessonView describeSceneView(const Workspace& w) {
  const Hierarchy& h = w.scene.hierarchy;
  render::SceneDescription desc;
  desc.sceneName = w.scene.name;
  desc.policyName = w.policy;
  // The selected node's matrices line is the last one left out when a panel has too little room.
  const auto describe = [&](const WorldMatrices<float>& world, const render::SceneDescription& d) {
    render::FrameDesc f = render::describeScene(h, world, d);
    if (w.selected >= 0 && static_cast<std::size_t>(w.selected) < f.panelLines.size()) f.emphasisedPanelLine = w.selected;
    return f;
  };
  if (w.compareAll && w.allWorlds.size() == policyCatalog().size()) {
    // Small multiples: one panel per catalogue policy (render's grid), no matrices lines (the
    // caption carries the selected node's angle), so fifteen panels stay readable.
    LessonView view;
    const auto catalog = policyCatalog();
    for (std::size_t i = 0; i < catalog.size(); ++i) {
      render::SceneDescription d = desc;
      d.policyName = std::string(catalog[i].name);
      d.matricesPanel = false;
      render::FrameDesc f = render::describeScene(h, w.allWorlds[i], d);
      f.caption = render::comparePanelCaption(h, w.allWorlds[i], catalog[i].name, {}, w.selected, true);
      view.panels.push_back(std::move(f));
    }
    return view;
  }
  if (w.splitView) {
    render::SceneDescription second = desc;
    second.policyName = w.comparePolicy;
    return {{describe(w.world, desc), describe(w.compareWorld, second)}, {}};
  }
  if (w.ghostOverlay && w.comparePolicy != w.policy) {
    desc.ghostWorld = &w.compareWorld;
    desc.ghostPolicyName = w.comparePolicy;
  }
  return {{describe(w.world, desc)}, {}};
}

extern const LessonModel kSceneLesson;
const LessonModel kSceneLesson{"scene", text::TextId::lesson_scene_title, text::TextId::lesson_scene_help, nullptr, nullptr,
                               describeSceneView, nullptr, nullptr, nullptr, {}, nullptr};

}  // namespace skewlab::lessons
