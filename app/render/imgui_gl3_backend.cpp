// imgui_gl3_backend: compiles Dear ImGui's OpenGL3 backend source with its stripped gl3w loader,
// and exposes that loader's imgl3wInit2 so the backend's pointers come from our get-proc function.
// It does NOT contain backend code of its own. Compiled without warnings (third-party source).
#define IMGL3W_IMPL
#include <imgui_impl_opengl3_loader.h>
#define IMGUI_IMPL_OPENGL_LOADER_CUSTOM
#include SKEWLAB_IMGUI_OPENGL3_BACKEND_SOURCE

#include "render/imgui_gl3_backend.hpp"

namespace skewlab::render {

bool loadImGuiOpenGl3Functions(GetProcFn getProc) {
  if (getProc == nullptr) return false;
  return imgl3wInit2(reinterpret_cast<GL3WGetProcAddressProc>(getProc)) == GL3W_OK;
}

}  // namespace skewlab::render
