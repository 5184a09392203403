// gl_loader: resolves the GlFunctions table by name through a get-proc function.
// It does NOT create a context or check the GL version (the caller asked for 3.3 core).
#include "render/gl_loader.hpp"

namespace skewlab::render {

GlLoadResult loadGl(GetProcFn getProc) {
  if (getProc == nullptr) return {std::nullopt, "no GL get-proc function given"};
  GlFunctions table;
  std::string missing;
#define SKEWLAB_GL_RESOLVE(ret, name, params)                                                                \
  table.name = reinterpret_cast<ret(*) params>(getProc("gl" #name));                                         \
  if (table.name == nullptr && missing.empty()) missing = "gl" #name;
  SKEWLAB_GL_FUNCTIONS(SKEWLAB_GL_RESOLVE)
#undef SKEWLAB_GL_RESOLVE
  if (!missing.empty()) return {std::nullopt, "the OpenGL context does not provide " + missing};
  return {table, {}};
}

}  // namespace skewlab::render
