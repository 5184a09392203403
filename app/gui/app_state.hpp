#pragma once
// app_state: everything the interactive app knows between frames, as plain data, plus the edits
// the panels make to the scene (add / delete / reparent / rename keep the hierarchy's invariants).
// It does: hold the scene, selection, policy choice, lesson state and the per-frame core results
// (world matrices from core policies). It does NOT draw, read input or talk to GL.
#include <skewlab/decompose/affine.hpp>
#include <skewlab/policies/decompose.hpp>
#include <skewlab/policy.hpp>
#include <skewlab/scene.hpp>

#include "render/text_layout.hpp"
#include "text/catalogue.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace skewlab::gui {

/// The factor-chain lesson: t runs over [0, kFactorChainSteps]; integer t is a keyframe.
struct FactorChainState {
  float t = 0.0f;
  bool playing = false;
  float stepsPerSecond = 0.5f;
};

struct PolarState {
  int step = 0;  // iterate index shown (clamped per method)
};

struct SnuggleState {
  bool previousFrameReference = false;  // false: snuggle towards I (Shoemake)
  TemporalSnuggle<float> history;         // core's: the last frame's chosen U (for the temporal variant)
  NodeIndex previousUNode = kNoParent;   // whose U that is: another node's U is no reference
};

/// The story lesson (story_steps.hpp): the step shown, presenter mode and the step's animation.
struct StoryState {
  int step = 0;             // 0-based row of storySteps()
  int appliedStep = -1;     // the step whose scene setup is in place (-1: none yet)
  bool presenting = false;  // presenter mode (F5, `skewlab app --story`): the view large, the narration under it
  bool paused = false;      // the step's animation held (its slider still moves it)
  float clock = 0.0f;       // seconds of the step's animation so far
  // The document as it was before the first step replaced it (steps load presets), put back when
  // the story is left for another lesson (story_steps.hpp, leaveStoryIfClosed).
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

/// A request the panels make and the host (window or headless loop) carries out after the frame.
struct HostRequests {
  bool screenshot = false;  // write a PNG of the framebuffer
  bool quit = false;
};

/// Panel-local editing state that must survive between frames (ImGui is immediate mode).
struct PanelScratch {
  // The Euler angles shown for the selected node, kept while the quaternion is unchanged so
  // that dragging one angle does not make the others jump (Euler round trips are not unique).
  NodeIndex eulerNode = kNoParent;
  Quat<float> eulerQuat{1.0f, 0.0f, 0.0f, 0.0f};
  Vec3<float> eulerDeg{0.0f};
  std::string renameBuffer;
  std::string pathBuffer;
  bool openPopupRequested = false;     // show the "Open scene" path field
  bool saveAsPopupRequested = false;   // show the "Save scene as" path field
  bool discardPopupRequested = false;  // ask about unsaved changes first
  bool renamePopupRequested = false;
  // What waits for the unsaved-changes question ("Save first" may go through "Save scene as").
  enum class Pending { none, preset, open, quit } pending = Pending::none;
  std::string pendingPreset;  // Pending::preset: its name
};

/// What evaluate() last computed from. Equal inputs give equal core results, so evaluate() skips
/// the work when nothing changed (a playing lesson re-evaluates nothing, only interpolates).
struct EvaluatedInputs {
  bool valid = false;
  std::vector<std::pair<NodeIndex, Transform>> nodes;  // parent and local transform of each node
  std::vector<std::string> inherits;                   // each node's inherit override
  std::string policy, comparePolicy;
  bool compareAll = false;
  NodeIndex selected = kNoParent;
  bool previousFrameReference = false;
};

/// Core results for the selected node, refreshed by evaluate() whenever its inputs changed.
struct LessonResults {
  bool valid = false;
  AffineDecomposition<float> decomposition{};  // of the selected node's world matrix
  PolarResult<float> polarPlain;               // Newton, keepIterates
  PolarResult<float> polarScaled;              // scaled Newton, keepIterates
  AffineDecomposition<float> snuggled{};       // snuggle towards I or the previous frame's U
  Mat4<float> shearFree{1.0f};                 // recomposeShearFree(snuggled)
};

struct AppState {
  // ---- The document.
  Scene scene;
  std::filesystem::path scenePath;  // empty: not saved yet (a preset)
  bool dirty = false;

  // ---- Selection and views.
  NodeIndex selected = 0;
  std::string policy;         // a core::policyCatalog() name
  std::string comparePolicy;  // the second policy (split view / ghost)
  bool splitView = false;
  bool compareAll = false;  // the central view: every policy's result in small multiples
  bool ghostOverlay = true;
  std::string lesson;              // the open lesson's registry id (lessons/lesson.hpp); "": the first
  bool lessonTabRequested = true;  // select the lesson's tab on the next frame (startup, hotkeys)
  bool rowVectorView = false;      // Matrices panel: show transposes (the source text's convention)
  bool lockUniformScale = false;
  bool showHelp = false;
  int textSizePercent = 100;       // the panels' text (100: 15 px at 720 lines); kept in imgui.ini
  text::Language language = text::Language::en;  // View > Language (en / zh); kept in imgui.ini

  FactorChainState chain;
  PolarState polar;
  SnuggleState snuggle;
  StoryState story;

  // ---- Messages.
  std::string status;      // one line at the bottom ("saved scene.json", "screenshot: /path")
  std::string errorPopup;  // non-empty: the error modal is open with this text
  std::string shownPopup;  // the ID of the modal shown this frame ("unsaved-changes", ...), for --dump-state
  std::filesystem::path screenshotDirectory = ".";
  HostRequests requests;

  PanelScratch scratch;
  Scene originalScene;  // as loaded: what R (reset node) goes back to

  // ---- Core results of this frame (refreshed by evaluate() when `evaluated` no longer matches).
  EvaluatedInputs evaluated;
  LessonResults lessons;
  std::unique_ptr<InheritancePolicy<float>> policyObject;
  std::unique_ptr<InheritancePolicy<float>> comparePolicyObject;
  WorldMatrices<float> world;
  WorldMatrices<float> compareWorld;
  // compareAll: one policy object and one result per catalogue row, in catalogue order.
  std::vector<std::unique_ptr<InheritancePolicy<float>>> allPolicyObjects;
  std::vector<WorldMatrices<float>> allWorlds;

  // ---- What the central view's text looked like last frame (sizes, lines as drawn), for --dump-state.
  std::vector<render::PanelTextReport> viewText;

  // ---- Script support: where each widget, by ID ("inspector/rotation-z"), was last drawn
  // (framebuffer pixels, centre). Never keyed by visible text (widgets.hpp, remember).
  std::map<std::string, std::pair<float, float>, std::less<>> widgetCentres;

  double elapsedSeconds = 0.0;
  long long frameIndex = 0;
};

/// A state showing `scene` with the first catalogue policy, the second as comparison.
AppState makeInitialState(Scene scene);

/// Brings the world matrices under both policies and the selected node's lesson results up to
/// date (core does the math). Cheap when nothing changed since the last call; call it after edits.
/// Recreates policy objects when their names changed.
void evaluate(AppState& state);

/// The node overrides policy `policy` applies: node i's inherit if `policy` accepts it
/// (skewlab::nodeInheritError is empty), else empty (the node follows `policy`). The Inspector shows
/// an override another family's policy cannot apply as not applied.
std::vector<std::string> appliedInherits(const Hierarchy& h, std::string_view policy);

/// Selects catalogue policy `index` (0-based). False if out of range.
bool selectPolicyByIndex(AppState& state, std::size_t index);

/// Replaces the document (selection and lesson state reset; policies kept).
void replaceScene(AppState& state, Scene scene, std::filesystem::path path);

// ---- Hierarchy edits. Each returns an empty string on success, else one line saying why not.

/// Adds a child of `parent` (kNoParent: a root) named "node N"; selects it.
std::string addChildNode(AppState& state, NodeIndex parent);
/// Deletes node `index` and its whole subtree.
std::string deleteNode(AppState& state, NodeIndex index);
/// Makes `newParent` (kNoParent: root) the parent of `child`, keeping the local transform, and
/// re-sorts the flat array so parents stay before children. Rejects cycles.
std::string reparentNode(AppState& state, NodeIndex child, NodeIndex newParent);
/// Renames a node (names stay unique and non-empty).
std::string renameNode(AppState& state, NodeIndex index, const std::string& name);

/// True if `ancestor` is `node` or one of its ancestors.
bool isAncestorOrSelf(const Hierarchy& h, NodeIndex ancestor, NodeIndex node);

}  // namespace skewlab::gui
