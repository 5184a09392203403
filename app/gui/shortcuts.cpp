// shortcuts: the keyboard. One table (shortcutTable) is what the F1 overlay and `--help` show;
// handleShortcuts is what the keys do: file and view keys here, Space and the arrows through the
// open lesson's playPause / step (lesson registry). Also View > Text size's steps.
// It does NOT read devices: ImGui's IO holds the keys (the window's backend or an input script).
#include "gui/lessons/lesson.hpp"
#include "gui/panels.hpp"
#include "gui/presenter.hpp"
#include "gui/widgets.hpp"

#include <GLFW/glfw3.h>  // key code constants only (io.KeysDown is indexed by GLFW key codes)

namespace skewlab::gui {

std::span<const ShortcutRow> shortcutTable() {
  static const ShortcutRow rows[] = {
      {TextId::key_space, TextId::shortcut_play},
      {TextId::key_arrows, TextId::shortcut_step},
      {TextId::key_policy_numbers, TextId::shortcut_policy},
      {TextId::key_r, TextId::shortcut_reset},
      {TextId::key_ctrl_o, TextId::shortcut_open},
      {TextId::key_ctrl_s, TextId::shortcut_save},
      {TextId::key_ctrl_q, TextId::shortcut_quit},
      {TextId::key_text_size, TextId::shortcut_text_size},
      {TextId::key_f12, TextId::shortcut_screenshot},
      {TextId::key_f1, TextId::shortcut_help},
      {TextId::key_f5, TextId::shortcut_present},
      {TextId::key_ctrl_click, TextId::shortcut_type_value},
  };
  return rows;
}

std::span<const int> textSizeChoices() {
  // Beyond 130 % the side panels would need more than half of a 16:9 window.
  static const int choices[] = {100, 115, 130};
  return choices;
}

void stepTextSize(AppState& state, int direction) {
  const auto choices = textSizeChoices();
  int next = 100;
  if (direction > 0) {
    next = choices.back();
    for (int c : choices)
      if (c > state.textSizePercent) { next = c; break; }
  } else if (direction < 0) {
    next = choices.front();
    for (auto it = choices.rbegin(); it != choices.rend(); ++it)
      if (*it < state.textSizePercent) { next = *it; break; }
  }
  state.textSizePercent = next;
  state.status = trf(TextId::status_text_size, next);
}

namespace {

bool pressed(int key) { return ImGui::IsKeyPressed(key, false); }

/// Ctrl+O, Ctrl+S, Ctrl+Q and the text size. Ctrl+= is Ctrl++ on most layouts (with or without
/// shift); the keypad's + and - work too.
void ctrlKeys(AppState& state) {
  if (pressed(GLFW_KEY_O)) requestOpen(state);
  if (pressed(GLFW_KEY_S)) requestSave(state);
  if (pressed(GLFW_KEY_Q)) requestQuit(state);
  if (pressed(GLFW_KEY_EQUAL) || pressed(GLFW_KEY_KP_ADD)) stepTextSize(state, +1);
  if (pressed(GLFW_KEY_MINUS) || pressed(GLFW_KEY_KP_SUBTRACT)) stepTextSize(state, -1);
  if (pressed(GLFW_KEY_0) || pressed(GLFW_KEY_KP_0)) stepTextSize(state, 0);
}

/// Space and ← / →: the open lesson's, else the playable lesson's (opened first).
void lessonKeys(AppState& state) {
  const LessonModel& open = currentLesson(state);
  const LessonModel* playable = playableLesson();
  if (pressed(GLFW_KEY_SPACE)) {
    const LessonModel* l = open.playPause != nullptr ? &open : playable;
    if (l != nullptr) {
      openLesson(state, l->id);
      l->playPause(state);
    }
  }
  const int dir = ImGui::IsKeyPressed(GLFW_KEY_RIGHT) ? 1 : ImGui::IsKeyPressed(GLFW_KEY_LEFT) ? -1 : 0;
  if (dir == 0) return;
  const LessonModel* l = open.step != nullptr ? &open : playable;
  if (l == nullptr || l->step == nullptr) return;
  l->step(state, dir);
  openLesson(state, l->id);
}

}  // namespace

void handleShortcuts(AppState& state) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;  // typing a path or a name
  if (pressed(GLFW_KEY_F1)) state.showHelp = !state.showHelp;
  if (pressed(GLFW_KEY_F12)) requestScreenshot(state);
  if (pressed(GLFW_KEY_F5)) startPresenting(state);
  if (io.KeyCtrl) {
    ctrlKeys(state);
    return;
  }
  lessonKeys(state);
  for (int k = 0; k < 9; ++k)
    if (pressed(GLFW_KEY_1 + k) && selectPolicyByIndex(state, static_cast<std::size_t>(k)))
      state.status = trf(TextId::status_policy, text::verbatim(state.policy).c_str());
  if (pressed(GLFW_KEY_R)) resetSelectedNode(state);
}

}  // namespace skewlab::gui
