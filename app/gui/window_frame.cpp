// window_frame: one frame of `skewlab app` in a GLFW window (see window_frame.hpp). GL entry points
// come from glfwGetProcAddress through the project's loader (render/gl_loader); ImGui's GLFW backend
// feeds input. It does NOT own the window, poll events or swap buffers.
#include "gui/window_frame.hpp"

#include "gui/frame_loop.hpp"
#include "gui/panels.hpp"

#include "render/imgui_layer.hpp"
#include "render/palette.hpp"
#include "render/renderer.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>
#include <imgui_internal.h>  // MarkIniSettingsDirty

#include <algorithm>
#include <cstdio>

namespace skewlab::gui {

WindowFrames::WindowFrames(GLFWwindow* window, AppState& state) : window_(window), state_(state) {}

WindowFrames::CreateResult WindowFrames::create(GLFWwindow* window, AppState& state, const AppOptions& options) {
  std::unique_ptr<WindowFrames> frames(new WindowFrames(window, state));
  const render::GetProcFn getProc = glfwGetProcAddress;
  render::RendererCreateResult renderer = render::Renderer::create(getProc);
  if (!renderer.renderer) return {nullptr, renderer.error};
  render::ImGuiLayerCreateResult layer = render::ImGuiLayer::create(getProc);
  if (!layer.layer) return {nullptr, layer.error};
  frames->renderer_ = std::move(renderer.renderer);
  frames->layer_ = std::move(layer.layer);
  // Window settings and the text size live in the user's config directory, never the working
  // directory; the app reads and writes the file itself (io.IniFilename stays unset), atomically.
  frames->iniPath_ = imguiIniPath();
  registerAppSettings(state);
  if (!frames->iniPath_.empty()) loadImGuiSettings(frames->iniPath_);
  if (options.textSizePercent > 0) state.textSizePercent = options.textSizePercent;  // the command line wins
  if (options.language) state.language = *options.language;
  frames->savedLanguage_ = state.language;
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  frames->glfwBackend_ = true;

  // Warm-up: build the font atlas before the GLFW backend's first frame (it checks the atlas).
  int fbW = 0, fbH = 0;
  glfwGetFramebufferSize(window, &fbW, &fbH);
  requestFrameGlyphs(state, *frames->layer_);
  frames->layer_->beginFrame(std::max(fbW, 1), std::max(fbH, 1));
  ImGui::EndFrame();
  return {std::move(frames), {}};
}

WindowFrames::~WindowFrames() {
  // Dear ImGui saves a few seconds after a change; the last change before quitting is saved here.
  if (!iniPath_.empty() && layer_) {
    if (std::string e = saveImGuiSettings(iniPath_); !e.empty()) std::fprintf(stderr, "skewlab: %s\n", e.c_str());
  }
  if (glfwBackend_) ImGui_ImplGlfw_Shutdown();
  layer_.reset();
  renderer_.reset();
}

const render::GlFunctions& WindowFrames::gl() const { return renderer_->gl(); }

bool WindowFrames::begin() {
  glfwGetFramebufferSize(window_, &fbW_, &fbH_);
  int winW = 0, winH = 0;
  glfwGetWindowSize(window_, &winW, &winH);
  if (fbW_ <= 0 || fbH_ <= 0) return false;  // minimised
  layer_->setUiScale(static_cast<float>(state_.textSizePercent) / 100.0f);
  if (fbH_ != styleHeight_ || state_.textSizePercent != stylePercent_) {
    applyAppStyle(static_cast<float>(fbH_) / render::kReferenceHeight * static_cast<float>(state_.textSizePercent) / 100.0f);
    if (stylePercent_ != 0 && state_.textSizePercent != stylePercent_) ImGui::MarkIniSettingsDirty();  // remember it
    styleHeight_ = fbH_;
    stylePercent_ = state_.textSizePercent;
  }
  ImGui_ImplGlfw_NewFrame();
  // The backend reports the mouse in window coordinates; the UI is laid out in framebuffer
  // pixels (sharp text on hi-DPI screens), so scale the pointer to match.
  ImGuiIO& io = ImGui::GetIO();
  if (winW > 0 && winH > 0 && io.MousePos.x > -1e30f)
    io.MousePos = ImVec2(io.MousePos.x * static_cast<float>(fbW_) / static_cast<float>(winW),
                         io.MousePos.y * static_cast<float>(fbH_) / static_cast<float>(winH));
  return true;
}

void WindowFrames::draw(float dt) {
  const render::GlFunctions& gl = renderer_->gl();
  gl.BindFramebuffer(render::gl::FRAMEBUFFER, 0);
  gl.Viewport(0, 0, fbW_, fbH_);
  const glm::vec4 bg = render::palette::kPanelBackground;  // behind the panels (they draw none)
  gl.ClearColor(bg.r, bg.g, bg.b, 1.0f);
  gl.Clear(render::gl::COLOR_BUFFER_BIT);
  if (state_.language != savedLanguage_) ImGui::MarkIniSettingsDirty();  // View > Language: remember it
  savedLanguage_ = state_.language;
  requestFrameGlyphs(state_, *layer_);
  const render::OverlayFonts& fonts = layer_->beginFrame(fbW_, fbH_);
  chooseFrameLanguage(state_, *layer_);
  drawAppFrame(state_, *renderer_, fonts, fbW_, fbH_, dt);
  layer_->endFrame();
}

void WindowFrames::afterSwap() {
  if (ImGui::GetIO().WantSaveIniSettings && !iniPath_.empty()) {
    if (std::string e = saveImGuiSettings(iniPath_); !e.empty()) state_.status = e;
  }
}

}  // namespace skewlab::gui
