// sequence_encoder: the format table, GIF delays and temp names shared by both encoders.
#include "encode/sequence_encoder.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>

namespace skewlab::encode {

std::optional<SequenceFormat> formatForPath(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".gif") return SequenceFormat::gif;
  if (ext == ".mp4") return SequenceFormat::mp4;
  return std::nullopt;
}

EncoderResult makeEncoder(SequenceFormat format, const std::filesystem::path& path, int width, int height,
                          const EncodeOptions& options) {
  return format == SequenceFormat::gif ? makeGifEncoder(path, width, height, options)
                                       : makeMp4Encoder(path, width, height, options);
}

std::string fpsProblem(SequenceFormat format, int fps) {
  const FpsRange r = fpsRange(format);
  if (fps >= r.min && fps <= r.max) return {};
  const std::string range = std::to_string(r.min) + " to " + std::to_string(r.max);
  return "--fps " + std::to_string(fps) + ": " +
         (format == SequenceFormat::gif ? "a GIF takes " + range + " (its delays are 1/100 s, and browsers slow shorter ones)"
                                        : "an MP4 takes " + range);
}

int gifDelayCs(int index, int fps) {
  const auto start = [fps](int i) { return std::llround(100.0 * i / fps); };
  return static_cast<int>(start(index + 1) - start(index));
}

std::string checkFrameSize(const render::RgbaImage& frame, int width, int height, long long index,
                           const std::filesystem::path& path) {
  if (frame.width == width && frame.height == height &&
      frame.pixels.size() >= static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4)
    return {};
  return "frame " + std::to_string(index) + " of " + path.string() + " is " + std::to_string(frame.width) + "x" +
         std::to_string(frame.height) + ", not " + std::to_string(width) + "x" + std::to_string(height);
}

std::filesystem::path tempPathFor(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  return target.string() + ".tmp-" + std::to_string(::getpid()) + "-enc" + std::to_string(counter++);
}

}  // namespace skewlab::encode
