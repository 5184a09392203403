// skewlab_gui_image_compare ACTUAL GOLDEN DIFF: exit 0 when ACTUAL matches GOLDEN (same size, no
// channel off by more than 2, at most 1% of pixels differing at all: the one comparator,
// tests/support/golden_image.hpp, as the render tests use), else writes DIFF (faded actual,
// differing pixels red) and exits 1 with one line naming both files.
#include "headless/png_writer.hpp"

// tests/support (the GUI tests' CMakeLists adds no include path for it).
#include "../support/golden_image.hpp"

#include <cstdio>

int main(int argc, char** argv) {
  using namespace skewlab;
  if (argc != 4) {
    std::fprintf(stderr, "usage: skewlab_gui_image_compare ACTUAL.png GOLDEN.png DIFF.png\n");
    return 2;
  }
  const headless::PngReadResult actual = headless::readPng(argv[1]);
  const headless::PngReadResult golden = headless::readPng(argv[2]);
  if (!actual.error.empty() || !golden.error.empty()) {
    std::fprintf(stderr, "%s\n", (!actual.error.empty() ? actual.error : golden.error).c_str());
    return 1;
  }
  const auto& a = actual.image;
  const auto& g = golden.image;
  if (a.width != g.width || a.height != g.height) {
    std::fprintf(stderr, "%s is %dx%d but the golden %s is %dx%d\n", argv[1], a.width, a.height, argv[2], g.width, g.height);
    return 1;
  }
  const test::GoldenComparison c = test::compareToGolden(a, g);
  if (c.passes()) return 0;
  (void)headless::writePng(argv[3], c.diff);
  std::fprintf(stderr, "%s differs from %s: %s; diff: %s\n", argv[1], argv[2], c.summary(a, g).c_str(), argv[3]);
  return 1;
}
