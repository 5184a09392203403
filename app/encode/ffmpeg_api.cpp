// ffmpeg_api: dlopen + dlsym of the functions ffmpeg_api.hpp lists (see there).
#include "encode/ffmpeg_api.hpp"

#include <dlfcn.h>

namespace skewlab::encode {
namespace {

struct Libraries {
  void* avutil = nullptr;
  void* avcodec = nullptr;
  void* avformat = nullptr;
  void* swscale = nullptr;
};

// The soname of the major version the headers describe ("libavcodec.so.59" for FFmpeg 5.1).
std::string soname(const char* base, int major) { return std::string("lib") + base + ".so." + std::to_string(major); }

FfmpegLoadResult load() {
  static FfmpegApi api;
  Libraries libs;
  const struct {
    void** handle;
    std::string name;
  } wanted[] = {{&libs.avutil, soname("avutil", LIBAVUTIL_VERSION_MAJOR)},
                {&libs.avcodec, soname("avcodec", LIBAVCODEC_VERSION_MAJOR)},
                {&libs.avformat, soname("avformat", LIBAVFORMAT_VERSION_MAJOR)},
                {&libs.swscale, soname("swscale", LIBSWSCALE_VERSION_MAJOR)}};
  for (const auto& w : wanted) {
    *w.handle = dlopen(w.name.c_str(), RTLD_NOW | RTLD_LOCAL);  // never closed: the encoders may run again
    if (*w.handle == nullptr) {
      const char* why = dlerror();
      return {nullptr, "cannot load " + w.name + " (FFmpeg, for MP4): " + (why ? why : "not found")};
    }
  }
#define SKEWLAB_FFMPEG_RESOLVE(library, name)                                             \
  api.name = reinterpret_cast<decltype(&::name)>(dlsym(libs.library, #name));            \
  if (api.name == nullptr) return {nullptr, "cannot load " #name " from lib" #library " (FFmpeg, for MP4)"};
  SKEWLAB_FFMPEG_FUNCTIONS(SKEWLAB_FFMPEG_RESOLVE)
#undef SKEWLAB_FFMPEG_RESOLVE
  return {&api, {}};
}

}  // namespace

const FfmpegLoadResult& loadFfmpeg() {
  static const FfmpegLoadResult result = load();
  return result;
}

}  // namespace skewlab::encode
