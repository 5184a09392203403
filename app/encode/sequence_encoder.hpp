#pragma once
// sequence_encoder: an ordered stream of equal-size RGBA frames -> one animated file (GIF or MP4).
//
// It does: encode frame by frame as frames arrive (the caller may feed it from a render loop or a
// queue), write to a temp name beside the target and rename it over the target in finish(), so a
// failure at any point (a full disk, a killed process) never leaves a file under the final name.
// It does NOT: render, create directories, run threads (headless_renderer.cpp's pipeline does), or
// resize frames (an MP4 of odd size is padded by one row/column, see makeMp4Encoder).
//
// Why its own folder (app/encode, library skewlab_encode): it needs only pixels
// (render/image.hpp, plain data), not GL or OSMesa, and it is the only code that links giflib and
// FFmpeg; the GUI can export with it later without pulling in app/headless.
#include "render/image.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace skewlab::encode {

enum class SequenceFormat { gif, mp4 };

/// The animated format `path`'s extension names (".gif", ".mp4", any case), or nullopt.
std::optional<SequenceFormat> formatForPath(const std::filesystem::path& path);

/// The frame rates an encoder takes: the one home of these limits (the encoders refuse others; the
/// command lines check them before rendering and print them in --help).
struct FpsRange {
  int min, max;
};
/// A GIF's delays are in 1/100 s and browsers slow frames shorter than 2/100 s (see gifDelayCs).
inline constexpr FpsRange kGifFps{1, 50};
inline constexpr FpsRange kMp4Fps{1, 120};
/// Every format's rates together: what `--fps N` accepts before the format is known.
inline constexpr FpsRange kAnyFps{kGifFps.min < kMp4Fps.min ? kGifFps.min : kMp4Fps.min,
                                  kGifFps.max > kMp4Fps.max ? kGifFps.max : kMp4Fps.max};
constexpr FpsRange fpsRange(SequenceFormat format) { return format == SequenceFormat::gif ? kGifFps : kMp4Fps; }

/// Empty when `format` takes `fps` frames per second, else one usage clause (CLI English):
/// "--fps 60: a GIF takes 1 to 50 (its delays are 1/100 s, and browsers slow shorter ones)".
std::string fpsProblem(SequenceFormat format, int fps);

struct EncodeOptions {
  int fps = 30;       // frames per second, fpsRange(format) (a GIF's delays are in 1/100 s: see gifDelayCs)
  int loopCount = 0;  // GIF: times the animation plays, 0 = forever (MP4 has no such field)
};

/// Outcome of one encoder call: empty on success, else one line naming the file.
struct EncodeResult {
  std::string error;
  explicit operator bool() const { return error.empty(); }
};

class SequenceEncoder {
 public:
  virtual ~SequenceEncoder() = default;  // unfinished: the temp file is removed
  /// Appends one frame (width x height as created). After an error every call fails.
  virtual EncodeResult add(const render::RgbaImage& frame) = 0;
  /// Flushes, closes and renames the temp file to the target. Call once, after the last add().
  virtual EncodeResult finish() = 0;
};

struct EncoderResult {
  std::unique_ptr<SequenceEncoder> encoder;
  std::string error;
};

/// GIF89a through giflib: one global palette (see gif_encoder.cpp for how it is built), no
/// dithering, exact cumulative delays, a NETSCAPE loop block, a run of identical frames stored
/// once with the summed delay, and each other frame stored as the rectangle that changed.
EncoderResult makeGifEncoder(const std::filesystem::path& path, int width, int height, const EncodeOptions& options);

/// MP4 (H.264 through libavcodec's libx264, yuv420p, BT.709, +faststart) through libavformat.
/// yuv420p needs even sizes: an odd width or height is padded by repeating the last column/row.
EncoderResult makeMp4Encoder(const std::filesystem::path& path, int width, int height, const EncodeOptions& options);

EncoderResult makeEncoder(SequenceFormat format, const std::filesystem::path& path, int width, int height,
                          const EncodeOptions& options);

/// Delay of frame `index` in 1/100 s so that frame i starts at round(100 i / fps): delays sum
/// exactly to the sequence's length (30 fps: 3, 3, 4, 3, 3, 4, ...).
int gifDelayCs(int index, int fps);

/// One line if `frame` is not a width x height RGBA image (frame `index` of `path`), else empty.
std::string checkFrameSize(const render::RgbaImage& frame, int width, int height, long long index,
                           const std::filesystem::path& path);

/// The temp name a writer uses beside `target` (`target.tmp-<pid>-<n>`), unique per process.
std::filesystem::path tempPathFor(const std::filesystem::path& target);

}  // namespace skewlab::encode
