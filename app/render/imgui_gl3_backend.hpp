#pragma once
// imgui_gl3_backend: the one place Dear ImGui's OpenGL3 backend is compiled.
//
// It does: build imgui_impl_opengl3.cpp (shipped as source by libimgui-dev) with a custom loader,
// so the backend's GL pointers come from the same get-proc function as the renderer's instead of
// the prebuilt backend's dlopen("libGL.so.1"), which fails under OSMesa.
// It does NOT: create an ImGui context, load fonts or start frames (see imgui_layer.hpp).
#include "render/gl_loader.hpp"

namespace skewlab::render {

/// Fills the backend's GL table through getProc. Requires a current 3.x context. False on failure.
bool loadImGuiOpenGl3Functions(GetProcFn getProc);

}  // namespace skewlab::render
