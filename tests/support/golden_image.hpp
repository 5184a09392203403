#pragma once
// golden_image: the one golden-image comparator of the test suites (tests/render's doctest
// goldens and tests/gui's scenario tests). It compares two RGBA images and builds the
// diff image; it does NOT read or write files, bless goldens or decide where failures go.
#include "render/image.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace skewlab::test {

/// The README's tolerance: no channel off by more than 2, at most 1% of pixels differing at all.
/// (On the Mesa the goldens were blessed with, frames are byte-identical; the slack absorbs
/// rasteriser rounding across llvmpipe versions.)
inline constexpr int kGoldenMaxChannelDelta = 2;
inline constexpr long long kGoldenMaxDifferingPercent = 1;

/// What compareToGolden found.
struct GoldenComparison {
  bool sameSize = false;
  int maxChannelDelta = 0;          // over R, G, B (alpha is not compared)
  long long differingPixels = 0;    // pixels with any RGB difference
  long long totalPixels = 0;
  render::RgbaImage diff;           // faded actual, differing pixels red (deeper = larger); empty if sizes differ

  /// Within the README's tolerance (and the same size).
  bool passes() const {
    return sameSize && maxChannelDelta <= kGoldenMaxChannelDelta &&
           differingPixels * 100 <= kGoldenMaxDifferingPercent * totalPixels;
  }
  /// One line for a failure message: "N of M pixels differ, max channel delta D" or the two sizes.
  std::string summary(const render::RgbaImage& actual, const render::RgbaImage& golden) const {
    if (!sameSize)
      return "size " + std::to_string(actual.width) + "x" + std::to_string(actual.height) + " vs " +
             std::to_string(golden.width) + "x" + std::to_string(golden.height);
    return std::to_string(differingPixels) + " of " + std::to_string(totalPixels) +
           " pixels differ, max channel delta " + std::to_string(maxChannelDelta);
  }
};

/// Compares `actual` with `golden` pixel by pixel. O(pixels). Different sizes: sameSize false,
/// nothing else computed.
inline GoldenComparison compareToGolden(const render::RgbaImage& actual, const render::RgbaImage& golden) {
  GoldenComparison c;
  c.sameSize = actual.width == golden.width && actual.height == golden.height;
  if (!c.sameSize) return c;
  c.totalPixels = static_cast<long long>(actual.width) * actual.height;
  c.diff = actual;
  for (long long i = 0; i < c.totalPixels; ++i) {
    int delta = 0;
    for (int ch = 0; ch < 3; ++ch)
      delta = std::max(delta, std::abs(int(actual.pixels[std::size_t(4 * i + ch)]) - int(golden.pixels[std::size_t(4 * i + ch)])));
    c.maxChannelDelta = std::max(c.maxChannelDelta, delta);
    std::uint8_t* d = &c.diff.pixels[std::size_t(4 * i)];
    if (delta > 0) {
      ++c.differingPixels;
      d[0] = 255;
      d[1] = d[2] = static_cast<std::uint8_t>(std::max(0, 160 - 8 * delta));
    } else {
      for (int ch = 0; ch < 3; ++ch) d[ch] = static_cast<std::uint8_t>(200 + d[ch] / 5);  // faded context
    }
    d[3] = 255;
  }
  return c;
}

}  // namespace skewlab::test
