#pragma once
// gl_loader: the one table of OpenGL 3.3 core entry points the renderer (and the headless
// offscreen target) calls, filled from a caller-supplied get-proc function.
//
// It does: declare the few GL types, constants and ~50 functions skewlab uses, and resolve them
// by name through GetProcFn (OSMesaGetProcAddress headless, glfwGetProcAddress in the GUI).
// It does NOT: include any system GL header, link libGL, create contexts, or load extensions.
// Dear ImGui's OpenGL3 backend keeps its own (imgl3w) table, filled from the same GetProcFn
// (see imgui_layer.hpp).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace skewlab::render {

/// A GL entry point as returned by a get-proc function, before it is cast to its real type.
using GlProc = void (*)();
/// Resolves a GL function by name, e.g. OSMesaGetProcAddress or glfwGetProcAddress.
using GetProcFn = GlProc (*)(const char* name);

namespace gl {
using GLenum = unsigned int;
using GLboolean = unsigned char;
using GLbitfield = unsigned int;
using GLint = int;
using GLuint = unsigned int;
using GLsizei = int;
using GLfloat = float;
using GLchar = char;
using GLubyte = unsigned char;
using GLsizeiptr = std::ptrdiff_t;
using GLintptr = std::ptrdiff_t;

inline constexpr GLenum NO_ERROR = 0;
inline constexpr GLenum FALSE_ = 0;
inline constexpr GLenum TRIANGLES = 0x0004;
inline constexpr GLenum SRC_ALPHA = 0x0302;
inline constexpr GLenum ONE_MINUS_SRC_ALPHA = 0x0303;
inline constexpr GLenum ONE = 1;
inline constexpr GLenum CULL_FACE = 0x0B44;
inline constexpr GLenum DEPTH_TEST = 0x0B71;
inline constexpr GLenum STENCIL_TEST = 0x0B90;
inline constexpr GLenum BLEND = 0x0BE2;
inline constexpr GLenum SCISSOR_TEST = 0x0C11;
inline constexpr GLenum PACK_ALIGNMENT = 0x0D05;
inline constexpr GLenum MAX_TEXTURE_SIZE = 0x0D33;
inline constexpr GLenum MAX_VIEWPORT_DIMS = 0x0D3A;
inline constexpr GLenum UNSIGNED_BYTE = 0x1401;
inline constexpr GLenum FLOAT = 0x1406;
inline constexpr GLenum RGBA = 0x1908;
inline constexpr GLenum VENDOR = 0x1F00;
inline constexpr GLenum RENDERER = 0x1F01;
inline constexpr GLenum VERSION = 0x1F02;
inline constexpr GLenum NEAREST = 0x2600;
inline constexpr GLenum RGBA8 = 0x8058;
inline constexpr GLenum ARRAY_BUFFER = 0x8892;
inline constexpr GLenum STREAM_DRAW = 0x88E0;
inline constexpr GLenum FRAGMENT_SHADER = 0x8B30;
inline constexpr GLenum VERTEX_SHADER = 0x8B31;
inline constexpr GLenum COMPILE_STATUS = 0x8B81;
inline constexpr GLenum LINK_STATUS = 0x8B82;
inline constexpr GLenum INFO_LOG_LENGTH = 0x8B84;
inline constexpr GLenum READ_FRAMEBUFFER = 0x8CA8;
inline constexpr GLenum DRAW_FRAMEBUFFER = 0x8CA9;
inline constexpr GLenum DRAW_FRAMEBUFFER_BINDING = 0x8CA6;
inline constexpr GLenum FRAMEBUFFER_COMPLETE = 0x8CD5;
inline constexpr GLenum COLOR_ATTACHMENT0 = 0x8CE0;
inline constexpr GLenum FRAMEBUFFER = 0x8D40;
inline constexpr GLenum RENDERBUFFER = 0x8D41;
inline constexpr GLenum MAX_RENDERBUFFER_SIZE = 0x84E8;
inline constexpr GLenum MAX_SAMPLES = 0x8D57;
inline constexpr GLenum MULTISAMPLE = 0x809D;
inline constexpr GLenum COLOR_BUFFER_BIT = 0x00004000;
}  // namespace gl

/// Every GL function skewlab calls, as typed pointers (names without the "gl" prefix).
struct GlFunctions {
#define SKEWLAB_GL_FUNCTIONS(X)                                                                                  \
  X(void, Clear, (gl::GLbitfield mask))                                                                          \
  X(void, ClearColor, (gl::GLfloat r, gl::GLfloat g, gl::GLfloat b, gl::GLfloat a))                              \
  X(void, Enable, (gl::GLenum cap))                                                                              \
  X(void, Disable, (gl::GLenum cap))                                                                             \
  X(void, BlendFuncSeparate, (gl::GLenum srcRgb, gl::GLenum dstRgb, gl::GLenum srcA, gl::GLenum dstA))           \
  X(void, Viewport, (gl::GLint x, gl::GLint y, gl::GLsizei w, gl::GLsizei h))                                    \
  X(void, Scissor, (gl::GLint x, gl::GLint y, gl::GLsizei w, gl::GLsizei h))                                     \
  X(void, GetIntegerv, (gl::GLenum pname, gl::GLint * data))                                                     \
  X(const gl::GLubyte*, GetString, (gl::GLenum name))                                                            \
  X(gl::GLenum, GetError, ())                                                                                    \
  X(void, PixelStorei, (gl::GLenum pname, gl::GLint param))                                                      \
  X(void, ReadPixels, (gl::GLint x, gl::GLint y, gl::GLsizei w, gl::GLsizei h, gl::GLenum format,                \
                       gl::GLenum type, void* pixels))                                                           \
  X(void, Finish, ())                                                                                            \
  X(gl::GLuint, CreateShader, (gl::GLenum type))                                                                 \
  X(void, ShaderSource, (gl::GLuint shader, gl::GLsizei count, const gl::GLchar* const* string,                  \
                         const gl::GLint* length))                                                               \
  X(void, CompileShader, (gl::GLuint shader))                                                                    \
  X(void, GetShaderiv, (gl::GLuint shader, gl::GLenum pname, gl::GLint * params))                                \
  X(void, GetShaderInfoLog, (gl::GLuint shader, gl::GLsizei size, gl::GLsizei * length, gl::GLchar * log))       \
  X(void, DeleteShader, (gl::GLuint shader))                                                                     \
  X(gl::GLuint, CreateProgram, ())                                                                               \
  X(void, AttachShader, (gl::GLuint program, gl::GLuint shader))                                                 \
  X(void, LinkProgram, (gl::GLuint program))                                                                     \
  X(void, GetProgramiv, (gl::GLuint program, gl::GLenum pname, gl::GLint * params))                              \
  X(void, GetProgramInfoLog, (gl::GLuint program, gl::GLsizei size, gl::GLsizei * length, gl::GLchar * log))     \
  X(void, DeleteProgram, (gl::GLuint program))                                                                   \
  X(void, UseProgram, (gl::GLuint program))                                                                      \
  X(gl::GLint, GetUniformLocation, (gl::GLuint program, const gl::GLchar* name))                                 \
  X(void, Uniform1f, (gl::GLint location, gl::GLfloat v0))                                                       \
  X(void, Uniform2f, (gl::GLint location, gl::GLfloat v0, gl::GLfloat v1))                                       \
  X(void, GenBuffers, (gl::GLsizei n, gl::GLuint * buffers))                                                     \
  X(void, DeleteBuffers, (gl::GLsizei n, const gl::GLuint* buffers))                                             \
  X(void, BindBuffer, (gl::GLenum target, gl::GLuint buffer))                                                    \
  X(void, BufferData, (gl::GLenum target, gl::GLsizeiptr size, const void* data, gl::GLenum usage))              \
  X(void, BufferSubData, (gl::GLenum target, gl::GLintptr offset, gl::GLsizeiptr size, const void* data))        \
  X(void, GenVertexArrays, (gl::GLsizei n, gl::GLuint * arrays))                                                 \
  X(void, DeleteVertexArrays, (gl::GLsizei n, const gl::GLuint* arrays))                                         \
  X(void, BindVertexArray, (gl::GLuint array))                                                                   \
  X(void, EnableVertexAttribArray, (gl::GLuint index))                                                           \
  X(void, VertexAttribPointer, (gl::GLuint index, gl::GLint size, gl::GLenum type, gl::GLboolean normalized,     \
                                gl::GLsizei stride, const void* pointer))                                        \
  X(void, DrawArrays, (gl::GLenum mode, gl::GLint first, gl::GLsizei count))                                     \
  X(void, GenFramebuffers, (gl::GLsizei n, gl::GLuint * ids))                                                    \
  X(void, DeleteFramebuffers, (gl::GLsizei n, const gl::GLuint* ids))                                            \
  X(void, BindFramebuffer, (gl::GLenum target, gl::GLuint framebuffer))                                          \
  X(gl::GLenum, CheckFramebufferStatus, (gl::GLenum target))                                                     \
  X(void, GenRenderbuffers, (gl::GLsizei n, gl::GLuint * ids))                                                   \
  X(void, DeleteRenderbuffers, (gl::GLsizei n, const gl::GLuint* ids))                                           \
  X(void, BindRenderbuffer, (gl::GLenum target, gl::GLuint renderbuffer))                                        \
  X(void, RenderbufferStorage, (gl::GLenum target, gl::GLenum format, gl::GLsizei w, gl::GLsizei h))             \
  X(void, RenderbufferStorageMultisample, (gl::GLenum target, gl::GLsizei samples, gl::GLenum format,            \
                                           gl::GLsizei w, gl::GLsizei h))                                        \
  X(void, FramebufferRenderbuffer, (gl::GLenum target, gl::GLenum attachment, gl::GLenum rbTarget,               \
                                    gl::GLuint renderbuffer))                                                    \
  X(void, BlitFramebuffer, (gl::GLint sx0, gl::GLint sy0, gl::GLint sx1, gl::GLint sy1, gl::GLint dx0,           \
                            gl::GLint dy0, gl::GLint dx1, gl::GLint dy1, gl::GLbitfield mask, gl::GLenum filter))

#define SKEWLAB_GL_DECLARE(ret, name, params) ret(*name) params = nullptr;
  SKEWLAB_GL_FUNCTIONS(SKEWLAB_GL_DECLARE)
#undef SKEWLAB_GL_DECLARE
};

/// The filled table, or the name of the first function the context did not provide.
struct GlLoadResult {
  std::optional<GlFunctions> functions;
  std::string error;  // one line; empty on success
};

/// Resolves every function in GlFunctions through getProc. Requires a current GL context.
GlLoadResult loadGl(GetProcFn getProc);

}  // namespace skewlab::render
