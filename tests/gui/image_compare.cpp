// skewlab_gui_image_compare ACTUAL GOLDEN DIFF: exit 0 when ACTUAL matches GOLDEN (same size, no
// channel off by more than 2, at most 1% of pixels differing at all), else writes DIFF (faded
// actual, differing pixels red) and exits 1 with one line naming both files.
#include "headless/png_writer.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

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
  render::RgbaImage diff = a;
  long long differing = 0;
  int maxDelta = 0;
  const long long total = static_cast<long long>(a.width) * a.height;
  for (long long i = 0; i < total; ++i) {
    int delta = 0;
    for (int c = 0; c < 3; ++c)
      delta = std::max(delta, std::abs(int(a.pixels[std::size_t(4 * i + c)]) - int(g.pixels[std::size_t(4 * i + c)])));
    std::uint8_t* d = &diff.pixels[std::size_t(4 * i)];
    if (delta > 0) {
      ++differing;
      d[0] = 255;
      d[1] = d[2] = static_cast<std::uint8_t>(std::max(0, 160 - 4 * delta));
    } else {
      for (int c = 0; c < 3; ++c) d[c] = static_cast<std::uint8_t>(191 + d[c] / 4);
    }
    maxDelta = std::max(maxDelta, delta);
  }
  if (maxDelta <= 2 && differing * 100 <= total) return 0;
  (void)headless::writePng(argv[3], diff);
  std::fprintf(stderr, "%s differs from %s: %lld of %lld pixels differ, max channel delta %d; diff: %s\n", argv[1],
               argv[2], differing, total, maxDelta, argv[3]);
  return 1;
}
