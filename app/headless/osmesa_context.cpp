// osmesa_context: OSMesaCreateContextAttribs (3.3 core) + OSMesaMakeCurrent on a 16x16 buffer.
// It does NOT link or call libGL: GL functions are resolved with OSMesaGetProcAddress.
#include "headless/osmesa_context.hpp"

#include <GL/osmesa.h>

namespace skewlab::headless {

namespace {
constexpr int kPlaceholderSize = 16;
render::GlProc getProcAddress(const char* name) { return reinterpret_cast<render::GlProc>(OSMesaGetProcAddress(name)); }
}  // namespace

OsMesaContextResult OsMesaContext::create() {
  const int attributes[] = {OSMESA_FORMAT,        OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,    0,
                            OSMESA_STENCIL_BITS,  0,
                            OSMESA_ACCUM_BITS,    0,
                            OSMESA_PROFILE,       OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3,
                            0};
  OSMesaContext raw = OSMesaCreateContextAttribs(attributes, nullptr);
  if (raw == nullptr)
    return {nullptr, "could not create an OSMesa OpenGL 3.3 core context (is Mesa's libOSMesa with llvmpipe installed?)"};
  std::unique_ptr<OsMesaContext> ctx(new OsMesaContext());
  ctx->context_ = raw;
  ctx->buffer_.assign(static_cast<std::size_t>(kPlaceholderSize * kPlaceholderSize * 4), 0);
  if (!ctx->makeCurrent()) return {nullptr, "could not make the OSMesa context current"};
  return {std::move(ctx), {}};
}

bool OsMesaContext::makeCurrent() {
  return OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE, kPlaceholderSize,
                           kPlaceholderSize) == GL_TRUE;
}

OsMesaContext::~OsMesaContext() {
  if (context_ != nullptr) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

render::GetProcFn OsMesaContext::getProc() { return &getProcAddress; }

}  // namespace skewlab::headless
