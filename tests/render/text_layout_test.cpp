// text_layout: the rules that keep the view's text readable (render/text_layout.hpp), checked
// with DejaVu Sans Mono's metrics (every glyph advances 0.602 em), no GL.
#include "render/text_layout.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

using namespace skewlab::render;

namespace {

// DejaVu Sans Mono: 1233 of 2048 units per glyph; UTF-8 continuation bytes add nothing.
float monoWidth(std::string_view text, float size) {
  const auto glyphs = std::count_if(text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; });
  return static_cast<float>(glyphs) * size * (1233.0f / 2048.0f);
}

// The abc scene's matrices band as describe_scene writes it, and its compact form.
const std::vector<std::string> kAbcLines = {
    "A  x=( 2.00, 0.00)  y=( 0.00, 1.00)  \xE2\x88\xA0xy= 90.0\xC2\xB0  det= 2.00",
    "B  x=( 1.58, 0.62)  y=(-1.23, 0.79)  \xE2\x88\xA0xy=126.0\xC2\xB0  det= 2.00",
    "C  x=( 1.00, 0.00)  y=( 0.00, 1.00)  \xE2\x88\xA0xy= 90.0\xC2\xB0  det= 1.00"};
const std::vector<std::string> kAbcCompact = {"A  \xE2\x88\xA0xy= 90.0\xC2\xB0  det= 2.00",
                                              "B  \xE2\x88\xA0xy=126.0\xC2\xB0  det= 2.00",
                                              "C  \xE2\x88\xA0xy= 90.0\xC2\xB0  det= 1.00"};

// The renderer's numbers at a frame of height H: 18 px preferred, 15 px minimum (x H / 720).
TextFitRequest bandRequest(float widthPx, float heightPx, float scale, const std::vector<std::string>& lines,
                           const std::vector<std::string>& compact = {}) {
  TextFitRequest r;
  r.lines = lines;
  r.compactLines = compact;
  r.widthPx = widthPx;
  r.maxHeightPx = heightPx;
  r.preferredPx = 18.0f * scale;
  r.minimumPx = 15.0f * scale;
  return r;
}

}  // namespace

TEST_CASE("text that fits is drawn at the preferred size, unchanged") {
  const FittedText f = fitText(bandRequest(1000.0f, 300.0f, 1.0f, kAbcLines), monoWidth);
  CHECK(f.sizePx == 18.0f);
  CHECK(f.lines == kAbcLines);
  CHECK_FALSE(f.compact);
  CHECK(f.dropped == 0);
}

TEST_CASE("a little too wide: smaller, down to the minimum") {
  const float natural = monoWidth(kAbcLines[1], 18.0f);
  const FittedText f = fitText(bandRequest(0.9f * natural, 300.0f, 1.0f, kAbcLines, kAbcCompact), monoWidth);
  CHECK(f.sizePx == doctest::Approx(0.9f * 18.0f));
  CHECK(f.lines == kAbcLines);
}

TEST_CASE("a split-view panel never shrinks the matrices below 15 px at 720 lines") {
  // Half of the view between the app's side panels, at 960x540, 1280x720 and 1920x1080, and
  // panels narrower still; the old rule (shrink until it fits) went down to 7 px here.
  for (const float frameHeight : {540.0f, 720.0f, 1080.0f}) {
    const float s = frameHeight / 720.0f;
    for (float panel = 150.0f; panel <= 700.0f; panel += 25.0f) {
      const float width = panel * s - 40.0f * s;  // minus the band's padding
      for (const bool compact : {true, false}) {
        CAPTURE(frameHeight);
        CAPTURE(panel);
        CAPTURE(compact);
        const float height = 0.4f * 650.0f * s;
        const FittedText f = fitText(bandRequest(width, height, s, kAbcLines, compact ? kAbcCompact : std::vector<std::string>{}), monoWidth);
        CHECK(f.sizePx >= 15.0f * s - 1e-3f);
        CHECK(f.sizePx <= 18.0f * s + 1e-3f);
        CHECK(static_cast<float>(f.lines.size()) * f.lineHeightPx <= height);
        if (compact) CHECK(f.dropped == 0);  // three short lines always have the room
        for (const std::string& line : f.lines) {
          // Every line fits, unless it is one unbreakable word.
          if (line.find(' ', line.find_first_not_of(' ')) != std::string::npos) CHECK(monoWidth(line, f.sizePx) <= width + 0.01f);
        }
      }
    }
  }
}

TEST_CASE("too wide even at the minimum: the compact lines, at the largest size that fits") {
  const float width = monoWidth(kAbcCompact[1], 16.0f);
  const FittedText f = fitText(bandRequest(width, 300.0f, 1.0f, kAbcLines, kAbcCompact), monoWidth);
  CHECK(f.compact);
  CHECK(f.sizePx == doctest::Approx(16.0f));
  CHECK(f.lines == kAbcCompact);
}

TEST_CASE("without a compact form, lines wrap at field separators with a two-space indent") {
  const float width = monoWidth("A  x=( 2.00, 0.00)  y=( 0.00, 1.00)", 15.0f);
  const FittedText f = fitText(bandRequest(width, 300.0f, 1.0f, kAbcLines), monoWidth);
  CHECK(f.sizePx == 15.0f);
  CHECK(f.wrapped == 3);
  REQUIRE(f.lines.size() == 6);
  CHECK(f.lines[0] == "A  x=( 2.00, 0.00)  y=( 0.00, 1.00)");
  CHECK(f.lines[1] == "  \xE2\x88\xA0xy= 90.0\xC2\xB0  det= 2.00");
  CHECK(f.lines[2].rfind("B  x=( 1.58, 0.62)", 0) == 0);
}

TEST_CASE("a connector (an arrow, a dot) stays at the end of the line before it") {
  const std::string chain = "[I]  \xE2\x86\x92  U\xE1\xB5\x80  \xE2\x86\x92  K\xC2\xB7U\xE1\xB5\x80  \xE2\x86\x92  S";
  const auto lines = wrapLine(chain, monoWidth("[I]  \xE2\x86\x92  U\xE1\xB5\x80  \xE2\x86\x92", 13.0f), 13.0f, monoWidth);
  REQUIRE(lines.size() == 2);
  CHECK(lines[0] == "[I]  \xE2\x86\x92  U\xE1\xB5\x80  \xE2\x86\x92");
  CHECK(lines[1] == "  K\xC2\xB7U\xE1\xB5\x80  \xE2\x86\x92  S");
}

TEST_CASE("a field too wide on its own breaks at single spaces") {
  const auto lines = wrapLine("abc  \xC2\xB7  policy: decompose-temporal", monoWidth("  decompose-temporal", 20.0f), 20.0f, monoWidth);
  REQUIRE(lines.size() == 2);
  CHECK(lines[0] == "abc  \xC2\xB7  policy:");
  CHECK(lines[1] == "  decompose-temporal");
}

TEST_CASE("lines the height cannot hold are left out, the emphasised one last, and counted") {
  std::vector<std::string> many;
  for (int i = 0; i < 12; ++i) many.push_back("N" + std::to_string(i) + "  \xE2\x88\xA0xy= 90.0\xC2\xB0  det= 1.00");
  TextFitRequest r = bandRequest(1000.0f, 5.0f * 18.0f + 2.0f, 1.0f, many);
  r.emphasised = 9;
  const FittedText f = fitText(r, monoWidth);
  CHECK(f.sizePx == 15.0f);  // first smaller, down to the minimum
  CHECK(f.lineHeightPx == 18.0f);
  REQUIRE(f.lines.size() == 5);  // four lines and the note fill 5 x 18 px
  CHECK(f.dropped == 8);
  CHECK(f.lines[3] == many[9]);
  CHECK(f.lines[0] == many[0]);  // the first three, then the emphasised one, in their order
  CHECK(f.lines.back() == "(+8 more)");
}

TEST_CASE("one line is always kept, however little room") {
  const FittedText f = fitText(bandRequest(1000.0f, 1.0f, 1.0f, kAbcLines), monoWidth);
  CHECK(f.lines.size() == 2);  // the first line and the note
  CHECK(f.dropped == 2);
}
