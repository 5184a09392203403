#pragma once
// offscreen_target: a 4x multisampled framebuffer object (or a plain one with samples = 1), its
// single-sample resolve target, the read-back into an RgbaImage (rows flipped to top-down) and a
// copy of the resolved image into another framebuffer (the GUI's multisampled scene view).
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
  /// samples is clamped to the context's GL_MAX_SAMPLES (1 = no multisampling: a plain
  /// renderbuffer, since some drivers round a 1-sample request up to their smallest MSAA mode).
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
  /// Resolves the samples and copies the whole image to (x, y) (GL window coordinates, origin
  /// bottom-left) of `framebuffer`, which is left bound, with the viewport unchanged.
  void copyTo(unsigned framebuffer, int x, int y) const;

 private:
  explicit OffscreenTarget(const GlFunctions& gl) : gl_(gl) {}
  void resolve() const;  // msaaFbo_ -> resolveFbo_; leaves resolveFbo_ bound for reading
  GlFunctions gl_;  // a copy: the target may outlive whoever loaded it
  int width_ = 0, height_ = 0, samples_ = 0;
  unsigned msaaFbo_ = 0, msaaColor_ = 0, resolveFbo_ = 0, resolveColor_ = 0;
  enum class DirectCopy { untried, supported, unsupported };
  // WebGL2 (OpenGL ES 3.0) refuses every multisampled blit into another rectangle or format, so the
  // browser build starts at resolve-then-copy, without a refused attempt on the page's console.
#ifdef __EMSCRIPTEN__
  static constexpr DirectCopy kFirstDirectCopy = DirectCopy::unsupported;
#else
  static constexpr DirectCopy kFirstDirectCopy = DirectCopy::untried;
#endif
  mutable DirectCopy directCopy_ = kFirstDirectCopy;  // copyTo: can one blit resolve into the destination?
  mutable unsigned directCopyDestination_ = 0;          // ... the framebuffer directCopy_ was tried on
};

}  // namespace skewlab::render
