// headless_app: `skewlab app --frames N`: the same per-frame UI as the window, rendered into an
// offscreen target on an OSMesa context (app/headless owns OSMesa; the central view is 4x MSAA, as
// in the window), input replayed from a script, the last frame written as PNG. It does NOT open windows or read real devices.
#include "gui/app_host.hpp"
#include "gui/frame_loop.hpp"
#include "gui/panels.hpp"
#include "gui/widgets.hpp"

#include "headless/osmesa_context.hpp"
#include "headless/png_writer.hpp"
#include "render/imgui_layer.hpp"
#include "render/offscreen_target.hpp"
#include "render/palette.hpp"
#include "render/renderer.hpp"

#include <imgui.h>

#include <set>
#include <string>

namespace skewlab::gui {

HostResult runHeadless(AppState& state, const AppOptions& options) {
  headless::OsMesaContextResult context = headless::OsMesaContext::create();
  if (!context.context) return {1, context.error};
  const render::GetProcFn getProc = headless::OsMesaContext::getProc();
  HostResult result;
  {
    render::RendererCreateResult renderer = render::Renderer::create(getProc);
    if (!renderer.renderer) return {1, renderer.error};
    const render::GlFunctions& gl = renderer.renderer->gl();
    if (std::string e = render::validateFramebufferSize(gl, options.width, options.height); !e.empty()) return {1, e};
    render::ImGuiLayerOptions layerOptions;
    layerOptions.quiet = true;
    render::ImGuiLayerCreateResult layer = render::ImGuiLayer::create(getProc, layerOptions);
    if (!layer.layer) return {1, layer.error};
    // Single-sampled, like the window's default framebuffer: the central view brings its own 4x
    // target (Renderer::beginView), so headless frames are the window's pixels.
    render::OffscreenTargetResult target = render::OffscreenTarget::create(gl, options.width, options.height, 1);
    if (!target.target) return {1, target.error};
    // Headless runs never read or write imgui.ini (the layer leaves IniFilename unset): the same
    // script gives the same pixels on every machine.
    useGlfwKeyCodesInImGui();
    std::set<std::string> textLog;  // --text-log: what the panels drew, in the pseudo-locale
    if (!options.textLog.empty()) {
      text::setLanguage(text::Language::pseudo);
      startTextLog(textLog);
    }
    if (options.textSizePercent > 0) state.textSizePercent = options.textSizePercent;
    if (options.language) state.language = *options.language;
    int stylePercent = 0;

    const auto frame = [&](float dt) {
      // The text size (View > Text size, Ctrl+=): fonts on the next atlas build, style now.
      layer.layer->setUiScale(static_cast<float>(state.textSizePercent) / 100.0f);
      if (state.textSizePercent != stylePercent) {
        applyAppStyle(static_cast<float>(options.height) / render::kReferenceHeight * static_cast<float>(state.textSizePercent) / 100.0f);
        stylePercent = state.textSizePercent;
      }
      target.target->bind();
      const glm::vec4 bg = render::palette::kPanelBackground;  // behind the panels (they draw none)
      gl.ClearColor(bg.r, bg.g, bg.b, 1.0f);
      gl.Clear(render::gl::COLOR_BUFFER_BIT);
      requestFrameGlyphs(state, *layer.layer);
      const render::OverlayFonts& fonts = layer.layer->beginFrame(options.width, options.height);
      if (options.textLog.empty()) chooseFrameLanguage(state, *layer.layer);  // the text log stays pseudo
      drawAppFrame(state, *renderer.renderer, fonts, options.width, options.height, dt);
      layer.layer->endFrame();
    };
    // A warm-up frame: it builds the font atlas and lays out every window once, so frame 0 of the
    // script already sees the widgets where the screenshot shows them.
    frame(0.0f);
    if (options.onFrame) frame(0.0f);  // glyphs a first frame asked for are in the atlas now
    std::string scriptError;
    for (int i = 0; i < options.frames && result.error.empty(); ++i) {
      ScriptFrameActions actions;
      if (options.script) actions = applyScriptFrame(*options.script, i, state.widgetCentres, scriptError);
      // A script's `quit` is the window's close button: the same request, the same question.
      if (actions.closeWindow) requestQuit(state);
      frame(options.frameSeconds);
      if (options.onFrame && !options.onFrame(target.target->read())) break;
      for (const std::filesystem::path& shot : actions.screenshots)
        if (const headless::PngWriteResult written = headless::writePng(shot, target.target->read()); !written)
          result = {1, written.error};
      if (state.requests.screenshot) {
        state.requests.screenshot = false;
        const std::filesystem::path path = nextScreenshotPath(state.screenshotDirectory);
        const headless::PngWriteResult written = headless::writePng(path, target.target->read());
        reportScreenshot(state, path, written ? std::string() : written.error);
      }
      if (state.requests.quit) break;
    }
    if (!scriptError.empty()) result = {1, scriptError};
    if (result.error.empty() && !options.screenshot.empty()) {
      const headless::PngWriteResult written = headless::writePng(options.screenshot, target.target->read());
      if (!written) result = {1, written.error};
    }
    if (result.error.empty() && !options.dumpState.empty()) {
      if (std::string e = writeStateDump(state, options.dumpState); !e.empty()) result = {1, e};
    }
    if (result.error.empty() && !options.textLog.empty()) {
      if (std::string e = writeTextLog(textLog, options.textLog); !e.empty()) result = {1, e};
    }
    // GL objects go before the context, with it current.
    context.context->makeCurrent();
    target.target.reset();
    layer.layer.reset();
    renderer.renderer.reset();
  }
  return result;
}

}  // namespace skewlab::gui
