#pragma once
// panels: the app's Dear ImGui panels, one function each (see the index atop panels.cpp).
// Panels read and edit AppState and call core for every number they show; they make no GL calls
// and do no display math of their own beyond degrees <-> radians at the edge (core's helpers).
#include "gui/app_state.hpp"

namespace skewlab::gui {

/// Pixel rectangle of the framebuffer (origin top-left).
struct PanelRect {
  float x = 0, y = 0, width = 0, height = 0;
};

void showMainMenuBar(AppState& state);
void showHierarchyPanel(AppState& state, PanelRect rect);
void showInspectorPanel(AppState& state, PanelRect rect);
void showPolicyPanel(AppState& state, PanelRect rect);
/// The right-hand tab group: Matrices, Factor chain, Polar, Snuggle (the open lesson tab picks the view).
void showLessonTabs(AppState& state, PanelRect rect);
void showMatricesPanel(AppState& state);
void showFactorChainPanel(AppState& state);
void showPolarPanel(AppState& state);
void showSnugglePanel(AppState& state);
void showStatusBar(AppState& state, PanelRect rect);
void showFilePopups(AppState& state);
void showHelpOverlay(AppState& state);

/// Space, arrows, 1-4, R, Ctrl+O, Ctrl+S, Ctrl+Q, F12, F1 (ignored while a text field has focus).
void handleShortcuts(AppState& state);

/// Advances time-driven lessons by dt seconds.
void advanceAnimations(AppState& state, float dtSeconds);

// File actions shared by the menu, the shortcuts and the popups.
void requestOpen(AppState& state);
void requestSave(AppState& state);
void requestPreset(AppState& state, const std::string& name);
void requestScreenshot(AppState& state);
/// Quit (menu, Ctrl+Q, the window's close button, a script's `quit`): asks first when the scene
/// has unsaved changes (Save first / Discard changes / Cancel), else sets requests.quit.
void requestQuit(AppState& state);
void resetSelectedNode(AppState& state);

/// The View > Text size choices (percent of 15 px at 720 lines), and a step through them (-1, +1)
/// or back to 100 % (0), as Ctrl+- / Ctrl+= / Ctrl+0 do.
std::span<const int> textSizeChoices();
void stepTextSize(AppState& state, int direction);

/// The shortcut table of the help overlay, as (keys, action) rows; also used by --help.
struct ShortcutRow {
  const char* keys;
  const char* action;
};
std::span<const ShortcutRow> shortcutTable();

}  // namespace skewlab::gui
