#pragma once
// imgui_layer: the Dear ImGui setup shared by the headless renderer and the GLFW app.
//
// It does: create the ImGui context, initialise the OpenGL3 backend through a get-proc function,
// load DejaVu fonts at pixel sizes scaled by the framebuffer height (text is resolution-independent:
// a 2160-line frame shows the same layout as a 720-line one, only sharper), begin/end frames.
// It does NOT: talk to GLFW or OSMesa, read input, or draw the scene (see renderer.hpp). A GLFW
// app calls ImGui_ImplGlfw_InitForOpenGL / ImGui_ImplGlfw_NewFrame itself, around this layer.
#include "render/gl_loader.hpp"

#include <memory>
#include <string>

struct ImFont;
struct ImGuiContext;

namespace skewlab::render {

/// Font sizes at a 720-pixel-high framebuffer; every size scales with height / 720.
struct FontSizes {
  float labelPx = 22.0f;    // node names, angle values
  float captionPx = 28.0f;  // the panel caption
  float monoPx = 18.0f;     // matrices / formulas panel
  float smallPx = 15.0f;    // grid coordinates
};

/// The fonts of one atlas build, for one framebuffer height.
struct OverlayFonts {
  ImFont* label = nullptr;
  ImFont* caption = nullptr;
  ImFont* mono = nullptr;
  ImFont* small = nullptr;
  ImFont* ui = nullptr;    // the app's panels: the sans at smallPx x uiScale (the `small` font at 1)
  float sizeScale = 1.0f;  // framebuffer height / 720 the atlas was built for
  float uiScale = 1.0f;    // the panels' text size, relative to smallPx
};

struct ImGuiLayerOptions {
  std::string sansFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  std::string boldFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";
  std::string monoFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";
  FontSizes sizes;
  bool quiet = false;  // suppress the missing-font warning on stderr
};

class ImGuiLayer;
struct ImGuiLayerCreateResult {
  std::unique_ptr<ImGuiLayer> layer;
  std::string error;  // one line; empty on success
};

/// Owns one ImGui context and its OpenGL3 backend. One per GL context; not thread-safe.
class ImGuiLayer {
 public:
  /// Requires a current GL 3.3 core context whose functions getProc resolves.
  static ImGuiLayerCreateResult create(GetProcFn getProc, ImGuiLayerOptions options = {});
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  /// Starts an ImGui frame for a framebuffer of this size (rebuilding the font atlas when the
  /// height changed) and returns the fonts to draw with.
  const OverlayFonts& beginFrame(int framebufferWidth, int framebufferHeight);
  /// Renders the frame's draw lists into the currently bound framebuffer.
  void endFrame();

  /// The panels' text size relative to FontSizes::smallPx (1: 15 px at 720 lines), clamped to
  /// [0.5, 2]. A change rebuilds the atlas on the next beginFrame.
  void setUiScale(float scale);

  /// True when the DejaVu TTFs were found (false: ImGui's built-in font, scaled).
  bool usingTrueTypeFonts() const { return trueTypeFonts_; }

 private:
  explicit ImGuiLayer(ImGuiLayerOptions options) : options_(std::move(options)) {}
  void rebuildFonts(int framebufferHeight);

  ImGuiLayerOptions options_;
  ImGuiContext* context_ = nullptr;
  bool backendReady_ = false;
  bool trueTypeFonts_ = true;
  int fontHeight_ = 0;
  float uiScale_ = 1.0f;
  OverlayFonts fonts_;
};

}  // namespace skewlab::render
