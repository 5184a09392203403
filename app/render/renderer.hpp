#pragma once
// renderer: draws FrameDescs with OpenGL 3.3 core into the currently bound framebuffer.
//
// It does: the world grid, node rectangles (fill + outline), ghost outlines, basis arrows, x/y
// angle arcs, and queues all text (caption, names, angle values, grid numbers, matrices panel)
// into a Dear ImGui draw list, so the same code produces headless frames and the GUI's view.
// Sizes (line widths, arrow heads, fonts) scale with the framebuffer height / 720.
// It does NOT: create GL contexts, initialise ImGui (imgui_layer.hpp), own framebuffers
// (offscreen_target.hpp), or compute any number it shows (they come in the FrameDesc, from core).
#include "render/camera.hpp"
#include "render/frame_desc.hpp"
#include "render/gl_loader.hpp"
#include "render/imgui_layer.hpp"
#include "render/offscreen_target.hpp"
#include "render/stroke_geometry.hpp"
#include "render/text_layout.hpp"

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

struct ImDrawList;

namespace skewlab::render {

/// Where a frame's text goes: an ImGui draw list (foreground headless, background in the GUI)
/// and the fonts the current ImGui frame was built with.
struct TextOverlay {
  ImDrawList* drawList = nullptr;
  const OverlayFonts* fonts = nullptr;
};

/// Rows and columns of a multi-panel frame.
struct PanelGrid {
  int rows = 1;
  int columns = 1;
};

/// Panels up to this count share one row (the 1- to 3-panel pictures); more go into more rows.
inline constexpr int kPanelsInOneRow = 3;

/// The grid for `count` panels: the fewest rows r with ceil(count / r) <= kPanelsInOneRow * r, and
/// ceil(count / r) columns: 1 x count up to 3, 2 x 2 for 4, 2 x 3 for 5 and 6, 3 x 5 for 15.
PanelGrid panelGrid(int count);

/// Panel i's rectangle (row-major) in `grid` over `area` (the framebuffer, or the app's central
/// view); edges rounded down, so the panels tile the area exactly.
Viewport panelViewport(PanelGrid grid, int i, Viewport area);

/// Divider widths in px at kReferenceHeight lines: between the panels of a rendered frame
/// (Renderer::drawPanels, `skewlab render`) and of the app's central view (and so the presenter's
/// and `render --story`'s frames).
inline constexpr float kFrameDividerPx = 3.0f;
inline constexpr float kViewDividerPx = 2.0f;

/// The dividers of panel i of `grid` over `area`, into `drawList`: a line down its left edge unless
/// it starts a row, one along its top edge unless it is in the first row, `widthPx` wide at
/// kReferenceHeight lines of `framebuffer`. Renderer::drawPanels and the app's central view both
/// draw them here.
void drawPanelDividers(ImDrawList* drawList, PanelGrid grid, int i, Viewport area, FramebufferSize framebuffer, float widthPx);

class Renderer;
struct RendererCreateResult {
  std::unique_ptr<Renderer> renderer;
  std::string error;  // one line; empty on success
};

class Renderer {
 public:
  /// Loads GL through getProc and builds the shader programs. Requires a current 3.3 core context.
  static RendererCreateResult create(GetProcFn getProc);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws one panel into `panel` of a framebuffer of size `framebuffer`. `framingBounds`, when
  /// given, replaces the frame's own bounds for auto-framing (panels that must share a scale).
  void drawFrame(const FrameDesc& frame, Viewport panel, FramebufferSize framebuffer, const TextOverlay& text,
                 const std::optional<WorldBounds>& framingBounds = std::nullopt);

  /// Draws several panels over the whole framebuffer in panelGrid(count) (one row of equal widths
  /// up to kPanelsInOneRow panels, else a grid), a divider between them. Auto-framed panels with
  /// the same camera kind share one scale, so a comparison is not distorted by framing.
  void drawPanels(std::span<const FrameDesc> panels, FramebufferSize framebuffer, const TextOverlay& text);

  /// A multisampled view: between beginView and endView, drawFrame renders into an offscreen
  /// target the size of `view` (a rectangle of the bound framebuffer, of size `framebuffer`) with
  /// `samples` samples; endView resolves it and copies it into `view`. Panel rectangles, sizes and
  /// text positions stay in framebuffer pixels, so the picture is the one drawFrame would draw
  /// directly, only antialiased, while the rest of the framebuffer (the GUI's ImGui panels) is not
  /// multisampled, which is far cheaper on a software rasterizer. If the target cannot be created,
  /// frames are drawn straight into the framebuffer (no antialiasing) and beginView returns false.
  bool beginView(Viewport view, FramebufferSize framebuffer, int samples = 4);
  void endView();

  /// How each panel's text was fitted (sizes, lines as drawn), in drawing order, since the last
  /// beginView or drawPanels.
  const std::vector<PanelTextReport>& textReports() const { return textReports_; }

  /// The GL table this renderer loaded; the headless target reuses it.
  const GlFunctions& gl() const { return gl_; }

 private:
  explicit Renderer(const GlFunctions& gl) : gl_(gl) {}
  void upload(Viewport panel, FramebufferSize framebuffer);

  struct ViewPass {
    Viewport view;
    FramebufferSize framebuffer;
    unsigned destination = 0;  // the framebuffer bound before beginView
  };
  std::optional<ViewPass> view_;            // set between beginView and endView (target created)
  std::unique_ptr<OffscreenTarget> viewTarget_;  // kept between frames; recreated on resize

  GlFunctions gl_;
  unsigned fillProgram_ = 0, linesProgram_ = 0;
  int fillPanelSize_ = -1, linesPanelSize_ = -1;
  unsigned fillVao_ = 0, fillVbo_ = 0, linesVao_ = 0, linesVbo_ = 0;
  StrokeGeometry geometry_;
  std::vector<PanelTextReport> textReports_;
};

}  // namespace skewlab::render
