#pragma once
// embedded_shaders: GLSL sources from shaders/, compiled into the binary at build time
// (see embed_shaders.cmake), in GLSL 330 core and as the GLSL ES 3.00 variant of the same file.
// It does NOT read files at run time.
#include <string_view>

namespace skewlab::render {

enum class GlslDialect {
  Glsl330,  // OpenGL 3.3 core: the desktop window and OSMesa
  Es300,    // OpenGL ES 3.0 / WebGL2: the browser
};

/// The dialect of this build's GL contexts.
#ifdef __EMSCRIPTEN__
inline constexpr GlslDialect kBuildGlslDialect = GlslDialect::Es300;
#else
inline constexpr GlslDialect kBuildGlslDialect = GlslDialect::Glsl330;
#endif

/// The source of shaders/<fileName> (e.g. "lines.vert") in `dialect`, or empty if there is no such file.
std::string_view embeddedShader(std::string_view fileName, GlslDialect dialect);

}  // namespace skewlab::render
