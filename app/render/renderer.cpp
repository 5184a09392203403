// renderer: builds each panel's geometry on the CPU (stroke_geometry), draws it with the fill and
// lines programs (shaders/fill.*, shaders/lines.*), and queues the text into an ImGui draw list.
// It does NOT compute angles or matrices: those arrive in the FrameDesc, computed by core.
#include "render/renderer.hpp"

#include "render/embedded_shaders.hpp"
#include "render/palette.hpp"
#include "text/number_format.hpp"
#include "text/phrase.hpp"

#include <skewlab/conventions.hpp>

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <vector>

namespace skewlab::render {

namespace {

// Text never gets smaller than this at a 720-line frame (scaled with the frame height): the
// caption's 28 px may shrink to 20, the bottom band's 18 px to 15 (the panels' own text size);
// then the band takes its compact lines, and what still does not fit wraps.
constexpr float kMinCaptionPx = 20.0f;
constexpr float kMinBandTextPx = 15.0f;
constexpr float kMaxBandFraction = 0.4f;  // of the panel height, for the bottom band

// ---- GL helpers --------------------------------------------------------------------------------

struct ProgramResult {
  unsigned program = 0;
  std::string error;
};

unsigned compileStage(const GlFunctions& gl, gl::GLenum stage, std::string_view source, std::string_view name,
                      std::string& error) {
  const gl::GLuint shader = gl.CreateShader(stage);
  const gl::GLchar* text = source.data();
  const gl::GLint length = static_cast<gl::GLint>(source.size());
  gl.ShaderSource(shader, 1, &text, &length);
  gl.CompileShader(shader);
  gl::GLint ok = 0;
  gl.GetShaderiv(shader, gl::COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
    error = std::string(name) + " does not compile: " + log;
    std::replace(error.begin(), error.end(), '\n', ' ');
    gl.DeleteShader(shader);
    return 0;
  }
  return shader;
}

ProgramResult buildProgram(const GlFunctions& gl, std::string_view stem) {
  const std::string vertName = std::string(stem) + ".vert", fragName = std::string(stem) + ".frag";
  const std::string_view vertSource = embeddedShader(vertName, kBuildGlslDialect),
                         fragSource = embeddedShader(fragName, kBuildGlslDialect);
  if (vertSource.empty() || fragSource.empty()) return {0, "shader " + std::string(stem) + " is not embedded"};
  std::string error;
  const unsigned vs = compileStage(gl, gl::VERTEX_SHADER, vertSource, vertName, error);
  if (!vs) return {0, error};
  const unsigned fs = compileStage(gl, gl::FRAGMENT_SHADER, fragSource, fragName, error);
  if (!fs) {
    gl.DeleteShader(vs);
    return {0, error};
  }
  const gl::GLuint program = gl.CreateProgram();
  gl.AttachShader(program, vs);
  gl.AttachShader(program, fs);
  gl.LinkProgram(program);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  gl::GLint ok = 0;
  gl.GetProgramiv(program, gl::LINK_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
    gl.DeleteProgram(program);
    std::string message = "shader program " + std::string(stem) + " does not link: " + log;
    std::replace(message.begin(), message.end(), '\n', ' ');
    return {0, message};
  }
  return {program, {}};
}

// ---- Text helpers -----------------------------------------------------------------------------

ImU32 toImColor(const glm::vec4& c) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a));
}

ImVec2 textSize(ImFont* font, float size, const std::string& text) {
  return font->CalcTextSizeA(size, FLT_MAX, 0.0f, text.c_str());
}

TextWidthFn textWidth(ImFont* font) {
  return [font](std::string_view text, float size) {
    return font->CalcTextSizeA(size, FLT_MAX, 0.0f, text.data(), text.data() + text.size()).x;
  };
}

struct PixelRect {
  glm::vec2 min, max;
  bool overlaps(const PixelRect& o) const {
    return min.x < o.max.x && o.min.x < max.x && min.y < o.max.y && o.min.y < max.y;
  }
};

/// Greedy label placement: a label slides along its preferred direction until it overlaps none
/// of the labels placed before it.
class LabelPlacer {
 public:
  explicit LabelPlacer(PixelRect area) : area_(area) {}
  std::optional<PixelRect> place(glm::vec2 centre, glm::vec2 size, glm::vec2 pushDirection, int maxSteps) {
    const float step = 0.5f * std::max(size.y, 1.0f);
    for (int k = 0; k <= maxSteps; ++k) {
      const glm::vec2 c = centre + pushDirection * (step * static_cast<float>(k));
      PixelRect r{c - 0.5f * size, c + 0.5f * size};
      // Keep inside the plot: shift back in rather than fail.
      const glm::vec2 shiftIn = glm::max(area_.min - r.min, glm::vec2(0.0f)) - glm::max(r.max - area_.max, glm::vec2(0.0f));
      r.min += shiftIn;
      r.max += shiftIn;
      const bool free = std::none_of(placed_.begin(), placed_.end(), [&](const PixelRect& p) { return p.overlaps(r); });
      if (free) {
        placed_.push_back(r);
        return r;
      }
    }
    return std::nullopt;
  }
  void block(const PixelRect& r) { placed_.push_back(r); }

 private:
  PixelRect area_;
  std::vector<PixelRect> placed_;
};

double niceStep(double raw) {
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return p * (m <= 1.0 ? 1.0 : m <= 2.0 ? 2.0 : m <= 5.0 ? 5.0 : 10.0);
}

glm::vec2 safeNormalize(glm::vec2 v, glm::vec2 fallback) {
  const float l = glm::length(v);
  return l > 1e-5f ? v / l : fallback;
}

// Sizes at a 720-line framebuffer; multiplied by the height scale.
struct Metrics {
  float s;
  float pad() const { return 10.0f * s; }
  float gridMinorWidth() const { return 1.0f * s; }
  float gridMajorWidth() const { return 1.5f * s; }
  float gridAxisWidth() const { return 2.5f * s; }
  float outlineWidth() const { return 3.0f * s; }
  float ghostWidth() const { return 2.5f * s; }
  float ghostDash() const { return 9.0f * s; }
  float arrowShaft() const { return 4.0f * s; }
  float arrowHeadLength() const { return 20.0f * s; }
  float arrowHeadWidth() const { return 16.0f * s; }
  float arcWidth() const { return 3.0f * s; }
  float arcRadius() const { return 46.0f * s; }
  float arcStack() const { return 14.0f * s; }
  float originDot() const { return 5.5f * s; }
  float labelMargin() const { return 48.0f * s; }
  float minorGridSpacing() const { return 22.0f * s; }
};

}  // namespace

// ---- Renderer ---------------------------------------------------------------------------------

RendererCreateResult Renderer::create(GetProcFn getProc) {
  GlLoadResult loaded = loadGl(getProc);
  if (!loaded.functions) return {nullptr, loaded.error};
  std::unique_ptr<Renderer> r(new Renderer(*loaded.functions));
  const GlFunctions& gl = r->gl_;
  ProgramResult fill = buildProgram(gl, "fill");
  if (!fill.program) return {nullptr, fill.error};
  r->fillProgram_ = fill.program;
  ProgramResult lines = buildProgram(gl, "lines");
  if (!lines.program) return {nullptr, lines.error};
  r->linesProgram_ = lines.program;
  r->fillPanelSize_ = gl.GetUniformLocation(r->fillProgram_, "uPanelSize");
  r->linesPanelSize_ = gl.GetUniformLocation(r->linesProgram_, "uPanelSize");

  gl.GenVertexArrays(1, &r->fillVao_);
  gl.GenBuffers(1, &r->fillVbo_);
  gl.BindVertexArray(r->fillVao_);
  gl.BindBuffer(gl::ARRAY_BUFFER, r->fillVbo_);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 2, gl::FLOAT, gl::FALSE_, sizeof(FillVertex),
                         reinterpret_cast<const void*>(offsetof(FillVertex, position)));
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(1, 4, gl::FLOAT, gl::FALSE_, sizeof(FillVertex),
                         reinterpret_cast<const void*>(offsetof(FillVertex, color)));

  gl.GenVertexArrays(1, &r->linesVao_);
  gl.GenBuffers(1, &r->linesVbo_);
  gl.BindVertexArray(r->linesVao_);
  gl.BindBuffer(gl::ARRAY_BUFFER, r->linesVbo_);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 2, gl::FLOAT, gl::FALSE_, sizeof(LineVertex),
                         reinterpret_cast<const void*>(offsetof(LineVertex, position)));
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(1, 4, gl::FLOAT, gl::FALSE_, sizeof(LineVertex),
                         reinterpret_cast<const void*>(offsetof(LineVertex, color)));
  gl.EnableVertexAttribArray(2);
  gl.VertexAttribPointer(2, 2, gl::FLOAT, gl::FALSE_, sizeof(LineVertex),
                         reinterpret_cast<const void*>(offsetof(LineVertex, dash)));
  gl.BindVertexArray(0);
  gl.BindBuffer(gl::ARRAY_BUFFER, 0);
  if (gl.GetError() != gl::NO_ERROR) return {nullptr, "OpenGL error while creating the renderer's buffers"};
  return {std::move(r), {}};
}

Renderer::~Renderer() {
  if (fillVbo_) gl_.DeleteBuffers(1, &fillVbo_);
  if (linesVbo_) gl_.DeleteBuffers(1, &linesVbo_);
  if (fillVao_) gl_.DeleteVertexArrays(1, &fillVao_);
  if (linesVao_) gl_.DeleteVertexArrays(1, &linesVao_);
  if (fillProgram_) gl_.DeleteProgram(fillProgram_);
  if (linesProgram_) gl_.DeleteProgram(linesProgram_);
}

bool Renderer::beginView(Viewport view, FramebufferSize framebuffer, int samples) {
  view_.reset();
  textReports_.clear();
  if (view.width <= 0 || view.height <= 0) return false;
  if (!viewTarget_ || viewTarget_->width() != view.width || viewTarget_->height() != view.height ||
      viewTarget_->samples() != std::clamp(samples, 1, std::max(1, queryFramebufferLimits(gl_).maxSamples))) {
    viewTarget_.reset();
    viewTarget_ = OffscreenTarget::create(gl_, view.width, view.height, samples).target;
    if (!viewTarget_) return false;
  }
  gl::GLint destination = 0;
  gl_.GetIntegerv(gl::DRAW_FRAMEBUFFER_BINDING, &destination);
  view_ = ViewPass{view, framebuffer, static_cast<unsigned>(destination)};
  viewTarget_->bind();
  return true;
}

void Renderer::endView() {
  if (!view_) return;
  const ViewPass pass = *view_;
  view_.reset();
  // GL's window origin is bottom-left; Viewport's is top-left.
  viewTarget_->copyTo(pass.destination, pass.view.x, pass.framebuffer.height - (pass.view.y + pass.view.height));
  gl_.Viewport(0, 0, pass.framebuffer.width, pass.framebuffer.height);
}

void Renderer::upload(Viewport panel, FramebufferSize framebuffer) {
  const GlFunctions& gl = gl_;
  // The bound GL framebuffer covers the whole framebuffer, or only the view of a view pass.
  const Viewport target = view_ ? view_->view : Viewport{0, 0, framebuffer.width, framebuffer.height};
  // GL's window origin is bottom-left; Viewport's is top-left.
  const int glX = panel.x - target.x;
  const int glY = target.height - (panel.y - target.y + panel.height);
  gl.Viewport(glX, glY, panel.width, panel.height);
  gl.Enable(gl::SCISSOR_TEST);
  gl.Scissor(glX, glY, panel.width, panel.height);
  gl.Disable(gl::DEPTH_TEST);
  gl.Disable(gl::CULL_FACE);
  gl.Disable(gl::STENCIL_TEST);
  const glm::vec4 bg = palette::kBackground;
  gl.ClearColor(bg.r, bg.g, bg.b, 1.0f);
  gl.Clear(gl::COLOR_BUFFER_BIT);
  gl.Enable(gl::BLEND);
  gl.BlendFuncSeparate(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA, gl::ONE, gl::ONE_MINUS_SRC_ALPHA);

  const auto& fill = geometry_.fillVertices();
  const auto& lines = geometry_.lineVertices();
  // Fresh storage, then the data ("orphaning"): the panel drawn before this one may still be
  // reading the old storage, and re-specifying a buffer of the same size in place makes llvmpipe
  // finish that panel first (split views and the polar lesson draw two panels a frame).
  const auto fillBuffer = [&](unsigned vbo, std::size_t bytes, const void* data) {
    gl.BindBuffer(gl::ARRAY_BUFFER, vbo);
    gl.BufferData(gl::ARRAY_BUFFER, static_cast<gl::GLsizeiptr>(bytes), nullptr, gl::STREAM_DRAW);
    gl.BufferSubData(gl::ARRAY_BUFFER, 0, static_cast<gl::GLsizeiptr>(bytes), data);
  };
  fillBuffer(fillVbo_, fill.size() * sizeof(FillVertex), fill.data());
  fillBuffer(linesVbo_, lines.size() * sizeof(LineVertex), lines.data());
  const float w = static_cast<float>(panel.width), h = static_cast<float>(panel.height);
  gl.UseProgram(fillProgram_);
  gl.Uniform2f(fillPanelSize_, w, h);
  gl.UseProgram(linesProgram_);
  gl.Uniform2f(linesPanelSize_, w, h);

  for (const DrawRun& run : geometry_.runs()) {
    const bool isFill = run.pass == Pass::fill;
    gl.UseProgram(isFill ? fillProgram_ : linesProgram_);
    gl.BindVertexArray(isFill ? fillVao_ : linesVao_);
    gl.DrawArrays(gl::TRIANGLES, run.first, run.count);
  }
  gl.BindVertexArray(0);
  gl.BindBuffer(gl::ARRAY_BUFFER, 0);
  gl.UseProgram(0);
  gl.Disable(gl::SCISSOR_TEST);
}

namespace {

// ---- drawFrame's phases -----------------------------------------------------------------------
// drawFrame runs them in this order: layout, grid, node shapes, node screen bases, angle arcs,
// arrows and dots, bands (all CPU geometry, then one upload), then the text (grid numbers, angle
// values, names, axis letters, caption and bottom lines) into the ImGui draw list.

/// Phase 1: where the caption band, the bottom band and the plot go in a panel.
struct PanelLayout {
  PanelTextReport fitted;  // the caption and bottom lines as they will be drawn
  float captionBandH = 0.0f;
  float linesBandH = 0.0f;  // 0 without bottom lines
  Viewport plot;            // panel-local
  PixelRect plotRect;
};

/// Caption band on top, matrices band at the bottom, the plot in between. Text too wide for the
/// panel is fitted by text_layout's rules, never below the minimum sizes. Without fonts (no text
/// overlay) the bands take the preferred sizes, so the geometry is the same.
PanelLayout layoutPanel(const FrameDesc& frame, Viewport panel, const Metrics& m, const OverlayFonts* fonts) {
  const float panelW = static_cast<float>(panel.width), panelH = static_cast<float>(panel.height);
  PanelLayout layout;
  FittedText& caption = layout.fitted.caption;
  FittedText& band = layout.fitted.band;
  const float captionPreferred = fonts != nullptr ? fonts->caption->FontSize : 28.0f * m.s;
  if (fonts != nullptr) {
    const std::string captionLine[1] = {frame.caption};
    TextFitRequest c;
    c.lines = captionLine;
    c.widthPx = panelW - 2.0f * 1.4f * m.pad();
    c.preferredPx = captionPreferred;
    c.minimumPx = std::min(captionPreferred, kMinCaptionPx * m.s);
    c.lineSpacing = 1.15f;
    c.maxHeightPx = 3.0f * std::round(captionPreferred * c.lineSpacing);
    caption = fitText(c, textWidth(fonts->caption));
    if (!frame.panelLines.empty()) {
      TextFitRequest b;
      b.lines = frame.panelLines;
      b.compactLines = frame.compactPanelLines;
      b.emphasised = frame.emphasisedPanelLine;
      b.widthPx = panelW - 4.0f * m.pad();
      b.maxHeightPx = std::max(0.0f, kMaxBandFraction * panelH - 2.0f * m.pad());
      b.preferredPx = fonts->mono->FontSize;
      b.minimumPx = std::min(b.preferredPx, kMinBandTextPx * m.s);
      band = fitText(b, textWidth(fonts->mono));
    }
  } else {
    caption.sizePx = captionPreferred;
    caption.lines = {frame.caption};
    band.sizePx = 18.0f * m.s;
    band.lineHeightPx = std::round(band.sizePx * 1.2f);
    band.lines = frame.panelLines;
  }
  // One caption line: the band is exactly as before wrapping existed (its height never depends
  // on a shrunk size, so side-by-side plots stay aligned).
  layout.captionBandH = std::round(captionPreferred +
                                   caption.lineHeightPx * static_cast<float>(std::max<std::size_t>(caption.lines.size(), 1) - 1) +
                                   2.0f * m.pad());
  layout.linesBandH =
      band.lines.empty() ? 0.0f : std::round(band.lineHeightPx * static_cast<float>(band.lines.size()) + 2.0f * m.pad());
  layout.plot = Viewport{0, static_cast<int>(layout.captionBandH), panel.width,
                         std::max(1, panel.height - static_cast<int>(layout.captionBandH) - static_cast<int>(layout.linesBandH))};
  layout.plotRect = PixelRect{{0.0f, layout.captionBandH}, {panelW, layout.captionBandH + static_cast<float>(layout.plot.height)}};
  return layout;
}

/// A grid number, drawn in the text phase next to the axis it labels.
struct GridLabel {
  glm::vec2 at;
  std::string text;
  bool xAxis;
};

/// Phase 2: the grid on the XY plane in three layers (minor lines, major lines, the axes), each
/// drawn over the one before; returns the numbers for the major lines.
std::vector<GridLabel> addGrid(StrokeGeometry& g, const ResolvedCamera& camera, const WorldBounds& bounds,
                               const Viewport& plot, const Metrics& m) {
  std::vector<GridLabel> gridLabels;
  const double minor = niceStep(m.minorGridSpacing() / camera.pixelsPerWorldUnit);
  // 1 -> 5, 2 -> 10, 5 -> 20: major lines stay on "nice" numbers.
  const double mantissa = minor / std::pow(10.0, std::floor(std::log10(minor) + 1e-9));
  const double major = minor * (std::abs(mantissa - 5.0) < 1e-6 ? 4.0 : 5.0);
  glm::vec2 lo, hi;
  if (camera.orthographic) {
    const glm::vec2 halfExtent(0.5f * static_cast<float>(plot.width) / camera.pixelsPerWorldUnit,
                               0.5f * static_cast<float>(plot.height) / camera.pixelsPerWorldUnit);
    lo = glm::vec2(camera.target) - halfExtent;
    hi = glm::vec2(camera.target) + halfExtent;
  } else {
    const float r = std::max(glm::length(bounds.max - bounds.min), 1.0f);
    lo = glm::vec2(camera.target) - glm::vec2(r);
    hi = glm::vec2(camera.target) + glm::vec2(r);
  }
  const auto kFirst = static_cast<long long>(std::floor(lo.x / minor));
  const auto kLast = static_cast<long long>(std::ceil(hi.x / minor));
  const auto jFirst = static_cast<long long>(std::floor(lo.y / minor));
  const auto jLast = static_cast<long long>(std::ceil(hi.y / minor));
  const long long majorEvery = std::llround(major / minor);
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(major) + 1e-9)));
  // Three passes: minor lines (layer 0) first, then major lines (1), then the axes (2) on top.
  // Labels sit at nonzero multiples of `major`, so they never print as zero: their sign is kept.
  for (int layer = 0; layer < 3; ++layer) {
    const auto lineKind = [&](long long k) { return k == 0 ? 2 : (k % majorEvery == 0 ? 1 : 0); };
    const float widths[3] = {m.gridMinorWidth(), m.gridMajorWidth(), m.gridAxisWidth()};
    const glm::vec4 colors[3] = {palette::kGridMinor, palette::kGridMajor, palette::kGridAxis};
    if (kLast - kFirst > 4000 || jLast - jFirst > 4000) break;  // degenerate framing
    for (long long k = kFirst; k <= kLast; ++k) {
      if (lineKind(k) != layer) continue;
      const float x = static_cast<float>(static_cast<double>(k) * minor);
      const auto a = camera.toPixel({x, lo.y, 0.0f}), b = camera.toPixel({x, hi.y, 0.0f});
      if (a && b) g.segment(*a, *b, widths[layer], colors[layer]);
      if (layer == 1 && k != 0)
        if (const auto at = camera.toPixel({x, 0.0f, 0.0f}))
          gridLabels.push_back({*at, text::printFixed(static_cast<double>(k) * minor, decimals), true});
    }
    for (long long j = jFirst; j <= jLast; ++j) {
      if (lineKind(j) != layer) continue;
      const float y = static_cast<float>(static_cast<double>(j) * minor);
      const auto a = camera.toPixel({lo.x, y, 0.0f}), b = camera.toPixel({hi.x, y, 0.0f});
      if (a && b) g.segment(*a, *b, widths[layer], colors[layer]);
      if (layer == 1 && j != 0)
        if (const auto at = camera.toPixel({0.0f, y, 0.0f}))
          gridLabels.push_back({*at, text::printFixed(static_cast<double>(j) * minor, decimals), false});
    }
  }
  return gridLabels;
}

/// Phase 3: node rectangles. Ghosts first (dashed, behind everything), then fills, then outlines.
void addNodeShapes(StrokeGeometry& g, const FrameDesc& frame, const ResolvedCamera& camera, const Metrics& m) {
  const auto corners = [](const DrawNode& n) {
    const float hw = 0.5f * n.shape.width, hh = 0.5f * n.shape.height;
    return std::array<glm::vec3, 4>{glm::vec3(n.world * glm::vec4(-hw, -hh, 0, 1)),
                                    glm::vec3(n.world * glm::vec4(hw, -hh, 0, 1)),
                                    glm::vec3(n.world * glm::vec4(hw, hh, 0, 1)),
                                    glm::vec3(n.world * glm::vec4(-hw, hh, 0, 1))};
  };
  const auto projectAll = [&](const std::array<glm::vec3, 4>& world, std::array<glm::vec2, 4>& out) {
    for (std::size_t i = 0; i < 4; ++i) {
      const auto p = camera.toPixel(world[i]);
      if (!p) return false;
      out[i] = *p;
    }
    return true;
  };
  for (const DrawNode& n : frame.nodes) {
    if (!n.ghost) continue;
    std::array<glm::vec2, 4> px;
    if (projectAll(corners(n), px))
      g.polyline(px, true, m.ghostWidth(), glm::vec4(glm::vec3(palette::nodeColor(n.colorIndex)), palette::kGhostAlpha),
                 m.ghostDash());
  }
  for (const DrawNode& n : frame.nodes) {
    if (n.ghost) continue;
    std::array<glm::vec2, 4> px;
    if (projectAll(corners(n), px))
      g.convexPolygon(px, glm::vec4(glm::vec3(palette::nodeColor(n.colorIndex)), palette::kFillAlpha));
  }
  for (const DrawNode& n : frame.nodes) {
    if (n.ghost) continue;
    std::array<glm::vec2, 4> px;
    if (projectAll(corners(n), px)) g.polyline(px, true, m.outlineWidth(), palette::nodeColor(n.colorIndex));
  }
}

/// A node's basis on screen (panel pixels); ghosts and nodes behind the camera are not visible.
struct NodeScreen {
  bool visible = false;
  glm::vec2 origin{0.0f};
  glm::vec2 dirX{1.0f, 0.0f}, dirY{0.0f, -1.0f};
  std::optional<glm::vec2> tipX, tipY, tipZ;
  float arcRadius = 0.0f;
};

/// Phase 4: the screen-space basis of each node (index i of the result is frame.nodes[i]), and
/// its arc radius: stacked outwards where origins coincide, never past 0.7 of the shorter axis.
std::vector<NodeScreen> projectNodes(const FrameDesc& frame, const ResolvedCamera& camera, const Metrics& m) {
  std::vector<NodeScreen> screen(frame.nodes.size());
  for (std::size_t i = 0; i < frame.nodes.size(); ++i) {
    const DrawNode& n = frame.nodes[i];
    NodeScreen& ns = screen[i];
    if (n.ghost) continue;
    const glm::vec3 o(n.world[3]);
    const auto po = camera.toPixel(o);
    if (!po) continue;
    ns.visible = true;
    ns.origin = *po;
    ns.tipX = camera.toPixel(o + glm::vec3(n.world[0]));
    ns.tipY = camera.toPixel(o + glm::vec3(n.world[1]));
    if (frame.camera.drawZAxis) ns.tipZ = camera.toPixel(o + glm::vec3(n.world[2]));
    if (ns.tipX) ns.dirX = safeNormalize(*ns.tipX - ns.origin, {1.0f, 0.0f});
    if (ns.tipY) ns.dirY = safeNormalize(*ns.tipY - ns.origin, {0.0f, -1.0f});
    const float shortest = std::min(ns.tipX ? glm::length(*ns.tipX - ns.origin) : 0.0f,
                                    ns.tipY ? glm::length(*ns.tipY - ns.origin) : 0.0f);
    int sharing = 0;
    for (std::size_t k = 0; k < i; ++k)
      if (screen[k].visible && glm::length(screen[k].origin - ns.origin) < 2.0f * m.s) ++sharing;
    ns.arcRadius = std::min(m.arcRadius() + m.arcStack() * static_cast<float>(sharing), 0.7f * shortest);
  }
  return screen;
}

/// True when core's x/y angle is not a right angle at the labels' one decimal (|angle - 90| >= 0.05).
bool isSkewed(float angleXYDeg) { return std::abs(angleXYDeg - 90.0f) >= 0.05f; }

/// Phase 5: angle arcs, in the plane of the node's x and y axes, from x towards y, over the angle
/// core reported (the arc ends on the y arrow because that is the angle between them).
void addAngleArcs(StrokeGeometry& g, const FrameDesc& frame, const std::vector<NodeScreen>& screen,
                  const ResolvedCamera& camera, const Metrics& m) {
  for (std::size_t i = 0; i < frame.nodes.size(); ++i) {
    const DrawNode& n = frame.nodes[i];
    const NodeScreen& ns = screen[i];
    if (!ns.visible || !(ns.arcRadius > 2.0f) || !std::isfinite(n.angleXYDeg)) continue;
    const glm::vec3 o(n.world[3]);
    const glm::vec3 x(n.world[0]), y(n.world[1]);
    if (!(glm::length(x) > 0.0f) || !(glm::length(y) > 0.0f)) continue;
    const glm::vec3 e1 = glm::normalize(x);
    const glm::vec3 yPerp = y - glm::dot(y, e1) * e1;
    const glm::vec3 e2 = glm::length(yPerp) > 1e-6f ? glm::normalize(yPerp) : glm::vec3(-e1.y, e1.x, 0.0f);
    const float worldRadius = ns.arcRadius / camera.pixelsPerWorldUnit;
    const float angle = radians(n.angleXYDeg);
    const int steps = std::max(8, static_cast<int>(std::ceil(n.angleXYDeg / 4.0f)));
    std::vector<glm::vec2> rim;
    rim.reserve(static_cast<std::size_t>(steps) + 1);
    for (int k = 0; k <= steps; ++k) {
      const float t = angle * static_cast<float>(k) / static_cast<float>(steps);
      if (const auto p = camera.toPixel(o + worldRadius * (std::cos(t) * e1 + std::sin(t) * e2))) rim.push_back(*p);
    }
    const bool skewed = isSkewed(n.angleXYDeg);
    const glm::vec4 arcColor = skewed ? palette::kArcSkewed : palette::kArcRight;
    g.fan(ns.origin, rim, glm::vec4(glm::vec3(arcColor), skewed ? palette::kArcFillAlphaSkewed : palette::kArcFillAlphaRight));
    g.polyline(rim, false, m.arcWidth(), arcColor);
  }
}

/// Phase 6: basis arrows on top (z, then y, then x), then the origin dots with a background rim.
void addArrowsAndDots(StrokeGeometry& g, const FrameDesc& frame, const std::vector<NodeScreen>& screen, const Metrics& m) {
  for (const NodeScreen& ns : screen) {
    if (!ns.visible) continue;
    if (ns.tipZ) g.arrow(ns.origin, *ns.tipZ, m.arrowShaft(), m.arrowHeadLength(), m.arrowHeadWidth(), palette::kAxisZ);
    if (ns.tipY) g.arrow(ns.origin, *ns.tipY, m.arrowShaft(), m.arrowHeadLength(), m.arrowHeadWidth(), palette::kAxisY);
    if (ns.tipX) g.arrow(ns.origin, *ns.tipX, m.arrowShaft(), m.arrowHeadLength(), m.arrowHeadWidth(), palette::kAxisX);
  }
  for (std::size_t i = 0; i < frame.nodes.size(); ++i) {
    const NodeScreen& ns = screen[i];
    if (!ns.visible) continue;
    g.disc(ns.origin, m.originDot() + 1.5f * m.s, palette::kBackground);
    g.disc(ns.origin, m.originDot(), palette::nodeColor(frame.nodes[i].colorIndex));
  }
}

/// Phase 7: the caption and bottom bands over the plot's edges (they also hide grid lines running
/// past the plot), each with a divider line.
void addBands(StrokeGeometry& g, const PanelLayout& layout, float panelW, float panelH, const Metrics& m) {
  const float captionBandH = layout.captionBandH;
  const glm::vec2 top[4] = {{0, 0}, {panelW, 0}, {panelW, captionBandH}, {0, captionBandH}};
  g.convexPolygon(top, palette::kCaptionBand);
  g.segment({0, captionBandH}, {panelW, captionBandH}, 1.5f * m.s, palette::kDivider);
  if (layout.linesBandH > 0.0f) {
    const float y0 = panelH - layout.linesBandH;
    const glm::vec2 bottom[4] = {{0, y0}, {panelW, y0}, {panelW, panelH}, {0, panelH}};
    g.convexPolygon(bottom, palette::kCaptionBand);
    g.segment({0, y0}, {panelW, y0}, 1.5f * m.s, palette::kDivider);
  }
}

/// Where the text phase draws: an ImGui draw list, offset to the panel's framebuffer position.
struct TextCanvas {
  ImDrawList* dl;
  const OverlayFonts& fonts;
  glm::vec2 panelOrigin;
  const Metrics& m;
  ImVec2 at(glm::vec2 p) const { return ImVec2(panelOrigin.x + p.x, panelOrigin.y + p.y); }
  /// A rounded label background with a border.
  void pill(const PixelRect& r, const glm::vec4& fillColor, const glm::vec4& border) const {
    dl->AddRectFilled(at(r.min), at(r.max), toImColor(fillColor), 6.0f * m.s);
    dl->AddRect(at(r.min), at(r.max), toImColor(border), 6.0f * m.s, 0, 1.5f * m.s);
  }
  glm::vec2 pillPad() const { return {7.0f * m.s, 2.0f * m.s}; }
};

/// Text 1: grid numbers, muted, next to the axes (clamped into the plot when an axis is off screen).
void drawGridNumbers(const TextCanvas& c, const std::vector<GridLabel>& gridLabels, const PixelRect& plotRect) {
  ImFont* f = c.fonts.small;
  const float size = f->FontSize;
  const glm::vec2 inset(6.0f * c.m.s);
  for (const GridLabel& gl : gridLabels) {
    const ImVec2 ts = textSize(f, size, gl.text);
    glm::vec2 p = gl.xAxis ? gl.at + glm::vec2(-0.5f * ts.x, 5.0f * c.m.s) : gl.at + glm::vec2(-ts.x - 7.0f * c.m.s, -0.5f * ts.y);
    p = glm::clamp(p, plotRect.min + inset, plotRect.max - inset - glm::vec2(ts.x, ts.y));
    c.dl->AddText(f, size, c.at(p), toImColor(palette::kTextMuted), gl.text.c_str());
  }
}

/// Text 2: each node's x/y angle value in a pill on the bisector outside its arc (skewed angles in
/// the skewed colours). Nodes sharing an origin and an angle value get one label.
void drawAngleValues(const TextCanvas& c, LabelPlacer& placer, const FrameDesc& frame, const std::vector<NodeScreen>& screen,
                     const std::vector<glm::vec2>& bisectors) {
  const Metrics& m = c.m;
  ImFont* font = c.fonts.label;
  for (std::size_t i = 0; i < frame.nodes.size(); ++i) {
    const DrawNode& n = frame.nodes[i];
    const NodeScreen& ns = screen[i];
    if (!ns.visible || !(ns.arcRadius > 2.0f)) continue;
    // Core's angle is in [0, 180]: printed with its one decimal as it is.
    const std::string value = std::isfinite(n.angleXYDeg)
                                  ? text::phrase(text::TextId::render_angle_value, text::printFixed(n.angleXYDeg, 1))
                                  : std::string(text::tr(text::TextId::render_angle_undefined));
    bool duplicate = false;
    for (std::size_t k = 0; k < i; ++k)
      duplicate = duplicate || (screen[k].visible && screen[k].arcRadius > 2.0f &&
                                glm::length(screen[k].origin - ns.origin) < 2.0f * m.s &&
                                std::abs(frame.nodes[k].angleXYDeg - n.angleXYDeg) < 0.05f);
    if (duplicate) continue;
    const bool skewed = isSkewed(n.angleXYDeg);
    const ImVec2 ts = textSize(font, font->FontSize, value);
    const glm::vec2 size = glm::vec2(ts.x, ts.y) + 2.0f * c.pillPad();
    const glm::vec2 b = bisectors[i];
    // Distance from the origin so the pill's nearest edge clears the arc.
    const float extent = 0.5f * (std::abs(b.x) * size.x + std::abs(b.y) * size.y);
    const glm::vec2 centre = ns.origin + b * (ns.arcRadius + 6.0f * m.s + extent);
    if (const auto r = placer.place(centre, size, b, 12)) {
      c.pill(*r, skewed ? palette::kLabelFillSkewed : palette::kLabelFill, skewed ? palette::kArcSkewed : palette::kArcRight);
      c.dl->AddText(font, font->FontSize, c.at(r->min + c.pillPad()),
                    toImColor(skewed ? palette::kTextSkewed : palette::kText), value.c_str());
    }
  }
}

/// Text 3: node names in pills in the node's colour, opposite the angle label.
void drawNodeNames(const TextCanvas& c, LabelPlacer& placer, const FrameDesc& frame, const std::vector<NodeScreen>& screen,
                   const std::vector<glm::vec2>& bisectors) {
  ImFont* font = c.fonts.label;
  for (std::size_t i = 0; i < frame.nodes.size(); ++i) {
    const DrawNode& n = frame.nodes[i];
    const NodeScreen& ns = screen[i];
    if (!ns.visible || n.name.empty()) continue;
    const ImVec2 ts = textSize(font, font->FontSize, n.name);
    const glm::vec2 size = glm::vec2(ts.x, ts.y) + 2.0f * c.pillPad();
    const glm::vec2 away = -bisectors[i];
    const float extent = 0.5f * (std::abs(away.x) * size.x + std::abs(away.y) * size.y);
    const glm::vec2 centre = ns.origin + away * (10.0f * c.m.s + extent);
    const glm::vec4 color = palette::nodeColor(n.colorIndex);
    if (const auto r = placer.place(centre, size, away, 16)) {
      c.pill(*r, palette::kLabelFill, color);
      c.dl->AddText(font, font->FontSize, c.at(r->min + c.pillPad()),
                    toImColor(glm::vec4(glm::vec3(color) * palette::kNameTextShade, 1.0f)), n.name.c_str());
    }
  }
}

/// Text 4: one "x", "y", "z" letter past each arrow tip (arrows ending at the same pixel share one).
void drawAxisLetters(const TextCanvas& c, LabelPlacer& placer, const std::vector<NodeScreen>& screen) {
  const Metrics& m = c.m;
  ImFont* font = c.fonts.label;
  std::vector<std::pair<glm::vec2, const char*>> lettered;  // one letter per arrow tip
  for (const NodeScreen& ns : screen) {
    if (!ns.visible) continue;
    const struct {
      const std::optional<glm::vec2>& tip;
      const char* letter;
      glm::vec4 color;
    } axes[3] = {{ns.tipX, text::tr(text::TextId::render_axis_x), palette::kAxisX},
                 {ns.tipY, text::tr(text::TextId::render_axis_y), palette::kAxisY},
                 {ns.tipZ, text::tr(text::TextId::render_axis_z), palette::kAxisZ}};
    for (const auto& axis : axes) {
      if (!axis.tip) continue;
      const bool seen = std::any_of(lettered.begin(), lettered.end(), [&](const auto& e) {
        return e.second == axis.letter && glm::length(e.first - *axis.tip) < 3.0f * m.s;
      });
      if (seen) continue;
      lettered.emplace_back(*axis.tip, axis.letter);
      const glm::vec2 dir = safeNormalize(*axis.tip - ns.origin, {1.0f, 0.0f});
      const ImVec2 ts = textSize(font, font->FontSize, axis.letter);
      const glm::vec2 size(ts.x + 4.0f * m.s, ts.y);
      const float extent = 0.5f * (std::abs(dir.x) * size.x + std::abs(dir.y) * size.y);
      if (const auto r = placer.place(*axis.tip + dir * (4.0f * m.s + extent), size, dir, 2))
        c.dl->AddText(font, font->FontSize, c.at(r->min + glm::vec2(2.0f * m.s, 0.0f)), toImColor(axis.color), axis.letter);
    }
  }
}

/// Text 5: the caption, centred in its band as a block of lines, and the bottom (matrices,
/// formulas) lines.
void drawCaptionAndLines(const TextCanvas& c, const PanelLayout& layout, float panelH) {
  const Metrics& m = c.m;
  const FittedText& caption = layout.fitted.caption;
  const FittedText& band = layout.fitted.band;
  const float size = caption.sizePx;
  const float blockH = textSize(c.fonts.caption, size, "Ag").y +
                       caption.lineHeightPx * static_cast<float>(std::max<std::size_t>(caption.lines.size(), 1) - 1);
  const float y0 = 0.5f * (layout.captionBandH - blockH);
  for (std::size_t k = 0; k < caption.lines.size(); ++k)
    c.dl->AddText(c.fonts.caption, size, c.at({1.4f * m.pad(), y0 + caption.lineHeightPx * static_cast<float>(k)}),
                  toImColor(palette::kText), caption.lines[k].c_str());
  for (std::size_t k = 0; k < band.lines.size(); ++k) {
    const float y = panelH - layout.linesBandH + m.pad() + band.lineHeightPx * static_cast<float>(k);
    c.dl->AddText(c.fonts.mono, band.sizePx, c.at({2.0f * m.pad(), y}), toImColor(palette::kText), band.lines[k].c_str());
  }
}

}  // namespace

void Renderer::drawFrame(const FrameDesc& frame, Viewport panel, FramebufferSize framebuffer, const TextOverlay& text,
                         const std::optional<WorldBounds>& framingBounds) {
  if (panel.width <= 0 || panel.height <= 0 || framebuffer.height <= 0) return;
  const Metrics m{static_cast<float>(framebuffer.height) / kReferenceHeight};
  const bool withText = text.fonts != nullptr && text.drawList != nullptr;
  const float panelW = static_cast<float>(panel.width), panelH = static_cast<float>(panel.height);

  PanelLayout layout = layoutPanel(frame, panel, m, withText ? text.fonts : nullptr);
  const WorldBounds bounds = framingBounds ? *framingBounds : frameBounds(frame);
  const ResolvedCamera camera = resolveCamera(frame.camera, bounds, layout.plot, m.labelMargin());

  // Geometry, back to front. The background is a scissored clear in upload(): far cheaper than a
  // blended quad.
  geometry_.clear();
  const std::vector<GridLabel> gridLabels = addGrid(geometry_, camera, bounds, layout.plot, m);
  addNodeShapes(geometry_, frame, camera, m);
  const std::vector<NodeScreen> screen = projectNodes(frame, camera, m);
  addAngleArcs(geometry_, frame, screen, camera, m);
  addArrowsAndDots(geometry_, frame, screen, m);
  addBands(geometry_, layout, panelW, panelH, m);
  upload(panel, framebuffer);
  if (!withText) return;

  // Text, in framebuffer pixels (panel origin added). Angle values are placed first (they are the
  // point of the lesson), then names, then axis letters, each avoiding the labels before it.
  const TextCanvas canvas{text.drawList, *text.fonts, glm::vec2(static_cast<float>(panel.x), static_cast<float>(panel.y)), m};
  text.drawList->PushClipRect(canvas.at({0.0f, 0.0f}), canvas.at({panelW, panelH}), true);
  drawGridNumbers(canvas, gridLabels, layout.plotRect);
  LabelPlacer placer(PixelRect{layout.plotRect.min + glm::vec2(4.0f * m.s), layout.plotRect.max - glm::vec2(4.0f * m.s)});
  std::vector<glm::vec2> bisectors(frame.nodes.size(), glm::vec2(0.0f, -1.0f));
  for (std::size_t i = 0; i < frame.nodes.size(); ++i) {
    const NodeScreen& ns = screen[i];
    if (!ns.visible) continue;
    bisectors[i] = safeNormalize(ns.dirX + ns.dirY, glm::vec2(-ns.dirX.y, ns.dirX.x));
    placer.block({ns.origin - glm::vec2(m.originDot()), ns.origin + glm::vec2(m.originDot())});
  }
  drawAngleValues(canvas, placer, frame, screen, bisectors);
  drawNodeNames(canvas, placer, frame, screen, bisectors);
  drawAxisLetters(canvas, placer, screen);
  drawCaptionAndLines(canvas, layout, panelH);
  text.drawList->PopClipRect();
  textReports_.push_back(std::move(layout.fitted));
}

void Renderer::drawPanels(std::span<const FrameDesc> panels, FramebufferSize framebuffer, const TextOverlay& text) {
  textReports_.clear();
  if (panels.empty() || framebuffer.width <= 0 || framebuffer.height <= 0) return;
  const int count = static_cast<int>(panels.size());
  const PanelGrid grid = panelGrid(count);
  // Shared framing per camera kind, so compared panels use one scale.
  WorldBounds shared[2];
  for (const FrameDesc& f : panels)
    if (f.camera.autoFrame) shared[static_cast<int>(f.camera.kind)].add(frameBounds(f));
  const Viewport area{0, 0, framebuffer.width, framebuffer.height};
  for (int i = 0; i < count; ++i) {
    const FrameDesc& f = panels[static_cast<std::size_t>(i)];
    std::optional<WorldBounds> framing;
    if (f.camera.autoFrame && count > 1) framing = shared[static_cast<int>(f.camera.kind)];
    drawFrame(f, panelViewport(grid, i, area), framebuffer, text, framing);
    if (text.drawList != nullptr) drawPanelDividers(text.drawList, grid, i, area, framebuffer, kFrameDividerPx);
  }
}

PanelGrid panelGrid(int count) {
  if (count <= 0) return {0, 0};
  int rows = 1;
  while ((count + rows - 1) / rows > kPanelsInOneRow * rows) ++rows;
  return {rows, (count + rows - 1) / rows};
}

Viewport panelViewport(PanelGrid grid, int i, Viewport area) {
  const int row = i / grid.columns, column = i % grid.columns;
  const int x0 = area.x + area.width * column / grid.columns, x1 = area.x + area.width * (column + 1) / grid.columns;
  const int y0 = area.y + area.height * row / grid.rows, y1 = area.y + area.height * (row + 1) / grid.rows;
  return {x0, y0, x1 - x0, y1 - y0};
}

void drawPanelDividers(ImDrawList* drawList, PanelGrid grid, int i, Viewport area, FramebufferSize framebuffer, float widthPx) {
  const Viewport v = panelViewport(grid, i, area);
  const float width = widthPx * static_cast<float>(framebuffer.height) / kReferenceHeight;
  const ImU32 colour = toImColor(palette::kDivider);
  if (v.x > area.x) {
    const float x = static_cast<float>(v.x);
    drawList->AddLine(ImVec2(x, static_cast<float>(v.y)), ImVec2(x, static_cast<float>(v.y + v.height)), colour, width);
  }
  if (v.y > area.y) {
    const float y = static_cast<float>(v.y);
    drawList->AddLine(ImVec2(static_cast<float>(v.x), y), ImVec2(static_cast<float>(v.x + v.width), y), colour, width);
  }
}

}  // namespace skewlab::render
