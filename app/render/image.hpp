#pragma once
// image: an 8-bit RGBA pixel buffer, rows top to bottom (PNG order). Plain data, no I/O.
#include <cstdint>
#include <vector>

namespace skewlab::render {

struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 4, row 0 is the top row
};

}  // namespace skewlab::render
