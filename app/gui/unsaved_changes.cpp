// unsaved_changes: the file actions (preset, open, save, save as, quit) and the controller that
// puts the unsaved-changes question before any action that would drop changes: the action waits
// in PanelScratch::pending while "Unsaved changes" asks Save first / Discard changes / Cancel
// ("Save first" may go through "Save scene as"). Also the modal popups: path fields, rename, error.
// It does NOT parse or write scene files itself (core/io's loadSceneFile / saveSceneFile).
#include "gui/panels.hpp"
#include "lessons/story.hpp"
#include "gui/widgets.hpp"

#include <skewlab/io/scene_file.hpp>

#include <GLFW/glfw3.h>  // key code constants only (io.KeysDown is indexed by GLFW key codes)
#include <imgui_stdlib.h>

#include <filesystem>

namespace skewlab::gui {

namespace {

// Popup identities ("###id": the same popup whatever language its title is in). The dump's
// "popup" is the id.
constexpr const char* kUnsavedId = "unsaved-changes";
constexpr const char* kOpenId = "open-scene";
constexpr const char* kSaveAsId = "save-scene-as";
constexpr const char* kRenameId = "rename-node";
constexpr const char* kErrorId = "error";

void loadPreset(AppState& state, const std::string& name) {
  if (auto scene = makePreset(name)) {
    replaceScene(state, std::move(*scene), {});
    state.status = trf(TextId::status_loaded_preset, text::verbatim(name).c_str());
  } else {
    state.errorPopup = trf(TextId::error_no_preset, text::verbatim(name).c_str());
  }
}

void openPath(AppState& state, const std::filesystem::path& path) {
  SceneLoadResult loaded = loadSceneFile(path);
  if (!loaded) {
    state.errorPopup = trf(TextId::error_open_failed, text::verbatim(loaded.error).c_str());
    return;
  }
  replaceScene(state, std::move(*loaded.scene), path);
  state.status = trf(TextId::status_opened, text::verbatim(path.string()).c_str());
}

void savePath(AppState& state, const std::filesystem::path& path) {
  const SceneSaveResult saved = saveSceneFile(state.scene, path);
  if (!saved) {
    state.errorPopup = text::verbatim(saved.error);
    return;
  }
  state.scenePath = path;
  state.dirty = false;
  state.status = trf(TextId::status_saved, text::verbatim(std::filesystem::absolute(path).string()).c_str());
}

/// Carries out what waited for the unsaved-changes question (the changes are saved or discarded).
void continuePending(AppState& state) {
  PanelScratch& sc = state.scratch;
  const PanelScratch::Pending pending = sc.pending;
  sc.pending = PanelScratch::Pending::none;
  switch (pending) {
    case PanelScratch::Pending::none: break;
    case PanelScratch::Pending::preset: loadPreset(state, sc.pendingPreset); break;
    case PanelScratch::Pending::open:
      sc.pathBuffer = state.scenePath.string();
      sc.openPopupRequested = true;
      break;
    case PanelScratch::Pending::quit: state.requests.quit = true; break;
  }
  sc.pendingPreset.clear();
}

/// Asks about unsaved changes before `pending`, or carries it out at once on a clean scene.
void askBefore(AppState& state, PanelScratch::Pending pending) {
  state.scratch.pending = pending;
  if (state.dirty)
    state.scratch.discardPopupRequested = true;
  else
    continuePending(state);
}

/// BeginPopupModal of the popup `id` titled `title`; while it is open the dump reports its id.
bool beginModal(AppState& state, TextId title, const char* id) {
  logWindowText();  // before Begin: the title too (a closed popup leaves the log running: harmless)
  if (!ImGui::BeginPopupModal(text::label(title, id).c_str(), nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return false;
  state.shownPopup = id;
  return true;
}

/// The path field of Open / Save as. Accepting returns true; Cancel (or Esc) drops any action
/// that was waiting for the save.
bool pathPopup(TextId title, const char* id, TextId action, const char* actionId, std::string& buffer, AppState& state) {
  bool accepted = false;
  if (!beginModal(state, title, id)) return false;
  ImGui::TextUnformatted(tr(TextId::popup_path_prompt));
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  ImGui::SetNextItemWidth(420.0f * ImGui::GetFontSize() / 15.0f);
  const bool enter = ImGui::InputText("##path", &buffer, ImGuiInputTextFlags_EnterReturnsTrue);
  remember(state, std::string(id) + "/path");
  tip(TextId::popup_path_tip);
  if (ImGui::Button(text::label(action, actionId).c_str()) || enter) {
    accepted = !buffer.empty();
    ImGui::CloseCurrentPopup();
  }
  remember(state, std::string(id) + "/" + actionId);
  ImGui::SameLine();
  if (ImGui::Button(text::label(TextId::popup_cancel, "cancel").c_str()) || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) {
    state.scratch.pending = PanelScratch::Pending::none;
    ImGui::CloseCurrentPopup();
  }
  remember(state, std::string(id) + "/cancel");
  ImGui::EndPopup();
  return accepted;
}

void unsavedChangesPopup(AppState& state) {
  PanelScratch& sc = state.scratch;
  if (!beginModal(state, TextId::popup_unsaved_title, kUnsavedId)) return;
  ImGui::TextUnformatted(trf(sc.pending == PanelScratch::Pending::quit ? TextId::popup_unsaved_quit : TextId::popup_unsaved_continue,
                             text::verbatim(state.scene.name).c_str())
                             .c_str());
  if (ImGui::Button(text::label(TextId::popup_save_first, "save").c_str())) {
    ImGui::CloseCurrentPopup();
    requestSave(state);  // saved in place, or through "Save scene as" for a new file
    if (!state.dirty) continuePending(state);
    else if (!sc.saveAsPopupRequested) sc.pending = PanelScratch::Pending::none;  // failed: error shown
  }
  remember(state, std::string(kUnsavedId) + "/save");
  ImGui::SameLine();
  if (ImGui::Button(text::label(TextId::popup_discard_changes, "discard").c_str())) {
    ImGui::CloseCurrentPopup();
    // Quitting drops the changes now. An open or a preset drops them when the new scene
    // replaces this one; if the open is cancelled or fails, the changes are still there and
    // still unsaved.
    if (sc.pending == PanelScratch::Pending::quit) state.dirty = false;
    continuePending(state);
  }
  remember(state, std::string(kUnsavedId) + "/discard");
  ImGui::SameLine();
  if (ImGui::Button(text::label(TextId::popup_cancel, "cancel").c_str()) || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) {
    ImGui::CloseCurrentPopup();
    sc.pending = PanelScratch::Pending::none;
  }
  remember(state, std::string(kUnsavedId) + "/cancel");
  ImGui::EndPopup();
}

void renamePopup(AppState& state) {
  PanelScratch& sc = state.scratch;
  if (!beginModal(state, TextId::popup_rename_title, kRenameId)) return;
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  const bool enter = ImGui::InputText(text::label(TextId::popup_rename_name, "name").c_str(), &sc.renameBuffer,
                                      ImGuiInputTextFlags_EnterReturnsTrue);
  remember(state, std::string(kRenameId) + "/name");
  if (ImGui::Button(text::label(TextId::popup_rename, "rename").c_str()) || enter) {
    const std::string error = renameNode(state, state.selected, sc.renameBuffer);
    if (!error.empty()) state.status = error;
    ImGui::CloseCurrentPopup();
  }
  remember(state, std::string(kRenameId) + "/rename");
  ImGui::SameLine();
  if (ImGui::Button(text::label(TextId::popup_cancel, "cancel").c_str())) ImGui::CloseCurrentPopup();
  remember(state, std::string(kRenameId) + "/cancel");
  ImGui::EndPopup();
}

void errorPopup(AppState& state) {
  if (!beginModal(state, TextId::popup_error_title, kErrorId)) return;
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 36.0f);
  ImGui::TextUnformatted(state.errorPopup.c_str());
  ImGui::PopTextWrapPos();
  if (ImGui::Button(text::label(TextId::popup_ok, "ok").c_str()) || ImGui::IsKeyPressed(GLFW_KEY_ENTER) ||
      ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) {
    state.errorPopup.clear();
    ImGui::CloseCurrentPopup();
  }
  remember(state, std::string(kErrorId) + "/ok");
  ImGui::EndPopup();
}

/// Opens the popups the frame asked for (ImGui opens a popup by id, in the window stack it runs in).
void openRequestedPopups(AppState& state) {
  PanelScratch& sc = state.scratch;
  const auto open = [](TextId title, const char* id) { ImGui::OpenPopup(text::label(title, id).c_str()); };
  if (sc.discardPopupRequested) { open(TextId::popup_unsaved_title, kUnsavedId); sc.discardPopupRequested = false; }
  if (sc.openPopupRequested) { open(TextId::popup_open_title, kOpenId); sc.openPopupRequested = false; }
  if (sc.saveAsPopupRequested) { open(TextId::popup_save_as_title, kSaveAsId); sc.saveAsPopupRequested = false; }
  if (sc.renamePopupRequested) { open(TextId::popup_rename_title, kRenameId); sc.renamePopupRequested = false; }
  if (!state.errorPopup.empty() && !ImGui::IsPopupOpen(text::label(TextId::popup_error_title, kErrorId).c_str()))
    open(TextId::popup_error_title, kErrorId);
}

}  // namespace

void requestOpen(AppState& state) { askBefore(state, PanelScratch::Pending::open); }

void requestSave(AppState& state) {
  if (state.scenePath.empty()) {
    state.scratch.pathBuffer = state.scene.name + ".json";
    state.scratch.saveAsPopupRequested = true;
    return;
  }
  savePath(state, state.scenePath);
}

void requestSaveAs(AppState& state) {
  state.scratch.pathBuffer = state.scenePath.empty() ? state.scene.name + ".json" : state.scenePath.string();
  state.scratch.saveAsPopupRequested = true;
}

void requestPreset(AppState& state, const std::string& name) {
  state.scratch.pendingPreset = name;
  askBefore(state, PanelScratch::Pending::preset);
}

void requestScreenshot(AppState& state) { state.requests.screenshot = true; }

void reportScreenshot(AppState& state, const std::filesystem::path& path, const std::string& error) {
  state.status = error.empty()
                     ? trf(TextId::status_screenshot, text::verbatim(std::filesystem::absolute(path).lexically_normal().string()).c_str())
                     : text::verbatim(error);
}

void requestQuit(AppState& state) {
  lessons::returnFromStoryIfUnsaved(state);  // the story showed presets over unsaved work: ask about that work
  askBefore(state, PanelScratch::Pending::quit);
}

void resetSelectedNode(AppState& state) {
  if (!hasSelection(state)) return;
  auto& node = state.scene.hierarchy[state.selected];
  const auto original = state.originalScene.hierarchy.find(node.name);
  node.local = original ? state.originalScene.hierarchy[*original].local : Transform{};
  node.shape = original ? state.originalScene.hierarchy[*original].shape : Shape{};
  state.dirty = true;
  state.status = trf(original ? TextId::status_reset_loaded : TextId::status_reset_identity, text::verbatim(node.name).c_str());
}

void showFilePopups(AppState& state) {
  PanelScratch& sc = state.scratch;
  state.shownPopup.clear();
  openRequestedPopups(state);
  unsavedChangesPopup(state);
  if (pathPopup(TextId::popup_open_title, kOpenId, TextId::popup_open, "open", sc.pathBuffer, state))
    openPath(state, sc.pathBuffer);
  if (pathPopup(TextId::popup_save_as_title, kSaveAsId, TextId::popup_save, "save", sc.pathBuffer, state)) {
    savePath(state, sc.pathBuffer);
    if (!state.dirty) continuePending(state);  // e.g. quit after "Save first" on a new scene
    else sc.pending = PanelScratch::Pending::none;  // the save failed (error shown): do nothing
  }
  renamePopup(state);
  errorPopup(state);
}

}  // namespace skewlab::gui
