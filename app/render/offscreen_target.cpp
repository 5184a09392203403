// offscreen_target: multisampled FBO -> blit resolve -> glReadPixels -> top-down RgbaImage.
#include "render/offscreen_target.hpp"

#include <algorithm>
#include <cstring>

namespace skewlab::render {

FramebufferLimits queryFramebufferLimits(const GlFunctions& gl) {
  gl::GLint renderbuffer = 0, samples = 0;
  gl::GLint viewport[2] = {0, 0};
  gl.GetIntegerv(gl::MAX_RENDERBUFFER_SIZE, &renderbuffer);
  gl.GetIntegerv(gl::MAX_VIEWPORT_DIMS, viewport);
  gl.GetIntegerv(gl::MAX_SAMPLES, &samples);
  return {std::min(renderbuffer, viewport[0]), std::min(renderbuffer, viewport[1]), samples};
}

std::string validateFramebufferSize(const GlFunctions& gl, int width, int height) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width <= 0 || height <= 0) return "bad image size " + size + ": width and height must be positive";
  const FramebufferLimits limits = queryFramebufferLimits(gl);
  if (width > limits.maxWidth || height > limits.maxHeight)
    return "bad image size " + size + ": this OpenGL context allows at most " + std::to_string(limits.maxWidth) + "x" +
           std::to_string(limits.maxHeight);
  return {};
}

OffscreenTargetResult OffscreenTarget::create(const GlFunctions& gl, int width, int height, int samples) {
  if (std::string error = validateFramebufferSize(gl, width, height); !error.empty()) return {nullptr, error};
  std::unique_ptr<OffscreenTarget> t(new OffscreenTarget(gl));
  t->width_ = width;
  t->height_ = height;
  t->samples_ = std::clamp(samples, 1, std::max(1, queryFramebufferLimits(gl).maxSamples));

  gl.GenRenderbuffers(1, &t->msaaColor_);
  gl.BindRenderbuffer(gl::RENDERBUFFER, t->msaaColor_);
  if (t->samples_ > 1)
    gl.RenderbufferStorageMultisample(gl::RENDERBUFFER, t->samples_, gl::RGBA8, width, height);
  else
    gl.RenderbufferStorage(gl::RENDERBUFFER, gl::RGBA8, width, height);
  gl.GenFramebuffers(1, &t->msaaFbo_);
  gl.BindFramebuffer(gl::FRAMEBUFFER, t->msaaFbo_);
  gl.FramebufferRenderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, t->msaaColor_);
  const bool msaaOk = gl.CheckFramebufferStatus(gl::FRAMEBUFFER) == gl::FRAMEBUFFER_COMPLETE;

  gl.GenRenderbuffers(1, &t->resolveColor_);
  gl.BindRenderbuffer(gl::RENDERBUFFER, t->resolveColor_);
  gl.RenderbufferStorage(gl::RENDERBUFFER, gl::RGBA8, width, height);
  gl.GenFramebuffers(1, &t->resolveFbo_);
  gl.BindFramebuffer(gl::FRAMEBUFFER, t->resolveFbo_);
  gl.FramebufferRenderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, t->resolveColor_);
  const bool resolveOk = gl.CheckFramebufferStatus(gl::FRAMEBUFFER) == gl::FRAMEBUFFER_COMPLETE;
  gl.BindRenderbuffer(gl::RENDERBUFFER, 0);
  gl.BindFramebuffer(gl::FRAMEBUFFER, 0);
  if (!msaaOk || !resolveOk || gl.GetError() != gl::NO_ERROR)
    return {nullptr, "could not create a " + std::to_string(width) + "x" + std::to_string(height) +
                         " offscreen framebuffer (out of memory?)"};
  return {std::move(t), {}};
}

OffscreenTarget::~OffscreenTarget() {
  if (msaaFbo_) gl_.DeleteFramebuffers(1, &msaaFbo_);
  if (resolveFbo_) gl_.DeleteFramebuffers(1, &resolveFbo_);
  if (msaaColor_) gl_.DeleteRenderbuffers(1, &msaaColor_);
  if (resolveColor_) gl_.DeleteRenderbuffers(1, &resolveColor_);
}

void OffscreenTarget::bind() const {
  gl_.BindFramebuffer(gl::FRAMEBUFFER, msaaFbo_);
  gl_.Viewport(0, 0, width_, height_);
}

void OffscreenTarget::resolve() const {
  gl_.BindFramebuffer(gl::READ_FRAMEBUFFER, msaaFbo_);
  gl_.BindFramebuffer(gl::DRAW_FRAMEBUFFER, resolveFbo_);
  gl_.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, gl::COLOR_BUFFER_BIT, gl::NEAREST);
  gl_.BindFramebuffer(gl::READ_FRAMEBUFFER, resolveFbo_);
}

void OffscreenTarget::copyTo(unsigned framebuffer, int x, int y) const {
  gl_.Disable(gl::SCISSOR_TEST);  // blits are scissored
  gl_.BindFramebuffer(gl::DRAW_FRAMEBUFFER, framebuffer);
  if (framebuffer != directCopyDestination_) {
    directCopy_ = kFirstDirectCopy;
    directCopyDestination_ = framebuffer;
  }
  if (directCopy_ != DirectCopy::unsupported) {
    // One blit: resolve straight into the destination. GL 3.3 allows that only between matching
    // formats, which a window's default framebuffer (often RGB8 or BGRA8) need not have: the
    // first attempt tells, and a refusal (INVALID_OPERATION, nothing drawn) is not repeated.
    while (gl_.GetError() != gl::NO_ERROR) {}  // start from a clean error state
    gl_.BindFramebuffer(gl::READ_FRAMEBUFFER, msaaFbo_);
    gl_.BlitFramebuffer(0, 0, width_, height_, x, y, x + width_, y + height_, gl::COLOR_BUFFER_BIT, gl::NEAREST);
    directCopy_ = gl_.GetError() == gl::NO_ERROR ? DirectCopy::supported : DirectCopy::unsupported;
  }
  if (directCopy_ == DirectCopy::unsupported) {
    resolve();  // into our own RGBA8 buffer, then a plain copy, which any format pair allows
    gl_.BindFramebuffer(gl::DRAW_FRAMEBUFFER, framebuffer);
    gl_.BlitFramebuffer(0, 0, width_, height_, x, y, x + width_, y + height_, gl::COLOR_BUFFER_BIT, gl::NEAREST);
  }
  gl_.BindFramebuffer(gl::FRAMEBUFFER, framebuffer);
}

void OffscreenTarget::readInto(RgbaImage& image) const {
  resolve();
  const std::size_t stride = static_cast<std::size_t>(width_) * 4;
  image.width = width_;
  image.height = height_;
  image.pixels.resize(stride * static_cast<std::size_t>(height_));
  gl_.PixelStorei(gl::PACK_ALIGNMENT, 1);
  gl_.ReadPixels(0, 0, width_, height_, gl::RGBA, gl::UNSIGNED_BYTE, image.pixels.data());
  // GL rows come bottom-up; PNG rows go top-down.
  std::vector<std::uint8_t> row(stride);
  for (int top = 0, bottom = height_ - 1; top < bottom; ++top, --bottom) {
    std::uint8_t* a = image.pixels.data() + stride * static_cast<std::size_t>(top);
    std::uint8_t* b = image.pixels.data() + stride * static_cast<std::size_t>(bottom);
    std::memcpy(row.data(), a, stride);
    std::memcpy(a, b, stride);
    std::memcpy(b, row.data(), stride);
  }
  gl_.BindFramebuffer(gl::FRAMEBUFFER, msaaFbo_);
}

RgbaImage OffscreenTarget::read() const {
  RgbaImage image;
  readInto(image);
  return image;
}

}  // namespace skewlab::render
