// app_state: the app's document and view state, policy evaluation through core, hierarchy edits.
// It does NOT draw or read input.
#include "gui/app_state.hpp"

#include "text/catalogue.hpp"

#include <skewlab/transform.hpp>

#include <algorithm>

namespace skewlab::gui {

AppState makeInitialState(Scene scene) {
  AppState s;
  s.scene = std::move(scene);
  s.originalScene = s.scene;
  const auto catalog = policyCatalog();
  s.policy = catalog.empty() ? std::string() : std::string(catalog[0].name);
  if (!s.scene.policy.empty()) s.policy = s.scene.policy;  // the scene file's "policy" 
  s.comparePolicy = catalog.size() > 1 ? std::string(catalog[1].name) : s.policy;
  s.selected = s.scene.hierarchy.empty() ? kNoParent : std::min<NodeIndex>(1, s.scene.hierarchy.size() - 1);
  return s;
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

EvaluatedInputs inputsOf(const AppState& state) {
  EvaluatedInputs in;
  in.valid = true;
  for (const Hierarchy::Node& n : state.scene.hierarchy.nodes()) {
    in.nodes.emplace_back(n.parent, n.local);
    in.inherits.push_back(n.inherit);
  }
  in.compareAll = state.compareAll;
  in.policy = state.policy;
  in.comparePolicy = state.comparePolicy;
  in.selected = state.selected;
  in.previousFrameReference = state.snuggle.previousFrameReference;
  return in;
}

bool sameInputs(const EvaluatedInputs& a, const EvaluatedInputs& b) {
  const auto sameNode = [](const std::pair<NodeIndex, Transform>& x, const std::pair<NodeIndex, Transform>& y) {
    return x.first == y.first && x.second.position == y.second.position && x.second.rotation == y.second.rotation &&
           x.second.scale == y.second.scale;
  };
  return a.valid && b.valid && a.policy == b.policy && a.comparePolicy == b.comparePolicy && a.selected == b.selected &&
         a.inherits == b.inherits && a.compareAll == b.compareAll &&
         a.previousFrameReference == b.previousFrameReference &&
         std::equal(a.nodes.begin(), a.nodes.end(), b.nodes.begin(), b.nodes.end(), sameNode);
}
}  // namespace

void evaluate(AppState& state) {
  const Hierarchy& h = state.scene.hierarchy;
  if (state.selected >= h.size()) state.selected = h.empty() ? kNoParent : h.size() - 1;
  EvaluatedInputs inputs = inputsOf(state);
  if (sameInputs(inputs, state.evaluated)) return;
  state.evaluated = std::move(inputs);
  evaluateOne(h, state.policy, state.policyObject, state.world);
  evaluateOne(h, state.comparePolicy, state.comparePolicyObject, state.compareWorld);
  if (state.compareAll) {
    const auto catalog = policyCatalog();
    state.allPolicyObjects.resize(catalog.size());
    state.allWorlds.resize(catalog.size());
    for (std::size_t i = 0; i < catalog.size(); ++i)
      evaluateOne(h, std::string(catalog[i].name), state.allPolicyObjects[i], state.allWorlds[i]);
  } else {
    state.allPolicyObjects.clear();
    state.allWorlds.clear();
  }

  LessonResults& l = state.lessons;
  l.valid = state.selected >= 0 && state.selected < h.size();
  if (!l.valid) return;
  const Mat4<float>& m = state.world.world[static_cast<std::size_t>(state.selected)];
  l.decomposition = affineDecompose(m);
  PolarOptions plain, scaled;  // core's iteration cap (PolarOptions::maxIterations)
  plain.method = PolarMethod::newton;
  scaled.method = PolarMethod::scaled;
  plain.keepIterates = scaled.keepIterates = true;
  l.polarPlain = polarDecompose(linearPart(m), plain);
  l.polarScaled = polarDecompose(linearPart(m), scaled);
  AffineOptions options = withDiagnostics();  // the Snuggle table shows all 24 candidate angles
  SnuggleState& sn = state.snuggle;
  if (sn.previousUNode != state.selected) sn.history.reset();  // a new selection starts from I
  if (sn.previousFrameReference) options.snuggleReference = sn.history.reference();
  l.snuggled = affineDecompose(m, options);
  l.shearFree = recomposeShearFree(l.snuggled);
  sn.history.record(l.snuggled);  // core's rule: a not_finite result leaves no reference
  sn.previousUNode = state.selected;
}

bool selectPolicyByIndex(AppState& state, std::size_t index) {
  const auto catalog = policyCatalog();
  if (index >= catalog.size()) return false;
  state.policy = std::string(catalog[index].name);
  return true;
}

void replaceScene(AppState& state, Scene scene, std::filesystem::path path) {
  state.scene = std::move(scene);
  state.originalScene = state.scene;
  state.scenePath = std::move(path);
  state.dirty = false;
  const NodeIndex n = state.scene.hierarchy.size();
  state.selected = n == 0 ? kNoParent : std::min<NodeIndex>(1, n - 1);
  state.chain = {};
  state.polar = {};
  state.snuggle.history.reset();
  if (state.policyObject) state.policyObject->reset();
  if (state.comparePolicyObject) state.comparePolicyObject->reset();
  state.evaluated.valid = false;  // the policies forgot their state: evaluate afresh
}

bool isAncestorOrSelf(const Hierarchy& h, NodeIndex ancestor, NodeIndex node) {
  return h.isAncestorOrSelf(ancestor, node);
}

std::string addChildNode(AppState& state, NodeIndex parent) {
  Hierarchy& h = state.scene.hierarchy;
  if (parent != kNoParent && (parent < 0 || parent >= h.size())) return text::tr(text::TextId::error_no_such_parent);
  std::string name;
  for (int k = h.size() + 1;; ++k) {
    name = "node " + std::to_string(k);
    if (!h.find(name)) break;
  }
  Hierarchy::Node node;
  node.name = name;
  node.parent = parent;
  node.local.position = parent == kNoParent ? Vec3<float>(0.0f) : Vec3<float>(1.5f, 0.0f, 0.0f);
  node.shape = {1.0f, 0.5f};
  // Appending keeps parents before children: the parent already exists.
  state.selected = h.add(std::move(node));
  state.dirty = true;
  return {};
}

namespace {
// After nodes were added, removed or re-sorted: per-index policy state and cached results are stale.
void afterStructureChange(AppState& state) {
  if (state.policyObject) state.policyObject->reset();
  if (state.comparePolicyObject) state.comparePolicyObject->reset();
  state.evaluated.valid = false;
  state.snuggle.history.reset();
  state.dirty = true;
}
}  // namespace

std::string deleteNode(AppState& state, NodeIndex index) {
  Hierarchy& h = state.scene.hierarchy;
  if (index < 0 || index >= h.size()) return "no node selected";
  h.removeSubtree(index);
  state.selected = h.empty() ? kNoParent : 0;
  afterStructureChange(state);
  return {};
}

std::string reparentNode(AppState& state, NodeIndex child, NodeIndex newParent) {
  Hierarchy& h = state.scene.hierarchy;
  if (child < 0 || child >= h.size()) return "no such node";
  if (newParent != kNoParent && (newParent < 0 || newParent >= h.size())) return "no such parent node";
  if (h[child].parent == newParent) return {};
  std::vector<NodeIndex> map;
  try {
    map = h.reparent(child, newParent);
  } catch (const HierarchyError& e) {
    return e.what();  // a cycle: newParent is inside child's subtree
  }
  if (state.selected >= 0 && state.selected < static_cast<NodeIndex>(map.size()))
    state.selected = map[static_cast<std::size_t>(state.selected)];
  afterStructureChange(state);
  return {};
}

std::string renameNode(AppState& state, NodeIndex index, const std::string& name) {
  Hierarchy& h = state.scene.hierarchy;
  if (index < 0 || index >= h.size()) return text::tr(text::TextId::error_no_such_node);
  if (name.empty()) return text::tr(text::TextId::error_empty_name);
  if (auto other = h.find(name); other && *other != index) return text::trf(text::TextId::error_name_taken, name.c_str());
  h.rename(index, name);
  state.dirty = true;
  return {};
}

}  // namespace skewlab::gui
