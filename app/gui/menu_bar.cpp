// menu_bar: the main menu bar: Scene (presets, open, save, screenshot, quit), View (split, ghost,
// convention, text size, language, the lessons), Help, and the document's title at the right.
// It does NOT carry out file actions itself (unsaved_changes.cpp does, after asking).
#include "gui/lessons/lesson.hpp"
#include "gui/panels.hpp"
#include "gui/widgets.hpp"

#include <skewlab/scene.hpp>

namespace skewlab::gui {

namespace {

void sceneMenu(AppState& state) {
  if (!beginMenu(state, TextId::menu_scene, "scene")) return;
  if (beginMenu(state, TextId::menu_presets, "presets")) {
    for (std::string_view name : presetNames()) {
      const std::string n(name);
      if (menuItem(state, text::verbatim(n), "preset-" + n, nullptr, state.scene.name == n && state.scenePath.empty()))
        requestPreset(state, n);
    }
    ImGui::EndMenu();
  }
  tip(TextId::menu_presets_tip);
  if (menuItem(state, TextId::menu_open, "open", tr(TextId::key_ctrl_o))) requestOpen(state);
  if (menuItem(state, TextId::menu_save, "save", tr(TextId::key_ctrl_s))) requestSave(state);
  if (menuItem(state, TextId::menu_save_as, "save-as")) requestSaveAs(state);
  ImGui::Separator();
  if (menuItem(state, TextId::menu_screenshot, "screenshot", tr(TextId::key_f12))) requestScreenshot(state);
  ImGui::Separator();
  if (menuItem(state, TextId::menu_quit, "quit", tr(TextId::key_ctrl_q))) requestQuit(state);
  ImGui::EndMenu();
}

void textSizeMenu(AppState& state) {
  if (beginMenu(state, TextId::menu_text_size, "text-size")) {
    for (int percent : textSizeChoices()) {
      const char* keys = percent == 100 ? tr(TextId::key_ctrl_0) : nullptr;
      if (menuItem(state, trf(TextId::menu_text_size_percent, percent), "text-size-" + std::to_string(percent), keys,
                   state.textSizePercent == percent)) {
        state.textSizePercent = percent;
        state.status = trf(TextId::status_text_size, percent);
      }
    }
    ImGui::EndMenu();
  }
  tip(TextId::menu_text_size_tip);
}

/// View > Language: English / 简体中文, live (the host rebuilds the font atlas and saves imgui.ini).
void languageMenu(AppState& state) {
  if (!beginMenu(state, TextId::menu_language, "language")) return;
  if (menuItem(state, TextId::menu_language_english, "language-en", nullptr, state.language == text::Language::en))
    state.language = text::Language::en;
  if (menuItem(state, TextId::menu_language_chinese, "language-zh", nullptr, state.language == text::Language::zh))
    state.language = text::Language::zh;
  ImGui::EndMenu();
}

void viewMenu(AppState& state) {
  if (!beginMenu(state, TextId::menu_view, "view")) return;
  menuToggle(state, TextId::menu_split_view, "split-view", &state.splitView);
  menuToggle(state, TextId::menu_ghost, "ghost", &state.ghostOverlay);
  menuToggle(state, TextId::menu_row_vectors, "row-vectors", &state.rowVectorView);
  textSizeMenu(state);
  languageMenu(state);
  ImGui::Separator();
  const LessonModel& open = currentLesson(state);
  for (const LessonModel* l : allLessons()) {
    if (menuItem(state, trf(TextId::menu_lesson, tr(l->title)), "lesson-" + std::string(l->id), nullptr, l == &open)) {
      state.lesson = std::string(l->id);
      state.lessonTabRequested = true;
    }
  }
  ImGui::EndMenu();
}

/// "abc  (path)  * unsaved" at the right end of the bar.
void documentTitle(const AppState& state) {
  std::string title = text::verbatim(state.scene.name);
  if (!state.scenePath.empty()) title = trf(TextId::menu_title_with_path, title.c_str(), text::verbatim(state.scenePath.string()).c_str());
  if (state.dirty) title = trf(TextId::menu_title_unsaved, title.c_str());
  ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(title.c_str()).x - 16.0f);
  ImGui::TextColored(state.dirty ? kHighlight : kMuted, "%s", title.c_str());
}

}  // namespace

void showMainMenuBar(AppState& state) {
  logWindowText();
  if (!ImGui::BeginMainMenuBar()) return;
  sceneMenu(state);
  viewMenu(state);
  if (beginMenu(state, TextId::menu_help, "help")) {
    if (menuItem(state, TextId::menu_keyboard_shortcuts, "keyboard-shortcuts", tr(TextId::key_f1), state.showHelp))
      state.showHelp = !state.showHelp;
    ImGui::EndMenu();
  }
  documentTitle(state);
  ImGui::EndMainMenuBar();
}

}  // namespace skewlab::gui
