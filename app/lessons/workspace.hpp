#pragma once
// workspace: what every lesson and every host shares: the document (a scene, its file), the view
// choices (selection, the two policies, split / ghost / compare-all, the open lesson), each
// lesson's own state by registry id, and core's results for them (world matrices under the
// policies, the selected node's decomposition). Hosts (the window, headless frames, `render`)
// hold one and call evaluate() after every change.
// It does NOT draw, read input or know any host; the interactive app's own state (popups, text
// size, widget positions) is gui::AppState, which extends it.
#include <skewlab/decompose/affine.hpp>
#include <skewlab/policy.hpp>
#include <skewlab/scene.hpp>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace skewlab::lessons {

/// A lesson's own state (its time, its step, its results from core). Each lesson derives one,
/// names its registry row in `static constexpr std::string_view kLessonId`, and the workspace
/// keeps one per row, made by the row's makeState.
struct LessonState {
  virtual ~LessonState() = default;
  /// A new document was loaded (replaceScene): back to the lesson's start, settings kept.
  virtual void sceneReplaced() {}
  /// Nodes were added, removed or re-sorted: anything kept per node index is stale.
  virtual void structureChanged() {}
};

/// What evaluate() last computed from. Equal inputs give equal core results, so evaluate() skips
/// the policies when nothing changed (a playing lesson re-evaluates nothing, only interpolates).
struct EvaluatedInputs {
  bool valid = false;
  std::vector<std::pair<NodeIndex, Transform>> nodes;  // parent and local transform of each node
  std::vector<std::string> inherits;                   // each node's inherit override
  std::string policy, comparePolicy;
  bool compareAll = false;
  NodeIndex selected = kNoParent;
};

/// Core's result for the selected node, shared by the lessons that show it.
struct SelectionResult {
  bool valid = false;                          // a node is selected and evaluated
  AffineDecomposition<float> decomposition{};  // of its world matrix under `policy` (the fast path)
};

struct Workspace {
  Workspace();
  Workspace(Workspace&&) noexcept;
  Workspace& operator=(Workspace&&) noexcept;
  ~Workspace();

  // ---- The document.
  Scene scene;
  std::filesystem::path scenePath;  // empty: not saved yet (a preset)
  bool dirty = false;
  Scene originalScene;  // as loaded: what "reset node" goes back to

  // ---- Selection and views.
  NodeIndex selected = 0;
  std::string policy;         // a policyCatalog() name
  std::string comparePolicy;  // the second policy (split view / ghost)
  bool splitView = false;
  bool compareAll = false;  // the central view: every policy's result in small multiples
  bool ghostOverlay = true;
  std::string lesson;               // the open lesson's registry id (lesson.hpp); "": the first
  bool lessonTabRequested = true;   // a host with tabs selects the open lesson's tab next frame

  // ---- Every lesson's state, by registry id (made for every row with a makeState).
  std::map<std::string, std::unique_ptr<LessonState>, std::less<>> lessonStates;

  // ---- Core results (refreshed by evaluate() when `evaluated` no longer matches).
  EvaluatedInputs evaluated;
  SelectionResult selection;
  std::unique_ptr<InheritancePolicy<float>> policyObject;
  std::unique_ptr<InheritancePolicy<float>> comparePolicyObject;
  WorldMatrices<float> world;
  WorldMatrices<float> compareWorld;
  // compareAll: one policy object and one result per catalogue row, in catalogue order.
  std::vector<std::unique_ptr<InheritancePolicy<float>>> allPolicyObjects;
  std::vector<WorldMatrices<float>> allWorlds;
};

/// Lesson S's state (S::kLessonId's row). Every registry row's state exists from construction.
template <class S>
S& stateOf(Workspace& w) {
  return static_cast<S&>(*w.lessonStates.find(S::kLessonId)->second);
}
template <class S>
const S& stateOf(const Workspace& w) {
  return static_cast<const S&>(*w.lessonStates.find(S::kLessonId)->second);
}

/// Shows `scene` with its file's "policy" (else the first catalogue policy), the second as
/// comparison, node 1 (or the only node) selected, every lesson at its start.
void initWorkspace(Workspace& w, Scene scene);

/// A new workspace showing `scene` (initWorkspace), not yet evaluated.
Workspace makeWorkspace(Scene scene);

/// Brings the world matrices under the policies, the selection's decomposition and every lesson's
/// results (each row's evaluate) up to date; core does the math. Cheap when nothing changed.
/// Recreates policy objects when their names changed. Call it after every edit.
void evaluate(Workspace& w);

/// The node overrides policy `policy` applies: node i's inherit if `policy` accepts it
/// (skewlab::nodeInheritError is empty), else empty (the node follows `policy`).
std::vector<std::string> appliedInherits(const Hierarchy& h, std::string_view policy);

/// Selects catalogue policy `index` (0-based). False if out of range.
bool selectPolicyByIndex(Workspace& w, std::size_t index);

/// Replaces the document (selection and lesson states reset; policies kept).
void replaceScene(Workspace& w, Scene scene, std::filesystem::path path);

/// After nodes were added, removed or re-sorted: per-index policy and lesson state are stale.
void afterStructureChange(Workspace& w);

}  // namespace skewlab::lessons
