// workspace: the shared document and view state, policy evaluation through core, and each
// lesson's evaluation hook. It does NOT draw or read input.
#include "lessons/workspace.hpp"

#include "lessons/lesson.hpp"

#include <algorithm>

namespace skewlab::lessons {

Workspace::Workspace() {
  for (const LessonModel* l : allLessons())
    if (l->makeState != nullptr) lessonStates.emplace(std::string(l->id), l->makeState());
}
Workspace::Workspace(Workspace&&) noexcept = default;
Workspace& Workspace::operator=(Workspace&&) noexcept = default;
Workspace::~Workspace() = default;

void initWorkspace(Workspace& w, Scene scene) {
  w.scene = std::move(scene);
  w.originalScene = w.scene;
  const auto catalog = policyCatalog();
  w.policy = catalog.empty() ? std::string() : std::string(catalog[0].name);
  if (!w.scene.policy.empty()) w.policy = w.scene.policy;  // the scene file's "policy"
  w.comparePolicy = catalog.size() > 1 ? std::string(catalog[1].name) : w.policy;
  w.selected = w.scene.hierarchy.empty() ? kNoParent : std::min<NodeIndex>(1, w.scene.hierarchy.size() - 1);
}

Workspace makeWorkspace(Scene scene) {
  Workspace w;
  initWorkspace(w, std::move(scene));
  return w;
}

std::vector<std::string> appliedInherits(const Hierarchy& h, std::string_view policy) {
  std::vector<std::string> out;
  for (const Hierarchy::Node& n : h.nodes())
    out.push_back(nodeInheritError(policy, n.inherit).empty() ? n.inherit : std::string());
  return out;
}

namespace {
void evaluateOne(const Hierarchy& h, const std::string& name, std::unique_ptr<InheritancePolicy<float>>& object,
                 WorldMatrices<float>& out) {
  if (!object || object->name() != name) object = makePolicy<float>(name);
  out.world.assign(static_cast<std::size_t>(h.size()), Mat4<float>(1.0f));
  if (!object) return;
  const std::vector<std::string> applied = appliedInherits(h, name);
  const std::vector<std::string_view> views(applied.begin(), applied.end());
  object->setNodeInherit(views);  // accepted by construction (appliedInherits)
  object->evaluateInto(h, out.world);
}

EvaluatedInputs inputsOf(const Workspace& w) {
  EvaluatedInputs in;
  in.valid = true;
  for (const Hierarchy::Node& n : w.scene.hierarchy.nodes()) {
    in.nodes.emplace_back(n.parent, n.local);
    in.inherits.push_back(n.inherit);
  }
  in.compareAll = w.compareAll;
  in.policy = w.policy;
  in.comparePolicy = w.comparePolicy;
  in.selected = w.selected;
  return in;
}

bool sameInputs(const EvaluatedInputs& a, const EvaluatedInputs& b) {
  const auto sameNode = [](const std::pair<NodeIndex, Transform>& x, const std::pair<NodeIndex, Transform>& y) {
    return x.first == y.first && x.second.position == y.second.position && x.second.rotation == y.second.rotation &&
           x.second.scale == y.second.scale;
  };
  return a.valid && b.valid && a.policy == b.policy && a.comparePolicy == b.comparePolicy && a.selected == b.selected &&
         a.inherits == b.inherits && a.compareAll == b.compareAll &&
         std::equal(a.nodes.begin(), a.nodes.end(), b.nodes.begin(), b.nodes.end(), sameNode);
}

void evaluatePolicies(Workspace& w) {
  const Hierarchy& h = w.scene.hierarchy;
  evaluateOne(h, w.policy, w.policyObject, w.world);
  evaluateOne(h, w.comparePolicy, w.comparePolicyObject, w.compareWorld);
  if (w.compareAll) {
    const auto catalog = policyCatalog();
    w.allPolicyObjects.resize(catalog.size());
    w.allWorlds.resize(catalog.size());
    for (std::size_t i = 0; i < catalog.size(); ++i)
      evaluateOne(h, std::string(catalog[i].name), w.allPolicyObjects[i], w.allWorlds[i]);
  } else {
    w.allPolicyObjects.clear();
    w.allWorlds.clear();
  }
  SelectionResult& s = w.selection;
  s.valid = w.selected >= 0 && w.selected < h.size();
  if (s.valid) s.decomposition = affineDecompose(w.world.world[static_cast<std::size_t>(w.selected)]);
}
}  // namespace

void evaluate(Workspace& w) {
  const Hierarchy& h = w.scene.hierarchy;
  if (w.selected >= h.size()) w.selected = h.empty() ? kNoParent : h.size() - 1;
  EvaluatedInputs inputs = inputsOf(w);
  const bool changed = !sameInputs(inputs, w.evaluated);
  if (changed) {
    w.evaluated = std::move(inputs);
    evaluatePolicies(w);
  }
  for (const LessonModel* l : allLessons())
    if (l->evaluate != nullptr) l->evaluate(w, changed);
}

bool selectPolicyByIndex(Workspace& w, std::size_t index) {
  const auto catalog = policyCatalog();
  if (index >= catalog.size()) return false;
  w.policy = std::string(catalog[index].name);
  return true;
}

void replaceScene(Workspace& w, Scene scene, std::filesystem::path path) {
  w.scene = std::move(scene);
  w.originalScene = w.scene;
  w.scenePath = std::move(path);
  w.dirty = false;
  const NodeIndex n = w.scene.hierarchy.size();
  w.selected = n == 0 ? kNoParent : std::min<NodeIndex>(1, n - 1);
  for (auto& [id, state] : w.lessonStates) state->sceneReplaced();
  if (w.policyObject) w.policyObject->reset();
  if (w.comparePolicyObject) w.comparePolicyObject->reset();
  w.evaluated.valid = false;  // the policies forgot their state: evaluate afresh
}

void afterStructureChange(Workspace& w) {
  if (w.policyObject) w.policyObject->reset();
  if (w.comparePolicyObject) w.comparePolicyObject->reset();
  w.evaluated.valid = false;
  for (auto& [id, state] : w.lessonStates) state->structureChanged();
  w.dirty = true;
}

}  // namespace skewlab::lessons
