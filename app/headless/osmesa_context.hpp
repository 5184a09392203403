#pragma once
// osmesa_context: the one place skewlab talks to OSMesa.
// It does: create a Mesa software (llvmpipe) OpenGL 3.3 core context, make it current on this
// thread, and expose OSMesaGetProcAddress as the GetProcFn for every GL table.
// It does NOT: own framebuffers (render/offscreen_target.hpp renders into an FBO; the OSMesa
// buffer is a tiny placeholder) or render anything.
#include "render/gl_loader.hpp"

#include <memory>
#include <string>
#include <vector>

namespace skewlab::headless {

class OsMesaContext;
struct OsMesaContextResult {
  std::unique_ptr<OsMesaContext> context;
  std::string error;  // one line; empty on success
};

class OsMesaContext {
 public:
  /// Creates and makes current a 3.3 core context on the calling thread.
  /// Fails (context null, one-line error) when GALLIUM_DRIVER is set to anything but llvmpipe or
  /// softpipe (Mesa 22's OSMesa would segfault on it, see the .cpp), when Mesa refuses the context or
  /// the make-current, or when the current context's GL_VERSION is below 3.3.
  static OsMesaContextResult create();
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  /// Makes this context current on the calling thread again (another context may have been made
  /// current since). False on failure.
  bool makeCurrent();

  /// OSMesaGetProcAddress, typed as the renderer's GetProcFn.
  static render::GetProcFn getProc();

 private:
  OsMesaContext() = default;
  void* context_ = nullptr;              // OSMesaContext
  std::vector<unsigned char> buffer_;    // the (unused) default framebuffer OSMesa requires
};

}  // namespace skewlab::headless
