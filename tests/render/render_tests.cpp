// Golden-image and error-path tests of the headless renderer (label: render).
//
// Goldens live in <repo>/screenshots/<name>.png, one per TEST_CASE named "golden: ...". A frame
// passes when it has the golden's size, no channel differs by more than 2, and at most 1% of pixels
// differ at all (the one comparator, tests/support/golden_image.hpp; on the Mesa these were blessed
// with, frames are byte-identical). A failure writes <name>.actual.png and <name>.diff.png into the
// build directory and names them. SKEWLAB_BLESS=1 blesses instead; every golden, these and
// tests/gui's full-UI ones, is re-blessed by   cmake --build <dir> --target bless-goldens
#include <doctest/doctest.h>

#include "headless/demo_scenes.hpp"
#include "headless/headless_renderer.hpp"
#include "headless/png_writer.hpp"

// tests/support (the render tests' CMakeLists adds no include path for it).
#include "../support/golden_image.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;
using namespace skewlab::headless;
using skewlab::render::RgbaImage;

namespace {

HeadlessRenderer& sharedRenderer() {
  static HeadlessRendererResult created = [] {
    HeadlessOptions options;
    options.quiet = true;
    return HeadlessRenderer::create(options);
  }();
  if (!created.renderer) FAIL("headless renderer unavailable: " << created.error);
  return *created.renderer;
}

bool blessing() {
  const char* v = std::getenv("SKEWLAB_BLESS");
  return v != nullptr && std::string(v) == "1";
}

void checkGoldenImage(const std::string& name, const ImageResult& actual) {
  const fs::path golden = fs::path(SKEWLAB_SCREENSHOTS_DIR) / (name + ".png");
  REQUIRE_MESSAGE(actual, actual.error);

  if (blessing()) {
    const PngWriteResult written = writePng(golden, actual.image);
    REQUIRE_MESSAGE(written, written.error);
    MESSAGE("blessed " << golden.string());
    return;
  }
  const fs::path failures = fs::path(SKEWLAB_TEST_OUTPUT_DIR) / "golden-failures";
  const fs::path actualPath = failures / (name + ".actual.png"), diffPath = failures / (name + ".diff.png");
  std::error_code ec;
  fs::remove(actualPath, ec);
  fs::remove(diffPath, ec);

  const PngReadResult expected = readPng(golden);
  if (!expected.error.empty()) {
    fs::create_directories(failures, ec);
    (void)writePng(actualPath, actual.image);
    FAIL("missing golden " << golden.string() << " (" << expected.error << "); actual frame written to "
                           << actualPath.string() << "; bless with SKEWLAB_BLESS=1");
  }
  const skewlab::test::GoldenComparison c = skewlab::test::compareToGolden(actual.image, expected.image);
  if (!c.passes()) {
    fs::create_directories(failures, ec);
    (void)writePng(actualPath, actual.image);
    if (c.sameSize) (void)writePng(diffPath, c.diff);
    FAIL(name << " differs from " << golden.string() << ": " << c.summary(actual.image, expected.image)
              << "; actual: " << actualPath.string() << (c.sameSize ? "; diff: " + diffPath.string() : std::string()));
  }
}

void checkGolden(AbcView view) {
  checkGoldenImage("abc-" + std::string(abcViewName(view)), sharedRenderer().renderImage(abcPanels(view), 1280, 720));
}

fs::path scratchDir(const std::string& leaf);

// Runs `skewlab render ARGS` (the user-facing command) and compares the PNG it wrote at `produced`.
void checkCommandGolden(const std::string& name, const std::string& args, const std::string& produced) {
  const fs::path dir = scratchDir("cmd-" + name);
  fs::create_directories(dir);
  const std::string command = std::string(SKEWLAB_EXE) + " render --quiet " + args + " >" + (dir / "log.txt").string() + " 2>&1";
  std::string replaced = command;
  for (std::size_t at; (at = replaced.find("{DIR}")) != std::string::npos;) replaced.replace(at, 5, dir.string());
  const int status = std::system(replaced.c_str());
  REQUIRE_MESSAGE(status == 0, "failed: " << replaced);
  std::string producedPath = produced;
  for (std::size_t at; (at = producedPath.find("{DIR}")) != std::string::npos;) producedPath.replace(at, 5, dir.string());
  const PngReadResult image = readPng(producedPath);
  REQUIRE_MESSAGE(image.error.empty(), image.error);
  checkGoldenImage(name, ImageResult{image.image, {}});
}

// A story handout (`skewlab render --story --step N --lang LANG`) against
// screenshots/story-NN-LANG.png. A language's golden is one more TEST_CASE line below; --lang is
// always passed, so the locale of the test machine cannot change the English ones.
void checkStoryGolden(int step, const std::string& lang) {
  char name[32];
  std::snprintf(name, sizeof name, "story-%02d-%s", step, lang.c_str());
  checkCommandGolden(name, "--story --step " + std::to_string(step) + " --lang " + lang + " --output {DIR}/out.png", "{DIR}/out.png");
}

fs::path scratchDir(const std::string& leaf) {
  const fs::path dir = fs::path(SKEWLAB_TEST_OUTPUT_DIR) / "scratch" / leaf;
  std::error_code ec;
  fs::remove_all(dir, ec);
  return dir;
}

}  // namespace

TEST_CASE("golden: abc chain") { checkGolden(AbcView::chain); }
TEST_CASE("golden: abc trs") { checkGolden(AbcView::trs); }
TEST_CASE("golden: abc compare") { checkGolden(AbcView::compare); }
TEST_CASE("golden: skewlab render, abc chain with the trs ghost") {
  checkCommandGolden("abc-chain-ghost-trs", "--scene abc --mode chain --ghost trs --output {DIR}/out.png", "{DIR}/out.png");
}
TEST_CASE("golden: skewlab render, factor-chain lesson midpoint") {
  checkCommandGolden("lesson-factor-chain-mid", "--scene abc --lesson factor-chain --at 2.5 --output {DIR}/out.png",
                     "{DIR}/out.png");
}
TEST_CASE("golden: skewlab render, decompose sweep step at 60 deg (past 45)") {
  // Frame 4 of 0:90:7 is 60 deg: identity snuggle has swapped B's stretch axes, so B is 1 x 2.
  checkCommandGolden("abc-decompose-sweep-60", "--scene abc --mode decompose --ghost trs --sweep B.rotation.z=0:90:7 --out {DIR}",
                     "{DIR}/frame_0004.png");
}
TEST_CASE("golden: skewlab render, six engine policies in a 2x3 compare grid (default 1920x1080)") {
  checkCommandGolden("compare-engines",
                     "--scene abc --compare chain,trs,blender-none,maya-ssc,fbx-rrss,unreal --output {DIR}/out.png",
                     "{DIR}/out.png");
}

TEST_CASE("golden: skewlab render --story, step 2 (the 126\xC2\xB0 skew), English") { checkStoryGolden(2, "en"); }
TEST_CASE("golden: skewlab render --story, step 8 (the axes swap past 45\xC2\xB0), English") { checkStoryGolden(8, "en"); }
TEST_CASE("golden: skewlab render --story, step 2 (the 126\xC2\xB0 skew), Chinese") { checkStoryGolden(2, "zh"); }
TEST_CASE("golden: skewlab render --story, step 8 (the axes swap past 45\xC2\xB0), Chinese") { checkStoryGolden(8, "zh"); }

TEST_CASE("golden: skewlab render --lang zh, factor-chain lesson midpoint, Chinese node names") {
  // Captions, the chain and the bottom lines from strings_zh.def; node names (父节点A, 子节点B, 节点C)
  // are data in CJK: both need the glyphs merged from fonts-wqy-microhei.
  checkCommandGolden("lesson-factor-chain-mid-zh",
                     "--lang zh --scene " + std::string(SKEWLAB_RENDER_DATA_DIR) +
                         "/abc_zh.json --lesson factor-chain --node 子节点B --at 2.5 --output {DIR}/out.png",
                     "{DIR}/out.png");
}

TEST_CASE("rendering the same frame twice is byte-identical") {
  const auto panels = abcPanels(AbcView::compare);
  const ImageResult a = sharedRenderer().renderImage(panels, 640, 360);
  const ImageResult b = sharedRenderer().renderImage(panels, 640, 360);
  REQUIRE(a);
  REQUIRE(b);
  CHECK(a.image.pixels == b.image.pixels);
}

TEST_CASE("bad sizes are one-line errors, not crashes") {
  const auto panels = abcPanels(AbcView::chain);
  for (const auto& size : {std::pair{0, 720}, std::pair{1280, 0}, std::pair{-4, 10}, std::pair{100000, 720}}) {
    // Plain variables, not a structured binding: CAPTURE's lambda cannot capture one in clang 14.
    const int w = size.first, h = size.second;
    CAPTURE(w);
    CAPTURE(h);
    const ImageResult r = sharedRenderer().renderImage(panels, w, h);
    CHECK_FALSE(r);
    CHECK(r.error.find("bad image size") != std::string::npos);
    CHECK(r.error.find('\n') == std::string::npos);
  }
  const fs::path dir = scratchDir("bad-size");
  const HeadlessResult png = sharedRenderer().renderToPng(panels, 0, 0, dir / "x.png");
  CHECK_FALSE(png);
  CHECK_FALSE(fs::exists(dir / "x.png"));
}

TEST_CASE("unwritable destinations are one-line errors and leave no file") {
  const auto panels = abcPanels(AbcView::chain);
  const fs::path dir = scratchDir("unwritable");
  fs::create_directories(dir);
  {  // a parent that is a regular file
    std::FILE* f = std::fopen((dir / "file").c_str(), "w");
    REQUIRE(f != nullptr);
    std::fclose(f);
    const HeadlessResult r = sharedRenderer().renderToPng(panels, 320, 180, dir / "file" / "out.png");
    CHECK_FALSE(r);
    CHECK(r.error.find('\n') == std::string::npos);
  }
  {  // the output is a directory
    const HeadlessResult r = sharedRenderer().renderToPng(panels, 320, 180, dir);
    CHECK_FALSE(r);
  }
  {  // a sequence into /proc
    const HeadlessResult r = sharedRenderer().renderSequence(
        2, [&](int) { return panels; }, 320, 180, "/proc/skewlab-no-such-dir/frames");
    CHECK_FALSE(r);
    CHECK(r.error.find("/proc/skewlab-no-such-dir/frames") != std::string::npos);
  }
}

TEST_CASE("a sequence writes numbered, complete PNGs and no temp files") {
  const fs::path dir = scratchDir("sequence");
  const HeadlessResult r = sharedRenderer().renderSequence(
      5, [](int i) { return abcPanels(AbcView::chain, 20.0f * static_cast<float>(i)); }, 320, 180, dir);
  REQUIRE_MESSAGE(r, r.error);
  CHECK(r.framesWritten == 5);
  int pngs = 0, others = 0;
  for (const auto& entry : fs::directory_iterator(dir)) (entry.path().extension() == ".png" ? pngs : others)++;
  CHECK(pngs == 5);
  CHECK(others == 0);
  for (int i = 0; i < 5; ++i) {
    const PngReadResult back = readPng(dir / sequenceFileName("frame_", i, 5));
    REQUIRE_MESSAGE(back.error.empty(), back.error);
    CHECK(back.image.width == 320);
    CHECK(back.image.height == 180);
  }
  CHECK(sequenceFileName("frame_", 7, 60) == "frame_0007.png");
  CHECK(sequenceFileName("frame_", 7, 20000) == "frame_00007.png");
}

TEST_CASE("a 4K frame renders (sizes scale with the framebuffer height)") {
  // Measured from the pixels: the 3840x2160 frame, shrunk 3x (each 3x3 block averaged), must look
  // like the 1280x720 frame. Were a line width, margin, band or font size fixed in pixels instead of
  // scaled with the height, the shrunk frame's lines would be thinner, its text smaller and its
  // bands (caption, matrices) shorter, and far more pixels would differ.
  const auto panels = abcPanels(AbcView::compare);
  const ImageResult big = sharedRenderer().renderImage(panels, 3840, 2160);
  const ImageResult small = sharedRenderer().renderImage(panels, 1280, 720);
  REQUIRE_MESSAGE(big, big.error);
  REQUIRE_MESSAGE(small, small.error);
  CHECK(big.image.width == 3840);
  REQUIRE(big.image.pixels.size() == std::size_t(3840) * 2160 * 4);
  REQUIRE(small.image.pixels.size() == std::size_t(1280) * 720 * 4);
  long long sumDiff = 0, far = 0;
  for (int y = 0; y < 720; ++y)
    for (int x = 0; x < 1280; ++x)
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int dy = 0; dy < 3; ++dy)
          for (int dx = 0; dx < 3; ++dx)
            sum += big.image.pixels[(static_cast<std::size_t>(3 * y + dy) * 3840 + static_cast<std::size_t>(3 * x + dx)) * 4 + static_cast<std::size_t>(c)];
        const int shrunk = (sum + 4) / 9;
        const int d = std::abs(shrunk - small.image.pixels[(static_cast<std::size_t>(y) * 1280 + static_cast<std::size_t>(x)) * 4 + static_cast<std::size_t>(c)]);
        sumDiff += d;
        far += d > 64 ? 1 : 0;
      }
  const double channels = 1280.0 * 720.0 * 3.0;
  const double meanDiff = static_cast<double>(sumDiff) / channels, farShare = static_cast<double>(far) / channels;
  MESSAGE("4K shrunk 3x vs 720: mean channel difference " << meanDiff << ", share differing by more than 64: " << farShare);
  // Measured on this Mesa: 2.27 and 0.96% as the renderer is; 14.1 and 6.5% with its sizes left at
  // their 720-line pixels (Metrics{1} in drawFrame), fonts still scaled. The limits sit between.
  CHECK(meanDiff < 5.0);
  CHECK(farShare < 0.025);
}
