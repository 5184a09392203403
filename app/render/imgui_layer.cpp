// imgui_layer: ImGui context + OpenGL3 backend + DejaVu fonts sized by framebuffer height, with
// the CJK glyphs the Chinese catalogue and the node names need merged in from a Debian CJK font.
// It does NOT own windows, input or the GL context, and does NOT choose the language (text::).
#include "render/imgui_layer.hpp"

#include "render/frame_desc.hpp"
#include "render/embedded_shaders.hpp"
#include "render/imgui_gl3_backend.hpp"
#include "text/catalogue.hpp"
#include "text/columns.hpp"

#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <type_traits>

namespace skewlab::render {

namespace {
// Latin-1, Greek, phonetic extensions, super/subscripts, arrows, math operators (the angle sign
// U+2220 is used) and geometric shapes.
constexpr ImWchar kGlyphRanges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x1D00, 0x1D7F /* phonetic: the T of Uᵀ, subscript i */, 0x2070, 0x209F,
                                    0x2190, 0x21FF, 0x2200, 0x22FF, 0x25A0, 0x25FF /* shapes: ▶ */, 0};
static_assert(std::is_same_v<ImWchar, unsigned short>, "imgui_layer.hpp keeps glyph ranges as 16-bit ImWchar");

/// Codepoints the CJK font adds: at or above General Punctuation (U+2000: the quotes “ ” the
/// Chinese rows use) and outside kGlyphRanges, whose glyphs stay DejaVu's.
bool takenFromCjkFont(unsigned c) {
  if (c < 0x2000 || c > 0xFFFF) return false;
  for (std::size_t i = 0; kGlyphRanges[i] != 0; i += 2)
    if (c >= kGlyphRanges[i] && c <= kGlyphRanges[i + 1]) return false;
  return true;
}

/// The codepoints of UTF-8 `text` the CJK font adds.
void collectCjk(std::string_view text, std::vector<unsigned>& out) {
  text::forEachCodepoint(text, [&](unsigned c) {
    if (takenFromCjkFont(c)) out.push_back(c);
  });
}

void sortUnique(std::vector<unsigned>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

/// Sorted codepoints as ImGui glyph ranges: [a, b] pairs, 0-terminated.
std::vector<ImWchar> toRanges(const std::vector<unsigned>& sorted) {
  std::vector<ImWchar> out;
  for (std::size_t i = 0; i < sorted.size();) {
    std::size_t j = i;
    while (j + 1 < sorted.size() && sorted[j + 1] == sorted[j] + 1) ++j;
    out.push_back(static_cast<ImWchar>(sorted[i]));
    out.push_back(static_cast<ImWchar>(sorted[j]));
    i = j + 1;
  }
  out.push_back(0);
  return out;
}
}  // namespace

bool chineseFontAvailable(std::string_view path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(std::filesystem::path(path), ec)) return true;
  static bool warned = false;
  if (!warned)
    std::fprintf(stderr,
                 "skewlab: warning: Chinese font %.*s not found (Debian: apt-get install fonts-wqy-microhei); "
                 "showing English instead\n",
                 static_cast<int>(path.size()), path.data());
  warned = true;
  return false;
}

void ImGuiLayer::setGlyphNeeds(bool chineseUi, std::string_view dataText) {
  if (chineseUi != chineseUi_) glyphsDirty_ = true;
  chineseUi_ = chineseUi;
  std::vector<unsigned> wanted;
  collectCjk(dataText, wanted);
  if (wanted.empty()) return;
  sortUnique(wanted);
  if (std::includes(dataGlyphs_.begin(), dataGlyphs_.end(), wanted.begin(), wanted.end())) return;
  dataGlyphs_.insert(dataGlyphs_.end(), wanted.begin(), wanted.end());
  sortUnique(dataGlyphs_);
  glyphsDirty_ = true;
}

void ImGuiLayer::buildCjkRanges() {
  std::vector<unsigned> all = dataGlyphs_;
  if (chineseUi_) {
    for (const text::CatalogueRow& row : text::catalogueRows()) collectCjk(row.zh, all);
    for (const text::CoreTextRow& row : text::coreTextRows()) collectCjk(row.zh, all);
  }
  sortUnique(all);
  std::vector<unsigned> ui = all;
  if (chineseUi_) {
    const ImWchar* common = ImGui::GetIO().Fonts->GetGlyphRangesChineseSimplifiedCommon();
    for (std::size_t i = 0; common[i] != 0; i += 2)
      for (unsigned c = common[i]; c <= common[i + 1]; ++c)
        if (takenFromCjkFont(c)) ui.push_back(c);
    sortUnique(ui);
  }
  cjkRanges_ = all.empty() ? std::vector<ImWchar>{} : toRanges(all);
  uiCjkRanges_ = ui.empty() ? std::vector<ImWchar>{} : toRanges(ui);
}

ImGuiLayerCreateResult ImGuiLayer::create(GetProcFn getProc, ImGuiLayerOptions options) {
  if (!loadImGuiOpenGl3Functions(getProc))
    return {nullptr, "Dear ImGui's OpenGL3 loader could not resolve GL 3.x functions"};
  std::unique_ptr<ImGuiLayer> layer(new ImGuiLayer(std::move(options)));
  IMGUI_CHECKVERSION();
  ImGuiContext* previous = ImGui::GetCurrentContext();
  layer->context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(layer->context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // never write imgui.ini (headless runs, tests, CI)
  io.LogFilename = nullptr;
  if (!ImGui_ImplOpenGL3_Init(kBuildGlslDialect == GlslDialect::Es300 ? "#version 300 es" : "#version 330 core")) {
    ImGui::DestroyContext(layer->context_);
    layer->context_ = nullptr;
    ImGui::SetCurrentContext(previous);
    return {nullptr, "Dear ImGui's OpenGL3 backend failed to initialise"};
  }
  layer->backendReady_ = true;
  return {std::move(layer), {}};
}

ImGuiLayer::~ImGuiLayer() {
  if (context_ == nullptr) return;
  ImGui::SetCurrentContext(context_);
  if (backendReady_) ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(context_);
}

void ImGuiLayer::rebuildFonts(int framebufferHeight) {
  const float scale = static_cast<float>(framebufferHeight) / kReferenceHeight;
  ImGuiIO& io = ImGui::GetIO();
  ImGui_ImplOpenGL3_DestroyFontsTexture();
  io.Fonts->Clear();

  // CJK glyphs only when some are needed: an English atlas with Latin node names is unchanged.
  buildCjkRanges();
  const bool wantCjk = !cjkRanges_.empty() || !uiCjkRanges_.empty();
  cjkAvailable_ = !wantCjk || chineseFontAvailable(options_.cjkFontPath);
  if (wantCjk && cjkAvailable_ && cjkFontData_.empty()) {
    // Read once for the layer's life: every merge below shares this copy (the atlas does not own it).
    std::ifstream in(options_.cjkFontPath, std::ios::binary);
    cjkFontData_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const bool mergeCjk = wantCjk && cjkAvailable_ && !cjkFontData_.empty();
  atlasStats_ = {};

  const auto loadTtf = [&](const std::string& path, float sizeAt720, const std::vector<ImWchar>& cjk) -> ImFont* {
    const float px = std::round(sizeAt720 * scale);
    std::error_code ec;
    ImFont* font = nullptr;
    if (std::filesystem::is_regular_file(path, ec)) {
      ImFontConfig config;
      config.OversampleH = 2;
      config.OversampleV = 1;
      font = io.Fonts->AddFontFromFileTTF(path.c_str(), px, &config, kGlyphRanges);
    }
    if (font == nullptr) {
      trueTypeFonts_ = false;
      if (!options_.quiet)
        std::fprintf(stderr, "skewlab: warning: font %s not found; using Dear ImGui's built-in font\n", path.c_str());
      ImFontConfig config;
      config.SizePixels = px;
      font = io.Fonts->AddFontDefault(&config);
    }
    if (mergeCjk && cjk.size() > 1) {
      // Merged into the font just added: one ImFont, DejaVu's glyphs first, CJK for the rest.
      // No horizontal oversampling: ideographs are dense, and 2x would double their atlas area.
      ImFontConfig config;
      config.MergeMode = true;
      config.FontNo = options_.cjkFontNo;
      config.OversampleH = 1;
      config.OversampleV = 1;
      config.FontDataOwnedByAtlas = false;
      io.Fonts->AddFontFromMemoryTTF(cjkFontData_.data(), static_cast<int>(cjkFontData_.size()), px, &config, cjk.data());
      for (std::size_t i = 0; cjk[i] != 0; i += 2) atlasStats_.cjkGlyphs += cjk[i + 1] - cjk[i] + 1;
    }
    return font;
  };
  trueTypeFonts_ = true;
  fonts_.label = loadTtf(options_.boldFontPath, options_.sizes.labelPx, cjkRanges_);
  fonts_.caption = loadTtf(options_.boldFontPath, options_.sizes.captionPx, cjkRanges_);
  fonts_.mono = loadTtf(options_.monoFontPath, options_.sizes.monoPx, cjkRanges_);
  // The grid numbers' font is the panels' at the default text size (one atlas entry fewer).
  const bool shareUi = uiScale_ == 1.0f;
  fonts_.small = loadTtf(options_.sansFontPath, options_.sizes.smallPx, shareUi ? uiCjkRanges_ : cjkRanges_);
  fonts_.ui = shareUi ? fonts_.small : loadTtf(options_.sansFontPath, options_.sizes.smallPx * uiScale_, uiCjkRanges_);
  fonts_.sizeScale = scale;
  fonts_.uiScale = uiScale_;
  io.Fonts->Build();
  ImGui_ImplOpenGL3_CreateFontsTexture();
  atlasStats_.width = io.Fonts->TexWidth;
  atlasStats_.height = io.Fonts->TexHeight;
  atlasStats_.bytes = static_cast<std::size_t>(io.Fonts->TexWidth) * static_cast<std::size_t>(io.Fonts->TexHeight) * 4;
  fontHeight_ = framebufferHeight;
  glyphsDirty_ = false;
}

const OverlayFonts& ImGuiLayer::beginFrame(int framebufferWidth, int framebufferHeight) {
  ImGui::SetCurrentContext(context_);
  if (framebufferHeight != fontHeight_ || fonts_.uiScale != uiScale_ || glyphsDirty_) rebuildFonts(framebufferHeight);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(framebufferWidth), static_cast<float>(framebufferHeight));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  io.DeltaTime = 1.0f / 60.0f;  // fixed: frames must not depend on wall time
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  return fonts_;
}

void ImGuiLayer::setUiScale(float scale) { uiScale_ = std::clamp(scale, 0.5f, 2.0f); }

void ImGuiLayer::endFrame() {
  ImGui::SetCurrentContext(context_);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace skewlab::render
