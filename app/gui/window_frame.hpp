#pragma once
// window_frame: `skewlab app` in a GLFW window, one frame at a time, for both window hosts: the
// desktop's own loop (window_app.cpp) and the browser's emscripten_set_main_loop (app/web).
// It does: create the renderer and the ImGui layer on the window's current context, load and save
// imgui.ini, feed ImGui's GLFW backend, size the style to the framebuffer, scale the pointer to
// framebuffer pixels, and draw the app frame (drawAppFrame) and the panels.
// It does NOT create the window or its context, poll events, swap buffers, run a loop, replay input
// scripts or take screenshots (the hosts do), and draws no panel itself (frame_loop.cpp).
#include "gui/app_host.hpp"
#include "gui/app_state.hpp"

#include <memory>
#include <string>

struct GLFWwindow;

namespace skewlab::render {
class Renderer;
struct GlFunctions;
}  // namespace skewlab::render

namespace skewlab::gui {

class WindowFrames {
 public:
  struct CreateResult {
    std::unique_ptr<WindowFrames> frames;
    std::string error;  // one line when frames is null
  };
  /// Requires `window`'s GL context to be current. `state` must outlive the result. Applies the
  /// saved settings, then options' text size and language (the command line wins).
  static CreateResult create(GLFWwindow* window, AppState& state, const AppOptions& options);
  /// Saves imgui.ini (a failure goes to stderr), shuts ImGui's GLFW backend down, frees GL objects.
  ~WindowFrames();
  WindowFrames(const WindowFrames&) = delete;
  WindowFrames& operator=(const WindowFrames&) = delete;

  /// Reads the window's sizes and starts ImGui's frame (input from the GLFW backend, the pointer in
  /// framebuffer pixels). False when the window is minimised: nothing was started.
  bool begin();
  /// After begin (and any scripted input): clears, draws the app frame advanced by `dt` seconds and
  /// the panels into the default framebuffer.
  void draw(float dt);
  /// After the host's swap: saves imgui.ini when Dear ImGui asks (a failure becomes the status line).
  void afterSwap();

  int framebufferWidth() const { return fbW_; }
  int framebufferHeight() const { return fbH_; }
  const render::GlFunctions& gl() const;
  render::ImGuiLayer& layer() { return *layer_; }

 private:
  WindowFrames(GLFWwindow* window, AppState& state);

  GLFWwindow* window_;
  AppState& state_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::ImGuiLayer> layer_;
  std::string iniPath_;
  text::Language savedLanguage_{};
  bool glfwBackend_ = false;
  int fbW_ = 0, fbH_ = 0, styleHeight_ = 0, stylePercent_ = 0;
};

}  // namespace skewlab::gui
