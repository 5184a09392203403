// input_script: the line-based input script format (see input_script.hpp) and its replay into
// ImGuiIO. It does NOT create windows or contexts.
#include "gui/input_script.hpp"

#include "text/columns.hpp"

#include <GLFW/glfw3.h>  // key code constants only; no GLFW function is called here
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <sstream>

namespace skewlab::gui {

namespace {

/// Splits a line into words; "double quoted" words may hold spaces.
bool tokenize(const std::string& line, std::vector<std::string>& words, std::string& error) {
  words.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    if (std::isspace(static_cast<unsigned char>(line[i]))) { ++i; continue; }
    if (line[i] == '#') break;
    if (line[i] == '"') {
      const std::size_t end = line.find('"', i + 1);
      if (end == std::string::npos) { error = "unterminated quote"; return false; }
      words.push_back(line.substr(i + 1, end - i - 1));
      i = end + 1;
      continue;
    }
    std::size_t end = i;
    while (end < line.size() && !std::isspace(static_cast<unsigned char>(line[end]))) ++end;
    words.push_back(line.substr(i, end - i));
    i = end;
  }
  return true;
}

bool parseInt(const std::string& s, int& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

bool parseFloat(const std::string& s, float& out) {
  try {
    std::size_t used = 0;
    out = std::stof(s, &used);
    return used == s.size();
  } catch (...) {
    return false;
  }
}

int mouseButton(const std::string& s) {
  if (s == "left") return 0;
  if (s == "right") return 1;
  if (s == "middle") return 2;
  return -1;
}

}  // namespace

int keyCodeFromName(const std::string& raw) {
  std::string name = raw;
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return GLFW_KEY_A + (name[0] - 'a');
  if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
  if (name.size() >= 2 && name[0] == 'f') {
    int n = 0;
    if (parseInt(name.substr(1), n) && n >= 1 && n <= 12) return GLFW_KEY_F1 + n - 1;
  }
  static const std::pair<const char*, int> kNamed[] = {
      {"space", GLFW_KEY_SPACE},   {"left", GLFW_KEY_LEFT},     {"right", GLFW_KEY_RIGHT},
      {"up", GLFW_KEY_UP},         {"down", GLFW_KEY_DOWN},     {"enter", GLFW_KEY_ENTER},
      {"escape", GLFW_KEY_ESCAPE}, {"tab", GLFW_KEY_TAB},       {"backspace", GLFW_KEY_BACKSPACE},
      {"delete", GLFW_KEY_DELETE}, {"home", GLFW_KEY_HOME},     {"end", GLFW_KEY_END},
      {"equal", GLFW_KEY_EQUAL},   {"minus", GLFW_KEY_MINUS},
      {"pageup", GLFW_KEY_PAGE_UP}, {"pagedown", GLFW_KEY_PAGE_DOWN},
      {"ctrl", GLFW_KEY_LEFT_CONTROL}, {"shift", GLFW_KEY_LEFT_SHIFT}, {"alt", GLFW_KEY_LEFT_ALT},
  };
  for (const auto& [n, code] : kNamed)
    if (name == n) return code;
  return -1;
}

ScriptParseResult parseInputScript(const std::string& text, const std::string& sourceName) {
  InputScript script;
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> w;
  int lineNo = 0;
  const auto fail = [&](const std::string& message) {
    return ScriptParseResult{std::nullopt, sourceName + ":" + std::to_string(lineNo) + ": " + message};
  };
  while (std::getline(in, line)) {
    ++lineNo;
    std::string tokError;
    if (!tokenize(line, w, tokError)) return fail(tokError);
    if (w.empty()) continue;
    ScriptEvent e;
    e.line = lineNo;
    if (w.size() < 3 || w[0] != "frame" || !parseInt(w[1], e.frame) || e.frame < 0)
      return fail("expected 'frame N EVENT ...' with N >= 0");
    const std::string& verb = w[2];
    const std::size_t args = w.size() - 3;
    if (verb == "mouse") {
      if (args == 2 && parseFloat(w[3], e.x) && parseFloat(w[4], e.y)) {
        e.kind = ScriptEvent::Kind::mouseAt;
      } else if (args == 1 || args == 3) {
        e.kind = ScriptEvent::Kind::mouseAtWidget;
        e.text = w[3];
        if (args == 3 && !(parseFloat(w[4], e.x) && parseFloat(w[5], e.y)))
          return fail("mouse \"WIDGET\" DX DY needs two numbers for the offset");
      } else {
        return fail("expected 'mouse X Y' or 'mouse \"WIDGET\" [DX DY]'");
      }
      script.events.push_back(e);
    } else if (verb == "down" || verb == "up" || verb == "click") {
      if (args != 1 || (e.code = mouseButton(w[3])) < 0) return fail(verb + " needs left, right or middle");
      e.kind = verb == "up" ? ScriptEvent::Kind::buttonUp : ScriptEvent::Kind::buttonDown;
      script.events.push_back(e);
      if (verb == "click") {
        ScriptEvent release = e;
        release.kind = ScriptEvent::Kind::buttonUp;
        ++release.frame;
        script.events.push_back(release);
      }
    } else if (verb == "wheel") {
      if (args != 1 || !parseFloat(w[3], e.y)) return fail("wheel needs one number");
      e.kind = ScriptEvent::Kind::wheel;
      script.events.push_back(e);
    } else if (verb == "key" || verb == "keydown" || verb == "keyup") {
      if (args < 1) return fail(verb + " needs a key name");
      const int code = keyCodeFromName(w[3]);
      if (code < 0) return fail("unknown key \"" + w[3] + "\"");
      std::vector<int> modifiers;
      for (std::size_t k = 4; k < w.size(); ++k) {
        const int m = keyCodeFromName(w[k]);
        if (m != GLFW_KEY_LEFT_CONTROL && m != GLFW_KEY_LEFT_SHIFT && m != GLFW_KEY_LEFT_ALT)
          return fail("unknown modifier \"" + w[k] + "\" (ctrl, shift or alt)");
        modifiers.push_back(m);
      }
      const auto push = [&](int frame, ScriptEvent::Kind kind, int c) {
        ScriptEvent k = e;
        k.frame = frame;
        k.kind = kind;
        k.code = c;
        script.events.push_back(k);
      };
      if (verb != "keyup") {
        for (int m : modifiers) push(e.frame, ScriptEvent::Kind::keyDown, m);
        push(e.frame, ScriptEvent::Kind::keyDown, code);
      }
      if (verb != "keydown") {
        const int at = verb == "key" ? e.frame + 1 : e.frame;
        push(at, ScriptEvent::Kind::keyUp, code);
        for (int m : modifiers) push(at, ScriptEvent::Kind::keyUp, m);
      }
    } else if (verb == "quit") {
      if (args != 0) return fail("quit takes no arguments");
      e.kind = ScriptEvent::Kind::closeWindow;
      script.events.push_back(e);
    } else if (verb == "screenshot") {
      if (args != 1) return fail("screenshot needs one \"FILE.png\"");
      if (std::filesystem::path(w[3]).extension() != ".png") return fail("screenshot wants a .png file, not \"" + w[3] + "\"");
      e.kind = ScriptEvent::Kind::screenshot;
      e.text = w[3];
      script.events.push_back(e);
    } else if (verb == "text") {
      if (args != 1) return fail("text needs one \"quoted string\"");
      e.kind = ScriptEvent::Kind::text;
      e.text = w[3];
      script.events.push_back(e);
    } else {
      return fail("unknown event \"" + verb + "\" (mouse, down, up, click, wheel, key, keydown, keyup, text, quit, screenshot)");
    }
  }
  std::stable_sort(script.events.begin(), script.events.end(),
                   [](const ScriptEvent& a, const ScriptEvent& b) { return a.frame < b.frame; });
  return {std::move(script), {}};
}

ScriptParseResult loadInputScript(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {std::nullopt, "cannot read input script " + path.string()};
  std::ostringstream text;
  text << in.rdbuf();
  return parseInputScript(text.str(), path.string());
}

ScriptFrameActions applyScriptFrame(const InputScript& script, int frame,
                                    const std::map<std::string, std::pair<float, float>, std::less<>>& widgets,
                                    std::string& error) {
  ImGuiIO& io = ImGui::GetIO();
  ScriptFrameActions actions;
  for (const ScriptEvent& e : script.events) {
    if (e.frame != frame) continue;
    switch (e.kind) {
      case ScriptEvent::Kind::mouseAt: io.MousePos = ImVec2(e.x, e.y); break;
      case ScriptEvent::Kind::mouseAtWidget: {
        const auto it = widgets.find(e.text);
        if (it == widgets.end()) {
          if (error.empty())
            error = "script line " + std::to_string(e.line) + ": no widget with the ID \"" + e.text +
                    "\" was drawn on frame " + std::to_string(frame - 1);
          break;
        }
        io.MousePos = ImVec2(it->second.first + e.x, it->second.second + e.y);
        break;
      }
      case ScriptEvent::Kind::buttonDown: io.MouseDown[e.code] = true; break;
      case ScriptEvent::Kind::buttonUp: io.MouseDown[e.code] = false; break;
      case ScriptEvent::Kind::wheel: io.MouseWheel += e.y; break;
      case ScriptEvent::Kind::keyDown:
      case ScriptEvent::Kind::keyUp: {
        const bool down = e.kind == ScriptEvent::Kind::keyDown;
        io.KeysDown[e.code] = down;
        if (e.code == GLFW_KEY_LEFT_CONTROL) io.KeyCtrl = down;
        if (e.code == GLFW_KEY_LEFT_SHIFT) io.KeyShift = down;
        if (e.code == GLFW_KEY_LEFT_ALT) io.KeyAlt = down;
        break;
      }
      case ScriptEvent::Kind::text: {
        text::forEachCodepoint(e.text, [&io](unsigned c) { io.AddInputCharacter(c); });
        break;
      }
      case ScriptEvent::Kind::closeWindow: actions.closeWindow = true; break;
      case ScriptEvent::Kind::screenshot: actions.screenshots.emplace_back(e.text); break;
    }
  }
  return actions;
}

void ScriptedPointer::restore() const {
  if (!active) return;
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = ImVec2(x, y);
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = down[b];
}

void ScriptedPointer::capture() {
  const ImGuiIO& io = ImGui::GetIO();
  active = active || io.MousePos.x > -1e30f;
  x = io.MousePos.x;
  y = io.MousePos.y;
  for (int b = 0; b < 3; ++b) down[b] = io.MouseDown[b];
}

void useGlfwKeyCodesInImGui() {
  ImGuiIO& io = ImGui::GetIO();
  io.KeyMap[ImGuiKey_Tab] = GLFW_KEY_TAB;
  io.KeyMap[ImGuiKey_LeftArrow] = GLFW_KEY_LEFT;
  io.KeyMap[ImGuiKey_RightArrow] = GLFW_KEY_RIGHT;
  io.KeyMap[ImGuiKey_UpArrow] = GLFW_KEY_UP;
  io.KeyMap[ImGuiKey_DownArrow] = GLFW_KEY_DOWN;
  io.KeyMap[ImGuiKey_PageUp] = GLFW_KEY_PAGE_UP;
  io.KeyMap[ImGuiKey_PageDown] = GLFW_KEY_PAGE_DOWN;
  io.KeyMap[ImGuiKey_Home] = GLFW_KEY_HOME;
  io.KeyMap[ImGuiKey_End] = GLFW_KEY_END;
  io.KeyMap[ImGuiKey_Insert] = GLFW_KEY_INSERT;
  io.KeyMap[ImGuiKey_Delete] = GLFW_KEY_DELETE;
  io.KeyMap[ImGuiKey_Backspace] = GLFW_KEY_BACKSPACE;
  io.KeyMap[ImGuiKey_Space] = GLFW_KEY_SPACE;
  io.KeyMap[ImGuiKey_Enter] = GLFW_KEY_ENTER;
  io.KeyMap[ImGuiKey_Escape] = GLFW_KEY_ESCAPE;
  io.KeyMap[ImGuiKey_KeyPadEnter] = GLFW_KEY_KP_ENTER;
  io.KeyMap[ImGuiKey_A] = GLFW_KEY_A;
  io.KeyMap[ImGuiKey_C] = GLFW_KEY_C;
  io.KeyMap[ImGuiKey_V] = GLFW_KEY_V;
  io.KeyMap[ImGuiKey_X] = GLFW_KEY_X;
  io.KeyMap[ImGuiKey_Y] = GLFW_KEY_Y;
  io.KeyMap[ImGuiKey_Z] = GLFW_KEY_Z;
}

}  // namespace skewlab::gui
