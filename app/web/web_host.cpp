// web_host: the browser's host of `skewlab app` (emscripten): the app's window is the page's canvas
// (emscripten's built-in GLFW, a WebGL2 context), and the browser calls one frame per display
// refresh through emscripten_set_main_loop. Each frame is window_frame.hpp's (WindowFrames), the
// same as the desktop window's.
// Without WebGL2 the page shows the catalogue's one sentence (error_no_webgl2) in its language.
// It does NOT: draw anything itself, read input scripts, take screenshots (F12) or benchmarks, or
// run the headless path (OSMesa is not in the browser: runHeadless answers with one line).
#include "gui/app_host.hpp"
#include "gui/window_frame.hpp"

#include "text/catalogue.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <emscripten.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

namespace skewlab::gui {

namespace {

std::string g_glfwError;

void onGlfwError(int code, const char* description) {
  g_glfwError = "GLFW error " + std::to_string(code) + ": " + (description ? description : "?");
}

/// What lives as long as the page: the main loop outlives the call that started it.
struct WebSession {
  explicit WebSession(AppState initial) : state(std::move(initial)) {}
  AppState state;
  GLFWwindow* window = nullptr;
  std::unique_ptr<WindowFrames> frames;
  std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
};

void frame(void* arg) {
  WebSession& web = *static_cast<WebSession*>(arg);
  // A page has no window to close and nowhere to save to yet: these requests are dropped.
  web.state.requests.quit = false;
  web.state.requests.screenshot = false;
  if (!web.frames->begin()) return;
  const auto now = std::chrono::steady_clock::now();
  const float dt = std::min(0.1f, std::chrono::duration<float>(now - web.last).count());
  web.last = now;
  web.frames->draw(dt);
  web.frames->afterSwap();  // the browser presents the canvas when this callback returns
}

}  // namespace

HostResult runWindowed(AppState& state, const AppOptions& options) {
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) return {1, "cannot initialise GLFW in the browser (" + g_glfwError + ")"};
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  glfwWindowHint(GLFW_SAMPLES, 0);  // only the central view is antialiased (Renderer::beginView)
  // The session is never freed: the page keeps running frames after this function has returned.
  auto* web = new WebSession(std::move(state));
  web->window = glfwCreateWindow(options.width, options.height, "skewlab", nullptr, nullptr);
  if (web->window == nullptr) {
    // No WebGL2 (or WebGL turned off): one sentence in the page's language, shown by shell.html.
    std::fprintf(stderr, "%s\n", text::tr(text::TextId::error_no_webgl2, web->state.language));
    return {1, {}};
  }
  glfwMakeContextCurrent(web->window);
  WindowFrames::CreateResult created = WindowFrames::create(web->window, web->state, options);
  if (!created.frames) return {1, created.error};
  web->frames = std::move(created.frames);
  // Not simulate_infinite_loop: this returns, and so does main; the runtime stays (EXIT_RUNTIME=0).
  emscripten_set_main_loop_arg(frame, web, 0, false);
  return {};
}

HostResult runHeadless(AppState&, const AppOptions&) {
  return {1, "--frames (the offscreen OSMesa path) is not part of the browser build"};
}

}  // namespace skewlab::gui
