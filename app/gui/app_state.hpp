#pragma once
// app_state: everything the interactive app knows between frames, as plain data, plus the edits
// the panels make to the scene (add / delete / reparent / rename keep the hierarchy's invariants).
// It does: extend the lessons' workspace (the document, the views, every lesson's state and core's
// results: lessons/workspace.hpp) with what only the interactive app keeps (popups, text size,
// widget positions). It does NOT draw, read input or talk to GL.
#include "lessons/workspace.hpp"
#include "render/text_layout.hpp"
#include "text/catalogue.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace skewlab::gui {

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

struct AppState : lessons::Workspace {
  // ---- View choices of the interactive app only.
  bool rowVectorView = false;      // Matrices panel: show transposes (the source text's convention)
  bool lockUniformScale = false;
  bool showHelp = false;
  int textSizePercent = 100;       // the panels' text (100: 15 px at 720 lines); kept in imgui.ini
  text::Language language = text::Language::en;  // View > Language (en / zh); kept in imgui.ini

  // ---- Messages.
  std::string status;      // one line at the bottom ("saved scene.json", "screenshot: /path")
  std::string errorPopup;  // non-empty: the error modal is open with this text
  std::string shownPopup;  // the ID of the modal shown this frame ("unsaved-changes", ...), for --dump-state
  std::filesystem::path screenshotDirectory = ".";
  HostRequests requests;

  PanelScratch scratch;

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

// The workspace's rules (lessons/workspace.hpp), which the panels call on the app's state.
using lessons::appliedInherits;
using lessons::evaluate;
using lessons::replaceScene;
using lessons::selectPolicyByIndex;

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
