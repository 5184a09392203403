#pragma once
// offscreen_target: a 4x multisampled framebuffer object, its single-sample resolve target and
// the read-back into an RgbaImage (rows flipped to top-down).
// It does: plain OpenGL 3.3 FBO work through the shared GL table, and size validation against
// the context's limits. It does NOT: create the GL context (headless/ does that with OSMesa, the
// GUI with GLFW) or encode images.
#include "render/gl_loader.hpp"
#include "render/image.hpp"

#include <memory>
#include <string>

namespace skewlab::render {

/// The largest framebuffer this context accepts (min of renderbuffer and viewport limits).
struct FramebufferLimits {
  int maxWidth = 0;
  int maxHeight = 0;
  int maxSamples = 0;
};
FramebufferLimits queryFramebufferLimits(const GlFunctions& gl);

/// One line if width x height is unusable on this context, else empty.
std::string validateFramebufferSize(const GlFunctions& gl, int width, int height);

class OffscreenTarget;
struct OffscreenTargetResult {
  std::unique_ptr<OffscreenTarget> target;
  std::string error;  // one line; empty on success
};

class OffscreenTarget {
 public:
  /// samples is clamped to the context's GL_MAX_SAMPLES (1 = no multisampling).
  static OffscreenTargetResult create(const GlFunctions& gl, int width, int height, int samples = 4);
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

  /// Binds the multisampled framebuffer for drawing.
  void bind() const;
  /// Resolves the samples and reads the pixels back, top row first. Waits for the GPU.
  void readInto(RgbaImage& image) const;
  RgbaImage read() const;

 private:
  explicit OffscreenTarget(const GlFunctions& gl) : gl_(gl) {}
  GlFunctions gl_;  // a copy: the target may outlive whoever loaded it
  int width_ = 0, height_ = 0, samples_ = 0;
  unsigned msaaFbo_ = 0, msaaColor_ = 0, resolveFbo_ = 0, resolveColor_ = 0;
};

}  // namespace skewlab::render
