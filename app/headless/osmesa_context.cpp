// osmesa_context: OSMesaCreateContextAttribs (3.3 core) + OSMesaMakeCurrent on a 16x16 buffer, after
// refusing a GALLIUM_DRIVER that would crash Mesa, and a GL_VERSION check once current. libOSMesa
// is opened at the first context (dlopen), not linked: a `skewlab` run that draws nothing does not
// load it and LLVM (llvmpipe) at start-up.
// It does NOT link or call libGL: GL functions are resolved with OSMesaGetProcAddress.
#include "headless/osmesa_context.hpp"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <utility>

namespace skewlab::headless {

namespace {
constexpr int kPlaceholderSize = 16;

/// The four OSMesa functions skewlab calls, from Mesa's libOSMesa.so.8 (Debian libosmesa6).
struct OsMesaApi {
  decltype(&::OSMesaCreateContextAttribs) createContextAttribs = nullptr;
  decltype(&::OSMesaMakeCurrent) makeCurrent = nullptr;
  decltype(&::OSMesaDestroyContext) destroyContext = nullptr;
  decltype(&::OSMesaGetProcAddress) getProcAddress = nullptr;
  std::string error;  // set when the library or a function is missing
};

/// Loaded once per process (thread-safe); never closed.
const OsMesaApi& osmesa() {
  static const OsMesaApi api = [] {
    OsMesaApi a;
    void* lib = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (lib == nullptr) {
      const char* why = dlerror();
      a.error = std::string("cannot load libOSMesa.so.8 (Debian libosmesa6): ") + (why ? why : "not found");
      return a;
    }
    a.createContextAttribs = reinterpret_cast<decltype(a.createContextAttribs)>(dlsym(lib, "OSMesaCreateContextAttribs"));
    a.makeCurrent = reinterpret_cast<decltype(a.makeCurrent)>(dlsym(lib, "OSMesaMakeCurrent"));
    a.destroyContext = reinterpret_cast<decltype(a.destroyContext)>(dlsym(lib, "OSMesaDestroyContext"));
    a.getProcAddress = reinterpret_cast<decltype(a.getProcAddress)>(dlsym(lib, "OSMesaGetProcAddress"));
    if (!a.createContextAttribs || !a.makeCurrent || !a.destroyContext || !a.getProcAddress)
      a.error = "libOSMesa.so.8 lacks OSMesaCreateContextAttribs, OSMesaMakeCurrent, OSMesaDestroyContext or OSMesaGetProcAddress";
    return a;
  }();
  return api;
}

render::GlProc getProcAddress(const char* name) { return reinterpret_cast<render::GlProc>(osmesa().getProcAddress(name)); }

// Mesa's gallium OSMesa (22.x) does not check for a missing screen: with GALLIUM_DRIVER set, Mesa
// tries that driver alone (sw_screen_create, gallium/auxiliary/target-helpers/sw_helper.h), a name it
// cannot create gives no screen, and OSMesaCreateContextAttribs dereferences it (SIGSEGV inside
// libOSMesa, before it returns to us). So the variable is checked first: unset or empty (Mesa's own
// order) or one of the two software rasterisers that give the 3.3 core context skewlab needs.
// Returns the one-line error, or "" when the value is usable.
std::string unusableGalliumDriver() {
  const char* value = std::getenv("GALLIUM_DRIVER");
  if (value == nullptr || *value == '\0') return {};
  const std::string_view name(value);
  if (name == "llvmpipe" || name == "softpipe") return {};
  std::string shown;
  for (const char c : name.substr(0, 64)) shown += (c >= 0x20 && c < 0x7f) ? c : '?';  // keep it one printable line
  if (name.size() > 64) shown += "...";
  return "GALLIUM_DRIVER=\"" + shown + "\" is not a driver skewlab can render with through OSMesa (use llvmpipe or softpipe, or unset it)";
}

// GL_VERSION of the current context as major * 10 + minor ("3.3 (Core Profile) Mesa ..." -> 33), or -1.
int currentGlVersion() {
  using GetStringFn = const GLubyte* (*)(GLenum);
  const auto getString = reinterpret_cast<GetStringFn>(osmesa().getProcAddress("glGetString"));
  if (getString == nullptr) return -1;
  const auto* version = reinterpret_cast<const char*>(getString(GL_VERSION));
  int major = 0, minor = 0;
  if (version == nullptr || std::sscanf(version, "%d.%d", &major, &minor) != 2) return -1;
  return major * 10 + minor;
}
}  // namespace

OsMesaContextResult OsMesaContext::create() {
  if (std::string error = unusableGalliumDriver(); !error.empty()) return {nullptr, std::move(error)};
  if (!osmesa().error.empty()) return {nullptr, osmesa().error};
  const int attributes[] = {OSMESA_FORMAT,        OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,    0,
                            OSMESA_STENCIL_BITS,  0,
                            OSMESA_ACCUM_BITS,    0,
                            OSMESA_PROFILE,       OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3,
                            0};
  OSMesaContext raw = osmesa().createContextAttribs(attributes, nullptr);
  if (raw == nullptr)
    return {nullptr, "could not create an OSMesa OpenGL 3.3 core context (is Mesa's libOSMesa with llvmpipe installed?)"};
  std::unique_ptr<OsMesaContext> ctx(new OsMesaContext());
  ctx->context_ = raw;
  ctx->buffer_.assign(static_cast<std::size_t>(kPlaceholderSize * kPlaceholderSize * 4), 0);
  if (!ctx->makeCurrent()) return {nullptr, "could not make the OSMesa context current"};
  if (currentGlVersion() < 33)
    return {nullptr, "the OSMesa context does not report OpenGL 3.3 or later (glGetString(GL_VERSION))"};
  return {std::move(ctx), {}};
}

bool OsMesaContext::makeCurrent() {
  return osmesa().makeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE, kPlaceholderSize,
                           kPlaceholderSize) == GL_TRUE;
}

OsMesaContext::~OsMesaContext() {
  if (context_ != nullptr) osmesa().destroyContext(static_cast<OSMesaContext>(context_));
}

render::GetProcFn OsMesaContext::getProc() { return &getProcAddress; }

}  // namespace skewlab::headless
