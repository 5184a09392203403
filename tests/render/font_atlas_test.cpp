// The font atlas and the two languages (render/imgui_layer): CJK glyphs are merged only when a frame
// needs them, Chinese brings the catalogue's characters and the common set, CJK node names are added in
// either language, and a missing CJK font is reported (chineseAvailable false) instead of drawing boxes.
#include "headless/osmesa_context.hpp"
#include "render/imgui_layer.hpp"

#include <doctest/doctest.h>

#include <imgui.h>

#include <string>

using namespace skewlab;

namespace {

/// One frame of `layer` at 1280x720 (which builds its atlas), then its stats.
render::AtlasStats buildAtlas(render::ImGuiLayer& layer) {
  layer.beginFrame(1280, 720);
  ImGui::EndFrame();
  return layer.atlasStats();
}

struct Layer {
  headless::OsMesaContextResult context = headless::OsMesaContext::create();
  render::ImGuiLayerCreateResult layer;
  explicit Layer(render::ImGuiLayerOptions options = {}) {
    REQUIRE_MESSAGE(context.context, context.error);
    options.quiet = true;
    layer = render::ImGuiLayer::create(headless::OsMesaContext::getProc(), options);
    REQUIRE_MESSAGE(layer.layer, layer.error);
  }
};

}  // namespace

TEST_CASE("font atlas: English with Latin names loads no CJK glyph, Chinese adds them, names add theirs") {
  if (!render::chineseFontAvailable()) {
    MESSAGE("fonts-wqy-microhei is not installed: skipped");
    return;
  }
  Layer l;
  render::ImGuiLayer& layer = *l.layer.layer;
  layer.setGlyphNeeds(false, "ABC");
  const render::AtlasStats english = buildAtlas(layer);
  CHECK(english.cjkGlyphs == 0);
  CHECK(layer.chineseAvailable());

  layer.setGlyphNeeds(false, "父节点A");  // a CJK node name in an English UI: 3 glyphs in each of 4 fonts
  CHECK(layer.glyphsPending());
  CHECK(buildAtlas(layer).cjkGlyphs == 3 * 4);
  layer.setGlyphNeeds(false, "节点");  // already in the atlas: no rebuild
  CHECK_FALSE(layer.glyphsPending());

  layer.setGlyphNeeds(true, "父节点A");
  const render::AtlasStats chinese = buildAtlas(layer);
  // The panels' font holds GB2312's common set (~2500) on top of the catalogue's characters.
  CHECK(chinese.cjkGlyphs > 2500);
  CHECK(chinese.bytes > english.bytes);
  CHECK(chinese.bytes == static_cast<std::size_t>(chinese.width) * static_cast<std::size_t>(chinese.height) * 4);
  // 节 is in the node labels' font (the first) now: FindGlyphNoFallback finds it, no fallback box.
  CHECK(ImGui::GetIO().Fonts->Fonts[0]->FindGlyphNoFallback(0x8282) != nullptr);
}

TEST_CASE("font atlas: a missing CJK font is reported, and the atlas stays the Latin one") {
  render::ImGuiLayerOptions options;
  options.cjkFontPath = "/nonexistent/skewlab-test/no-such-font.ttc";
  Layer l(options);
  render::ImGuiLayer& layer = *l.layer.layer;
  layer.setGlyphNeeds(true, "子节点B");
  const render::AtlasStats stats = buildAtlas(layer);
  CHECK_FALSE(layer.chineseAvailable());  // the hosts show English (gui/frame_language.cpp)
  CHECK(stats.cjkGlyphs == 0);
  CHECK_FALSE(render::chineseFontAvailable("/nonexistent/skewlab-test/no-such-font.ttc"));
}
