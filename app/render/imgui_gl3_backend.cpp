// imgui_gl3_backend: compiles Dear ImGui's OpenGL3 backend source. Natively with its stripped gl3w
// loader, exposing that loader's imgl3wInit2 so the backend's pointers come from our get-proc
// function; under emscripten for WebGL2 (IMGUI_IMPL_OPENGL_ES3: emscripten's GLES3 headers, no
// loader, nothing to resolve).
// It does NOT contain backend code of its own. Compiled without warnings (third-party source).
#ifdef __EMSCRIPTEN__
#define IMGUI_IMPL_OPENGL_ES3
#include SKEWLAB_IMGUI_OPENGL3_BACKEND_SOURCE
#else
#define IMGL3W_IMPL
#include <imgui_impl_opengl3_loader.h>
#define IMGUI_IMPL_OPENGL_LOADER_CUSTOM
#include SKEWLAB_IMGUI_OPENGL3_BACKEND_SOURCE
#endif

#include "render/imgui_gl3_backend.hpp"

namespace skewlab::render {

bool loadImGuiOpenGl3Functions(GetProcFn getProc) {
  if (getProc == nullptr) return false;
#ifdef __EMSCRIPTEN__
  return true;  // WebGL2's functions are linked in, not looked up
#else
  return imgl3wInit2(reinterpret_cast<GL3WGetProcAddressProc>(getProc)) == GL3W_OK;
#endif
}

}  // namespace skewlab::render
