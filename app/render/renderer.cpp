// renderer: builds each panel's geometry on the CPU (stroke_geometry), draws it with the fill and
// lines programs (shaders/fill.*, shaders/lines.*), and queues the text into an ImGui draw list.
// It does NOT compute angles or matrices: those arrive in the FrameDesc, computed by core.
#include "render/renderer.hpp"

#include "render/embedded_shaders.hpp"
#include "render/palette.hpp"

#include <skewlab/conventions.hpp>

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <vector>

namespace skewlab::render {

namespace {

constexpr float kReferenceHeight = 720.0f;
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
  const std::string_view vertSource = embeddedShader(vertName), fragSource = embeddedShader(fragName);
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

void Renderer::drawFrame(const FrameDesc& frame, Viewport panel, FramebufferSize framebuffer, const TextOverlay& text,
                         const std::optional<WorldBounds>& framingBounds) {
  if (panel.width <= 0 || panel.height <= 0 || framebuffer.height <= 0) return;
  const Metrics m{static_cast<float>(framebuffer.height) / kReferenceHeight};
  const OverlayFonts* fonts = text.fonts;
  ImDrawList* dl = text.drawList;
  const bool withText = fonts != nullptr && dl != nullptr;
  const float panelW = static_cast<float>(panel.width), panelH = static_cast<float>(panel.height);
  const glm::vec2 panelOrigin(static_cast<float>(panel.x), static_cast<float>(panel.y));

  // ---- Layout: caption band on top, matrices band at the bottom, the plot in between. Text
  // too wide for the panel is fitted by text_layout's rules, never below the minimum sizes.
  PanelTextReport fitted;
  FittedText& caption = fitted.caption;
  FittedText& band = fitted.band;
  const float captionPreferred = withText ? fonts->caption->FontSize : 28.0f * m.s;
  if (withText) {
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
  const float captionBandH = std::round(captionPreferred +
                                        caption.lineHeightPx * static_cast<float>(std::max<std::size_t>(caption.lines.size(), 1) - 1) +
                                        2.0f * m.pad());
  const float monoLineH = band.lineHeightPx;
  const float linesBandH =
      band.lines.empty() ? 0.0f : std::round(monoLineH * static_cast<float>(band.lines.size()) + 2.0f * m.pad());
  const Viewport plot{0, static_cast<int>(captionBandH), panel.width,
                      std::max(1, panel.height - static_cast<int>(captionBandH) - static_cast<int>(linesBandH))};
  const PixelRect plotRect{{0.0f, captionBandH}, {panelW, captionBandH + static_cast<float>(plot.height)}};

  const WorldBounds bounds = framingBounds ? *framingBounds : frameBounds(frame);
  const ResolvedCamera camera = resolveCamera(frame.camera, bounds, plot, m.labelMargin());

  geometry_.clear();
  StrokeGeometry& g = geometry_;
  // The background is a scissored clear in upload(): far cheaper than a blended quad.

  // ---- Grid on the XY plane.
  struct GridLabel {
    glm::vec2 at;
    std::string text;
    bool xAxis;
  };
  std::vector<GridLabel> gridLabels;
  {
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
    // Two passes: minor lines first so major lines and axes draw on top.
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
        if (layer == 1 && k != 0) {
          char buf[32];
          std::snprintf(buf, sizeof buf, "%.*f", decimals, static_cast<double>(k) * minor);
          if (const auto at = camera.toPixel({x, 0.0f, 0.0f})) gridLabels.push_back({*at, buf, true});
        }
      }
      for (long long j = jFirst; j <= jLast; ++j) {
        if (lineKind(j) != layer) continue;
        const float y = static_cast<float>(static_cast<double>(j) * minor);
        const auto a = camera.toPixel({lo.x, y, 0.0f}), b = camera.toPixel({hi.x, y, 0.0f});
        if (a && b) g.segment(*a, *b, widths[layer], colors[layer]);
        if (layer == 1 && j != 0) {
          char buf[32];
          std::snprintf(buf, sizeof buf, "%.*f", decimals, static_cast<double>(j) * minor);
          if (const auto at = camera.toPixel({0.0f, y, 0.0f})) gridLabels.push_back({*at, buf, false});
        }
      }
    }
  }

  // ---- Nodes.
  struct NodeScreen {
    bool visible = false;
    glm::vec2 origin{0.0f};
    glm::vec2 dirX{1.0f, 0.0f}, dirY{0.0f, -1.0f};
    std::optional<glm::vec2> tipX, tipY, tipZ;
    float arcRadius = 0.0f;
  };
  std::vector<NodeScreen> screen(frame.nodes.size());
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

  // Ghosts first (behind everything), then fills, then outlines.
  for (const DrawNode& n : frame.nodes) {
    if (!n.ghost) continue;
    std::array<glm::vec2, 4> px;
    if (projectAll(corners(n), px))
      g.polyline(px, true, m.ghostWidth(), glm::vec4(glm::vec3(palette::nodeColor(n.colorIndex)), 0.75f), m.ghostDash());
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

  // Screen-space basis of each node, and arc radii (stacked where origins coincide).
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

  // Angle arcs: in the plane of the node's x and y axes, from x towards y, over the angle core
  // reported (the arc ends on the y arrow because that is the angle between them).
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
    const bool skewed = std::abs(n.angleXYDeg - 90.0f) >= 0.05f;
    const glm::vec4 arcColor = skewed ? palette::kArcSkewed : palette::kArcRight;
    g.fan(ns.origin, rim, glm::vec4(glm::vec3(arcColor), skewed ? 0.22f : 0.07f));
    g.polyline(rim, false, m.arcWidth(), arcColor);
  }

  // Basis arrows on top, then the origin dots.
  for (std::size_t i = 0; i < frame.nodes.size(); ++i) {
    const NodeScreen& ns = screen[i];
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

  // Bands over the plot's edges (they also hide grid lines running past the plot).
  {
    const glm::vec2 top[4] = {{0, 0}, {panelW, 0}, {panelW, captionBandH}, {0, captionBandH}};
    g.convexPolygon(top, palette::kCaptionBand);
    g.segment({0, captionBandH}, {panelW, captionBandH}, 1.5f * m.s, palette::kDivider);
    if (linesBandH > 0.0f) {
      const float y0 = panelH - linesBandH;
      const glm::vec2 bottom[4] = {{0, y0}, {panelW, y0}, {panelW, panelH}, {0, panelH}};
      g.convexPolygon(bottom, palette::kCaptionBand);
      g.segment({0, y0}, {panelW, y0}, 1.5f * m.s, palette::kDivider);
    }
  }

  upload(panel, framebuffer);
  if (!withText) return;

  // ---- Text. Everything below is in framebuffer pixels (panel origin added).
  dl->PushClipRect(ImVec2(panelOrigin.x, panelOrigin.y), ImVec2(panelOrigin.x + panelW, panelOrigin.y + panelH), true);
  const auto at = [&](glm::vec2 p) { return ImVec2(panelOrigin.x + p.x, panelOrigin.y + p.y); };

  // Grid numbers, muted, next to the axes (clamped into the plot when an axis is off screen).
  {
    ImFont* f = fonts->small;
    const float size = f->FontSize;
    const glm::vec2 inset(6.0f * m.s);
    for (const GridLabel& gl : gridLabels) {
      const ImVec2 ts = textSize(f, size, gl.text);
      glm::vec2 p = gl.xAxis ? gl.at + glm::vec2(-0.5f * ts.x, 5.0f * m.s) : gl.at + glm::vec2(-ts.x - 7.0f * m.s, -0.5f * ts.y);
      p = glm::clamp(p, plotRect.min + inset, plotRect.max - inset - glm::vec2(ts.x, ts.y));
      dl->AddText(f, size, at(p), toImColor(palette::kTextMuted), gl.text.c_str());
    }
  }

  LabelPlacer placer(PixelRect{plotRect.min + glm::vec2(4.0f * m.s), plotRect.max - glm::vec2(4.0f * m.s)});
  const auto pill = [&](const PixelRect& r, const glm::vec4& fillColor, const glm::vec4& border) {
    dl->AddRectFilled(at(r.min), at(r.max), toImColor(fillColor), 6.0f * m.s);
    dl->AddRect(at(r.min), at(r.max), toImColor(border), 6.0f * m.s, 0, 1.5f * m.s);
  };
  const glm::vec2 pillPad(7.0f * m.s, 2.0f * m.s);

  // Angle values first (they are the point of the lesson), then names, then axis letters.
  std::vector<glm::vec2> bisectors(frame.nodes.size(), glm::vec2(0.0f, -1.0f));
  for (std::size_t i = 0; i < frame.nodes.size(); ++i) {
    const NodeScreen& ns = screen[i];
    if (!ns.visible) continue;
    bisectors[i] = safeNormalize(ns.dirX + ns.dirY, glm::vec2(-ns.dirX.y, ns.dirX.x));
    placer.block({ns.origin - glm::vec2(m.originDot()), ns.origin + glm::vec2(m.originDot())});
  }
  for (std::size_t i = 0; i < frame.nodes.size(); ++i) {
    const DrawNode& n = frame.nodes[i];
    const NodeScreen& ns = screen[i];
    if (!ns.visible || !(ns.arcRadius > 2.0f)) continue;
    char buf[32];
    if (std::isfinite(n.angleXYDeg))
      std::snprintf(buf, sizeof buf, "%.1f\xC2\xB0", static_cast<double>(n.angleXYDeg));
    else
      std::snprintf(buf, sizeof buf, "undefined");
    // Nodes sharing an origin and an angle value (e.g. two unrotated roots) get one label.
    bool duplicate = false;
    for (std::size_t k = 0; k < i; ++k)
      duplicate = duplicate || (screen[k].visible && screen[k].arcRadius > 2.0f &&
                                glm::length(screen[k].origin - ns.origin) < 2.0f * m.s &&
                                std::abs(frame.nodes[k].angleXYDeg - n.angleXYDeg) < 0.05f);
    if (duplicate) continue;
    const bool skewed = std::abs(n.angleXYDeg - 90.0f) >= 0.05f;
    const ImVec2 ts = textSize(fonts->label, fonts->label->FontSize, buf);
    const glm::vec2 size = glm::vec2(ts.x, ts.y) + 2.0f * pillPad;
    const glm::vec2 b = bisectors[i];
    // Distance from the origin so the pill's nearest edge clears the arc.
    const float extent = 0.5f * (std::abs(b.x) * size.x + std::abs(b.y) * size.y);
    const glm::vec2 centre = ns.origin + b * (ns.arcRadius + 6.0f * m.s + extent);
    if (const auto r = placer.place(centre, size, b, 12)) {
      pill(*r, skewed ? glm::vec4(1.0f, 0.93f, 0.90f, 0.95f) : glm::vec4(1.0f, 1.0f, 1.0f, 0.92f),
           skewed ? palette::kArcSkewed : palette::kArcRight);
      dl->AddText(fonts->label, fonts->label->FontSize, at(r->min + pillPad),
                  toImColor(skewed ? glm::vec4(0.62f, 0.10f, 0.06f, 1.0f) : palette::kText), buf);
    }
  }
  for (std::size_t i = 0; i < frame.nodes.size(); ++i) {
    const DrawNode& n = frame.nodes[i];
    const NodeScreen& ns = screen[i];
    if (!ns.visible || n.name.empty()) continue;
    const ImVec2 ts = textSize(fonts->label, fonts->label->FontSize, n.name);
    const glm::vec2 size = glm::vec2(ts.x, ts.y) + 2.0f * pillPad;
    const glm::vec2 away = -bisectors[i];
    const float extent = 0.5f * (std::abs(away.x) * size.x + std::abs(away.y) * size.y);
    const glm::vec2 centre = ns.origin + away * (10.0f * m.s + extent);
    const glm::vec4 color = palette::nodeColor(n.colorIndex);
    if (const auto r = placer.place(centre, size, away, 16)) {
      pill(*r, glm::vec4(1.0f, 1.0f, 1.0f, 0.92f), color);
      dl->AddText(fonts->label, fonts->label->FontSize, at(r->min + pillPad), toImColor(glm::vec4(glm::vec3(color) * 0.8f, 1.0f)),
                  n.name.c_str());
    }
  }
  std::vector<std::pair<glm::vec2, const char*>> lettered;  // one letter per arrow tip
  for (std::size_t i = 0; i < frame.nodes.size(); ++i) {
    const NodeScreen& ns = screen[i];
    if (!ns.visible) continue;
    const struct {
      const std::optional<glm::vec2>& tip;
      const char* letter;
      glm::vec4 color;
    } axes[3] = {{ns.tipX, "x", palette::kAxisX}, {ns.tipY, "y", palette::kAxisY}, {ns.tipZ, "z", palette::kAxisZ}};
    for (const auto& axis : axes) {
      if (!axis.tip) continue;
      const bool seen = std::any_of(lettered.begin(), lettered.end(), [&](const auto& e) {
        return e.second == axis.letter && glm::length(e.first - *axis.tip) < 3.0f * m.s;
      });
      if (seen) continue;
      lettered.emplace_back(*axis.tip, axis.letter);
      const glm::vec2 dir = safeNormalize(*axis.tip - ns.origin, {1.0f, 0.0f});
      const ImVec2 ts = textSize(fonts->label, fonts->label->FontSize, axis.letter);
      const glm::vec2 size(ts.x + 4.0f * m.s, ts.y);
      const float extent = 0.5f * (std::abs(dir.x) * size.x + std::abs(dir.y) * size.y);
      if (const auto r = placer.place(*axis.tip + dir * (4.0f * m.s + extent), size, dir, 2))
        dl->AddText(fonts->label, fonts->label->FontSize, at(r->min + glm::vec2(2.0f * m.s, 0.0f)), toImColor(axis.color),
                    axis.letter);
    }
  }

  // Caption, centred in its band as a block of lines.
  {
    const float size = caption.sizePx;
    const float blockH = textSize(fonts->caption, size, "Ag").y +
                         caption.lineHeightPx * static_cast<float>(std::max<std::size_t>(caption.lines.size(), 1) - 1);
    const float y0 = 0.5f * (captionBandH - blockH);
    for (std::size_t k = 0; k < caption.lines.size(); ++k)
      dl->AddText(fonts->caption, size, at({1.4f * m.pad(), y0 + caption.lineHeightPx * static_cast<float>(k)}),
                  toImColor(palette::kText), caption.lines[k].c_str());
  }
  // Matrices / formulas band.
  for (std::size_t k = 0; k < band.lines.size(); ++k) {
    const float y = panelH - linesBandH + m.pad() + monoLineH * static_cast<float>(k);
    dl->AddText(fonts->mono, band.sizePx, at({2.0f * m.pad(), y}), toImColor(palette::kText), band.lines[k].c_str());
  }
  dl->PopClipRect();
  textReports_.push_back(std::move(fitted));
}

void Renderer::drawPanels(std::span<const FrameDesc> panels, FramebufferSize framebuffer, const TextOverlay& text) {
  textReports_.clear();
  if (panels.empty() || framebuffer.width <= 0 || framebuffer.height <= 0) return;
  const int count = static_cast<int>(panels.size());
  // Shared framing per camera kind, so compared panels use one scale.
  WorldBounds shared[2];
  for (const FrameDesc& f : panels)
    if (f.camera.autoFrame) shared[static_cast<int>(f.camera.kind)].add(frameBounds(f));
  const float s = static_cast<float>(framebuffer.height) / kReferenceHeight;
  for (int i = 0; i < count; ++i) {
    const int x0 = framebuffer.width * i / count, x1 = framebuffer.width * (i + 1) / count;
    const FrameDesc& f = panels[static_cast<std::size_t>(i)];
    std::optional<WorldBounds> framing;
    if (f.camera.autoFrame && count > 1) framing = shared[static_cast<int>(f.camera.kind)];
    drawFrame(f, Viewport{x0, 0, x1 - x0, framebuffer.height}, framebuffer, text, framing);
    if (i > 0 && text.drawList != nullptr) {
      const float x = static_cast<float>(x0);
      text.drawList->AddLine(ImVec2(x, 0.0f), ImVec2(x, static_cast<float>(framebuffer.height)),
                             toImColor(palette::kDivider), 3.0f * s);
    }
  }
}

}  // namespace skewlab::render
