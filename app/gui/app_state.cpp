// app_state: the app's state on top of the lessons' workspace, and the hierarchy edits the panels
// make. It does NOT draw or read input; evaluation is the workspace's (lessons/workspace.cpp).
#include "gui/app_state.hpp"

#include "text/catalogue.hpp"

#include <skewlab/transform.hpp>

#include <algorithm>

namespace skewlab::gui {

AppState makeInitialState(Scene scene) {
  AppState s;
  lessons::initWorkspace(s, std::move(scene));
  return s;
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

std::string deleteNode(AppState& state, NodeIndex index) {
  Hierarchy& h = state.scene.hierarchy;
  if (index < 0 || index >= h.size()) return "no node selected";
  h.removeSubtree(index);
  state.selected = h.empty() ? kNoParent : 0;
  lessons::afterStructureChange(state);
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
  lessons::afterStructureChange(state);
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
