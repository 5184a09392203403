// png_writer: stb_image_write encode into memory, core's atomic write to disk, stb_image decode.
#include "headless/png_writer.hpp"

#include <skewlab/io/atomic_write.hpp>

#include <stb_image.h>
#include <stb_image_write.h>

namespace skewlab::headless {

void setPngCompressionLevel(int level) { stbi_write_png_compression_level = level; }

std::string encodePng(const render::RgbaImage& image) {
  if (image.width <= 0 || image.height <= 0) return {};
  const std::size_t count = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  if (image.pixels.size() < count * 4) return {};
  std::string rgb(count * 3, '\0');
  for (std::size_t i = 0; i < count; ++i) {
    rgb[3 * i + 0] = static_cast<char>(image.pixels[4 * i + 0]);
    rgb[3 * i + 1] = static_cast<char>(image.pixels[4 * i + 1]);
    rgb[3 * i + 2] = static_cast<char>(image.pixels[4 * i + 2]);
  }
  std::string png;
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
  };
  if (!stbi_write_png_to_func(append, &png, image.width, image.height, 3, rgb.data(), image.width * 3)) return {};
  return png;
}

PngWriteResult writePng(const std::filesystem::path& path, const render::RgbaImage& image) {
  const std::string png = encodePng(image);
  if (png.empty()) return {"cannot encode " + path.string() + " as PNG"};
  const WriteResult written = writeFileAtomically(path, png);
  return {written.error};
}

PngReadResult readPng(const std::filesystem::path& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.string().c_str(), &w, &h, &channels, 4);
  if (data == nullptr) {
    const char* reason = stbi_failure_reason();
    return {{}, "cannot read " + path.string() + ": " + (reason ? reason : "unknown error")};
  }
  PngReadResult out;
  out.image.width = w;
  out.image.height = h;
  out.image.pixels.assign(data, data + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  stbi_image_free(data);
  return out;
}

}  // namespace skewlab::headless
