// The view's words (label: render): the one factor-chain caption builder that the app and
// `skewlab render` share, and the catalogue phrases (text/phrase.hpp) the render rows are filled by.
#include <doctest/doctest.h>

#include "render/describe_scene.hpp"
#include "render/factor_chain_caption.hpp"
#include "render/renderer.hpp"
#include "text/catalogue.hpp"
#include "text/number_format.hpp"
#include "text/phrase.hpp"

#include <skewlab/diagnostics.hpp>
#include <skewlab/factor_chain.hpp>
#include <skewlab/scene.hpp>

#include <string>
#include <string_view>

using namespace skewlab;

namespace {
std::size_t count(const std::string& haystack, std::string_view needle) {
  std::size_t n = 0;
  for (std::size_t at = haystack.find(needle); at != std::string::npos; at = haystack.find(needle, at + needle.size())) ++n;
  return n;
}
}  // namespace

TEST_CASE("factor-chain line: every formula of core's chain once, in order, the current one bracketed") {
  for (int current = 0; current <= kFactorChainSteps; ++current) {
    CAPTURE(current);
    const std::string line = render::factorChainLine(current);
    CHECK(count(line, "\xE2\x86\x92") == static_cast<std::size_t>(kFactorChainSteps));  // one arrow between neighbours
    CHECK(count(line, "[ ") == 1);
    const std::string bracketed = "[ " + std::string(kFactorChainFormulas[static_cast<std::size_t>(current)]) + " ]";
    CHECK(line.find(bracketed) != std::string::npos);
    std::size_t at = 0;
    for (const std::string_view formula : kFactorChainFormulas) {
      const std::size_t found = line.find(formula, at);
      REQUIRE(found != std::string::npos);
      at = found + formula.size();
    }
  }
  // Out of range clamps to the ends.
  CHECK(render::factorChainLine(-3) == render::factorChainLine(0));
  CHECK(render::factorChainLine(kFactorChainSteps + 4) == render::factorChainLine(kFactorChainSteps));
}

TEST_CASE("factor-chain texts: the forms screenshots/lesson-factor-chain-mid.png shows") {
  CHECK(render::factorChainLine(3) ==
        "I  \xE2\x86\x92  U\xE1\xB5\x80  \xE2\x86\x92  K\xC2\xB7U\xE1\xB5\x80  \xE2\x86\x92  [ U\xC2\xB7K\xC2\xB7U\xE1\xB5\x80 = S ]  "
        "\xE2\x86\x92  Q\xC2\xB7S = X  \xE2\x86\x92  T\xC2\xB7X = M");
  CHECK(render::factorChainCaption("B", 3) == "factor chain of B  \xC2\xB7  step 3/5: U\xC2\xB7K\xC2\xB7U\xE1\xB5\x80 = S");
}

TEST_CASE("factor-chain caption: the step count is core's, the step is clamped") {
  const std::string steps = "/" + std::to_string(kFactorChainSteps) + ": ";
  for (int step = 0; step <= kFactorChainSteps; ++step) {
    const std::string caption = render::factorChainCaption("N7", step);
    CHECK(caption.find("N7") != std::string::npos);
    CHECK(caption.find("step " + std::to_string(step) + steps) != std::string::npos);
    CHECK(caption.size() >= kFactorChainFormulas[static_cast<std::size_t>(step)].size());
    CHECK(caption.ends_with(kFactorChainFormulas[static_cast<std::size_t>(step)]));
  }
  CHECK(render::factorChainCaption("B", 99) == render::factorChainCaption("B", kFactorChainSteps));
}

TEST_CASE("phrase: placeholders in order, by position, and %%") {
  const std::string_view two[] = {"a", "bc"};
  CHECK(text::fillPlaceholders("%s and %s", two) == "a and bc");
  CHECK(text::fillPlaceholders("%2$s before %1$s", two) == "bc before a");
  CHECK(text::fillPlaceholders("100%% of %s", two) == "100% of a");
  CHECK(text::fillPlaceholders("%s %s %s", two) == "a bc ");  // a missing argument prints as nothing
  CHECK(text::fillPlaceholders("%d stays, 5%", two) == "%d stays, 5%");
  CHECK(text::phrase(text::TextId::render_caption_policy, "chain") == "policy: chain");
  CHECK(text::phrase(text::TextId::render_factor_chain_factors, "(1)", "+1", "(0)", "50") ==
        "k = (1)   f = +1   t = (0)   step 50% done");
}

TEST_CASE("catalogue: the render rows use only the placeholders phrase() fills") {
  int renderRows = 0;
  for (const text::CatalogueRow& row : text::catalogueRows()) {
    if (!row.key.starts_with("render_")) continue;
    ++renderRows;
    CAPTURE(row.key);
    for (std::size_t i = 0; i < row.en.size(); ++i) {
      if (row.en[i] != '%') continue;
      REQUIRE(i + 1 < row.en.size());
      const char next = row.en[i + 1];
      const bool positional = next >= '1' && next <= '9' && i + 3 < row.en.size() && row.en[i + 2] == '$' && row.en[i + 3] == 's';
      CHECK((next == 's' || next == '%' || positional));
      i += next == '%' ? 1 : 0;
    }
  }
  CHECK(renderRows > 0);
}

TEST_CASE("panel grid: one row up to 3 panels (today's layout), 2x3 for 6, and the panels tile the area") {
  CHECK(render::panelGrid(1).rows == 1);
  CHECK(render::panelGrid(3).rows == 1);
  CHECK(render::panelGrid(3).columns == 3);
  CHECK(render::panelGrid(4).rows == 2);
  CHECK(render::panelGrid(4).columns == 2);
  CHECK(render::panelGrid(6).rows == 2);
  CHECK(render::panelGrid(6).columns == 3);
  CHECK(render::panelGrid(15).rows == 3);
  CHECK(render::panelGrid(15).columns == 5);
  for (int count = 1; count <= 16; ++count) {
    CAPTURE(count);
    const render::PanelGrid g = render::panelGrid(count);
    CHECK(g.rows * g.columns >= count);
    CHECK((g.rows - 1) * g.columns < count);  // no empty row
    const render::Viewport area{7, 11, 1921, 1079};
    long long covered = 0;
    for (int i = 0; i < g.rows * g.columns; ++i) {
      const render::Viewport v = render::panelViewport(g, i, area);
      CHECK(v.x >= area.x);
      CHECK(v.y >= area.y);
      CHECK(v.x + v.width <= area.x + area.width);
      CHECK(v.y + v.height <= area.y + area.height);
      covered += static_cast<long long>(v.width) * v.height;
    }
    CHECK(covered == static_cast<long long>(area.width) * area.height);
  }
  // <= 3 panels: exactly the old side-by-side split, x0 = W * i / count over the full height.
  for (int i = 0; i < 3; ++i) {
    const render::Viewport v = render::panelViewport(render::panelGrid(3), i, {0, 0, 1280, 720});
    CHECK(v.x == 1280 * i / 3);
    CHECK(v.width == 1280 * (i + 1) / 3 - 1280 * i / 3);
    CHECK(v.height == 720);
  }
}

TEST_CASE("compare grid caption: the policy's engine and setting from core, B's angle from diagnoseBasis") {
  const Scene abc = *makePreset("abc");
  const WorldMatrices<float> world = evaluateWorld(abc.hierarchy, "blender-none");
  const std::string caption = render::comparePanelCaption(abc.hierarchy, world, "blender-none", {});
  const PolicyInfo* info = findPolicyInfo("blender-none");
  REQUIRE(info != nullptr);
  CHECK(caption.find(std::string(info->family)) != std::string::npos);
  CHECK(caption.find(std::string(info->setting)) != std::string::npos);
  const float angle = diagnoseBasis(world.world[1]).angleXYDeg;
  CHECK_MESSAGE(caption.find("B \xE2\x88\xA0xy " + text::phrase(text::TextId::render_angle_value,
                                                                  text::printNumber("%.1f", angle))) != std::string::npos,
                caption);
  // Under chain B is skewed: its angle is not 90.
  const WorldMatrices<float> chain = evaluateWorld(abc.hierarchy, "chain");
  const std::string chainCaption = render::comparePanelCaption(abc.hierarchy, chain, "chain", {});
  CHECK(chainCaption.find("90.0") == std::string::npos);
}
