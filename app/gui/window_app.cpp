// window_app: `skewlab app` in a desktop GLFW window: OpenGL 3.3 core, resizable, vsync, hi-DPI
// aware (everything is laid out in framebuffer pixels; the pointer is scaled to match). The loop:
// events, the close question, input scripts, screenshots, --window-frames and --benchmark-frames.
// Each frame is window_frame.hpp's (WindowFrames), the same as the browser host's (app/web).
// It does NOT draw any panel itself (frame_loop.cpp) and does NOT link libGL directly.
#include "gui/app_host.hpp"
#include "gui/frame_loop.hpp"
#include "gui/panels.hpp"
#include "gui/window_frame.hpp"

#include "headless/png_writer.hpp"
#include "render/gl_loader.hpp"
#include "render/imgui_layer.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <sys/resource.h>

namespace skewlab::gui {

namespace {

std::string g_glfwError;  // GLFW reports errors through a callback; keep the last line

void onGlfwError(int code, const char* description) {
  g_glfwError = "GLFW error " + std::to_string(code) + ": " + (description ? description : "?");
}

/// The framebuffer as an image (rows top-down), read back through the shared GL table.
render::RgbaImage readFramebuffer(const render::GlFunctions& gl, int width, int height) {
  render::RgbaImage image;
  image.width = width;
  image.height = height;
  image.pixels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  std::vector<std::uint8_t> rows(image.pixels.size());
  gl.PixelStorei(render::gl::PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, width, height, render::gl::RGBA, render::gl::UNSIGNED_BYTE, rows.data());
  const std::size_t stride = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y)
    std::copy_n(rows.data() + static_cast<std::size_t>(height - 1 - y) * stride, stride,
                image.pixels.data() + static_cast<std::size_t>(y) * stride);
  return image;
}

/// CPU time of the whole process (every thread: llvmpipe rasterises on its own threads), seconds.
/// Unlike wall time it hardly moves when other processes compete for the cores.
double processCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::clamp(p * static_cast<double>(v.size() - 1) + 0.5, 0.0,
                                                     static_cast<double>(v.size() - 1)));
  return v[i];
}

}  // namespace

HostResult runWindowed(AppState& state, const AppOptions& options) {
  const auto started = std::chrono::steady_clock::now();  // --benchmark-frames reports start to first frame
  double firstFrameMs = 0.0;
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((display == nullptr || *display == '\0') && (wayland == nullptr || *wayland == '\0'))
      return {1, "no display (DISPLAY is not set): the window cannot open; for images use 'skewlab render' "
                 "or 'skewlab app --frames N --screenshot FILE.png'"};
    return {1, "cannot initialise GLFW (" + g_glfwError + "); for images use 'skewlab app --frames N --screenshot FILE.png'"};
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  // No multisampled default framebuffer: only the central view is antialiased, through its own
  // 4x target (Renderer::beginView); the ImGui panels do not need it and would cost 4x the fill.
  glfwWindowHint(GLFW_SAMPLES, 0);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // window size follows the monitor's content scale
  GLFWwindow* window = glfwCreateWindow(options.width, options.height, "skewlab", nullptr, nullptr);
  if (window == nullptr) {
    glfwTerminate();
    return {1, "cannot open an OpenGL 3.3 core window (" + g_glfwError + ")"};
  }
  glfwMakeContextCurrent(window);
  const bool benchmark = options.benchmarkFrames > 0;
  glfwSwapInterval(benchmark ? 0 : 1);  // vsync, except when measuring how fast a frame can be

  HostResult result;
  {
    WindowFrames::CreateResult created = WindowFrames::create(window, state, options);
    if (!created.frames) {
      glfwDestroyWindow(window);
      glfwTerminate();
      return {1, created.error};
    }
    WindowFrames& frames = *created.frames;
    const render::GlFunctions& gl = frames.gl();

    ScriptedPointer scriptedPointer;
    std::string scriptError;
    std::vector<double> frameMs;
    double cpuAtWarmupEnd = 0.0;
    auto last = std::chrono::steady_clock::now();
    const int benchmarkWarmup = 10;
    for (int frame = 0; !state.requests.quit; ++frame) {
      glfwPollEvents();
      if (glfwWindowShouldClose(window)) {
        // The close button (or the window manager) asks; unsaved changes get the question first.
        glfwSetWindowShouldClose(window, GLFW_FALSE);
        requestQuit(state);
        if (state.requests.quit) break;
      }
      if (!frames.begin()) {  // minimised
        glfwWaitEvents();
        continue;
      }
      const auto now = std::chrono::steady_clock::now();
      const float dt = std::min(0.1f, std::chrono::duration<float>(now - last).count());
      if (benchmark && frame == benchmarkWarmup) cpuAtWarmupEnd = processCpuSeconds();
      if (benchmark && frame > benchmarkWarmup)
        frameMs.push_back(std::chrono::duration<double, std::milli>(now - last).count());
      last = now;

      // A script (--script with --window-frames) drives the real window: its pointer replaces
      // the one the backend just read, its keys go in as the key callback's would.
      ScriptFrameActions scripted;
      if (options.script) {
        scriptedPointer.restore();
        scripted = applyScriptFrame(*options.script, frame, state.widgetCentres, scriptError);
        scriptedPointer.capture();
        if (scripted.closeWindow) requestQuit(state);  // the close button's request, the same question
      }
      frames.draw(benchmark ? 1.0f / 60.0f : dt);
      const int fbW = frames.framebufferWidth(), fbH = frames.framebufferHeight();

      for (const std::filesystem::path& shot : scripted.screenshots)
        if (const headless::PngWriteResult written = headless::writePng(shot, readFramebuffer(gl, fbW, fbH)); !written)
          scriptError = written.error;
      const bool smokeDone = options.exitAfterFrames > 0 && frame + 1 >= options.exitAfterFrames;
      if (state.requests.screenshot || (smokeDone && !options.screenshotAfterFrames.empty())) {
        const std::filesystem::path path = state.requests.screenshot ? nextScreenshotPath(state.screenshotDirectory)
                                                                     : options.screenshotAfterFrames;
        state.requests.screenshot = false;
        const headless::PngWriteResult written = headless::writePng(path, readFramebuffer(gl, fbW, fbH));
        reportScreenshot(state, path, written ? std::string() : written.error);
        if (!written && smokeDone) result = {1, written.error};
      }
      glfwSwapBuffers(window);
      if (frame == 0) firstFrameMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
      frames.afterSwap();
      if (smokeDone) break;
      if (benchmark && static_cast<int>(frameMs.size()) >= options.benchmarkFrames) break;
    }
    if (benchmark) {
      const int fbW = frames.framebufferWidth(), fbH = frames.framebufferHeight();
      const double median = percentile(frameMs, 0.5), p99 = percentile(frameMs, 0.99);
      const double cpuMs = 1000.0 * (processCpuSeconds() - cpuAtWarmupEnd) / static_cast<double>(std::max<std::size_t>(frameMs.size(), 1));
      std::printf("frames %zu  size %dx%d  median %.2f ms (%.0f fps)  p99 %.2f ms  cpu %.2f ms/frame (all threads)\n",
                  frameMs.size(), fbW, fbH, median, median > 0 ? 1000.0 / median : 0.0, p99, cpuMs);
      const render::AtlasStats atlas = frames.layer().atlasStats();
      std::printf("language %s  font atlas %dx%d (%.1f MB RGBA, %d CJK glyphs)  first frame %.0f ms after the window was asked for\n",
                  std::string(text::languageName(text::currentLanguage())).c_str(), atlas.width, atlas.height,
                  static_cast<double>(atlas.bytes) / (1024.0 * 1024.0), atlas.cjkGlyphs, firstFrameMs);
    }
    if (result.error.empty() && !scriptError.empty()) result = {1, scriptError};
    if (result.error.empty() && !options.dumpState.empty())
      if (std::string e = writeStateDump(state, options.dumpState); !e.empty()) result = {1, e};
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return result;
}

}  // namespace skewlab::gui
