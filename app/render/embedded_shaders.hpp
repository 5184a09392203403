#pragma once
// embedded_shaders: GLSL sources from shaders/, compiled into the binary at build time
// (see embed_shaders.cmake). It does NOT read files at run time.
#include <string_view>

namespace skewlab::render {

/// The source of shaders/<fileName> (e.g. "lines.vert"), or empty if there is no such file.
std::string_view embeddedShader(std::string_view fileName);

}  // namespace skewlab::render
