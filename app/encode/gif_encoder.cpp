// gif_encoder: RGBA frames -> GIF89a through giflib, streamed: each frame is mapped to the palette,
// cut to its changed rectangle and LZW-coded as it arrives (into memory); finish() fills in the
// global colour table and writes the bytes atomically.
//
// The palette, phase by phase (no dithering anywhere, so a flat fill is one index everywhere and
// an antialiased edge is a ramp of nearest colours):
//   1. frame 0's colour census. If it holds <= kPaletteSize (255) colours, they are the palette, exactly.
//   2. otherwise its kExactColours most frequent colours (the flat fills, background, grid) are
//      kept exactly and the rest are median-cut (Heckbert 1982, "Color image quantization for
//      frame buffer display", boxes split at the weighted median of their longest axis, each box's
//      representative its weighted mean) into the slots left after kReservedSlots;
//   3. later frames: a colour farther than kNewColourDistance2 from every entry takes a free slot,
//      so colours that appear only later (a rectangle turning, a new caption) join the palette.
// Entries never move once assigned, so indices written for frame k stay valid, and the table is
// written last, at its fixed place (byte 13: after "GIF89a" and the logical screen descriptor).
// Inside a frame's changed rectangle, pixels equal to the frame shown before are written as the
// transparent index 255 (disposal "do not dispose" keeps what is under them): long runs of one
// code, which LZW packs far better than the pixels they stand for.
#include "encode/sequence_encoder.hpp"

#include <skewlab/io/atomic_write.hpp>

#include <gif_lib.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <vector>

namespace skewlab::encode {
namespace {

constexpr int kPaletteSize = 255;          // colours; index 255 is "unchanged" (transparent)
constexpr std::uint8_t kUnchanged = 255;
constexpr int kExactColours = 64;
constexpr int kReservedSlots = 32;
constexpr int kNewColourDistance2 = 3 * 6 * 6;  // 6 levels per channel: below what a ramp step shows
constexpr std::size_t kColourTableOffset = 13;

using Rgb = std::uint32_t;  // 0xRRGGBB
constexpr int channel(Rgb c, int i) { return static_cast<int>((c >> (16 - 8 * i)) & 0xFF); }
constexpr Rgb rgb(int r, int g, int b) { return Rgb(r) << 16 | Rgb(g) << 8 | Rgb(b); }

struct Weighted {
  Rgb colour;
  std::uint64_t count;
};

// Phase 2: median cut of `colours` into at most `boxes` representatives.
std::vector<Rgb> medianCut(std::vector<Weighted> colours, int boxes) {
  struct Box {
    std::size_t begin, end;
  };
  std::vector<Box> work{{0, colours.size()}};
  const auto extent = [&](const Box& b, int& axis) {
    int best = -1;
    for (int a = 0; a < 3; ++a) {
      int lo = 255, hi = 0;
      for (std::size_t i = b.begin; i < b.end; ++i) {
        lo = std::min(lo, channel(colours[i].colour, a));
        hi = std::max(hi, channel(colours[i].colour, a));
      }
      if (hi - lo > best) best = hi - lo, axis = a;
    }
    return best;
  };
  while (static_cast<int>(work.size()) < boxes) {
    int pick = -1, pickAxis = 0;
    std::uint64_t pickScore = 0;
    for (std::size_t i = 0; i < work.size(); ++i) {
      if (work[i].end - work[i].begin < 2) continue;
      int axis = 0;
      std::uint64_t weight = 0;
      for (std::size_t j = work[i].begin; j < work[i].end; ++j) weight += colours[j].count;
      const std::uint64_t score = static_cast<std::uint64_t>(extent(work[i], axis)) * weight;
      if (score > pickScore) pickScore = score, pick = static_cast<int>(i), pickAxis = axis;
    }
    if (pick < 0) break;
    Box& b = work[static_cast<std::size_t>(pick)];
    std::sort(colours.begin() + static_cast<std::ptrdiff_t>(b.begin), colours.begin() + static_cast<std::ptrdiff_t>(b.end),
              [&](const Weighted& x, const Weighted& y) { return channel(x.colour, pickAxis) < channel(y.colour, pickAxis); });
    std::uint64_t total = 0, run = 0;
    for (std::size_t j = b.begin; j < b.end; ++j) total += colours[j].count;
    std::size_t split = b.begin + 1;
    for (std::size_t j = b.begin; j + 1 < b.end; ++j) {
      run += colours[j].count;
      split = j + 1;
      if (2 * run >= total) break;
    }
    const Box upper{split, b.end};
    b.end = split;
    work.push_back(upper);
  }
  std::vector<Rgb> out;
  for (const Box& b : work) {
    std::array<std::uint64_t, 3> sum{};
    std::uint64_t weight = 0;
    for (std::size_t j = b.begin; j < b.end; ++j) {
      for (int a = 0; a < 3; ++a) sum[static_cast<std::size_t>(a)] += colours[j].count * static_cast<std::uint64_t>(channel(colours[j].colour, a));
      weight += colours[j].count;
    }
    if (weight == 0) continue;
    out.push_back(rgb(static_cast<int>((sum[0] + weight / 2) / weight), static_cast<int>((sum[1] + weight / 2) / weight),
                      static_cast<int>((sum[2] + weight / 2) / weight)));
  }
  return out;
}

int distance2(Rgb a, Rgb b) {
  int d = 0;
  for (int i = 0; i < 3; ++i) d += (channel(a, i) - channel(b, i)) * (channel(a, i) - channel(b, i));
  return d;
}

class GifEncoder final : public SequenceEncoder {
 public:
  GifEncoder(std::filesystem::path path, int width, int height, EncodeOptions options)
      : path_(std::move(path)), width_(width), height_(height), options_(options) {}
  ~GifEncoder() override {
    if (gif_) EGifCloseFile(gif_, nullptr);
  }

  std::string open() {
    int error = 0;
    gif_ = EGifOpen(&bytes_, &GifEncoder::output, &error);
    if (!gif_) return "cannot start " + path_.string() + ": " + GifErrorString(error);
    EGifSetGifVersion(gif_, true);
    std::vector<GifColorType> placeholder(kPaletteSize + 1, GifColorType{0, 0, 0});
    ColorMapObject* map = GifMakeMapObject(kPaletteSize + 1, placeholder.data());
    const int ok = EGifPutScreenDesc(gif_, width_, height_, 8, 0, map);
    GifFreeMapObject(map);
    if (ok != GIF_OK) return fail("screen descriptor");
    // NETSCAPE2.0 application block: loop count (0 = forever), little-endian.
    const unsigned char loop[3] = {1, static_cast<unsigned char>(options_.loopCount & 0xFF),
                                   static_cast<unsigned char>((options_.loopCount >> 8) & 0xFF)};
    if (EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE) != GIF_OK ||
        EGifPutExtensionBlock(gif_, 11, "NETSCAPE2.0") != GIF_OK || EGifPutExtensionBlock(gif_, 3, loop) != GIF_OK ||
        EGifPutExtensionTrailer(gif_) != GIF_OK)
      return fail("loop block");
    return {};
  }

  EncodeResult add(const render::RgbaImage& frame) override {
    if (!error_.empty()) return {error_};
    if (std::string bad = checkFrameSize(frame, width_, height_, frameCount_, path_); !bad.empty()) return {error_ = bad};
    if (frameCount_ == 0) buildPalette(frame);
    std::vector<std::uint8_t> indices(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_));
    for (std::size_t i = 0; i < indices.size(); ++i)
      indices[i] = indexOf(rgb(frame.pixels[4 * i], frame.pixels[4 * i + 1], frame.pixels[4 * i + 2]));
    if (frameCount_ > 0 && indices == previous_) {
      ++pendingEnd_;  // a repeat: the pending frame is shown longer
    } else {
      if (frameCount_ > 0 && !writePending()) return {error_};
      pendingStart_ = frameCount_;
      pendingEnd_ = frameCount_ + 1;
      changedRect(indices);
      previous_ = std::move(indices);
    }
    ++frameCount_;
    return {};
  }

  EncodeResult finish() override {
    if (!error_.empty()) return {error_};
    if (frameCount_ == 0) return {error_ = "no frames to write to " + path_.string()};
    if (!writePending()) return {error_};
    const int closed = EGifCloseFile(gif_, nullptr);
    gif_ = nullptr;
    if (closed != GIF_OK) return {error_ = "cannot finish " + path_.string()};
    for (std::size_t i = 0; i < palette_.size(); ++i)
      for (int c = 0; c < 3; ++c) bytes_[kColourTableOffset + 3 * i + static_cast<std::size_t>(c)] = static_cast<char>(channel(palette_[i], c));
    const WriteResult written = writeFileAtomically(path_, bytes_);
    if (!written) error_ = written.error;
    return {error_};
  }

 private:
  static int output(GifFileType* gif, const GifByteType* data, int size) {
    static_cast<std::string*>(gif->UserData)->append(reinterpret_cast<const char*>(data), static_cast<std::size_t>(size));
    return size;
  }

  std::string fail(const char* what) {
    return "cannot encode " + path_.string() + " (" + what + "): " + GifErrorString(gif_->Error);
  }

  // Phases 1 and 2 (see the file comment).
  void buildPalette(const render::RgbaImage& frame) {
    std::unordered_map<Rgb, std::uint64_t> census;
    const std::size_t n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    for (std::size_t i = 0; i < n; ++i) ++census[rgb(frame.pixels[4 * i], frame.pixels[4 * i + 1], frame.pixels[4 * i + 2])];
    std::vector<Weighted> colours;
    colours.reserve(census.size());
    for (const auto& [c, k] : census) colours.push_back({c, k});
    std::sort(colours.begin(), colours.end(), [](const Weighted& a, const Weighted& b) {
      return a.count != b.count ? a.count > b.count : a.colour < b.colour;
    });
    if (colours.size() <= kPaletteSize) {
      for (const Weighted& w : colours) palette_.push_back(w.colour);
    } else {
      for (int i = 0; i < kExactColours; ++i) palette_.push_back(colours[static_cast<std::size_t>(i)].colour);
      std::vector<Weighted> rest(colours.begin() + kExactColours, colours.end());
      for (Rgb c : medianCut(std::move(rest), kPaletteSize - kExactColours - kReservedSlots)) palette_.push_back(c);
    }
    for (std::size_t i = 0; i < palette_.size(); ++i) cache_[palette_[i]] = static_cast<std::uint8_t>(i);
  }

  // Phase 3: nearest entry, or a new one while slots are free.
  std::uint8_t indexOf(Rgb c) {
    if (const auto it = cache_.find(c); it != cache_.end()) return it->second;
    std::size_t best = 0;
    int bestD = 1 << 30;
    for (std::size_t i = 0; i < palette_.size(); ++i)
      if (const int d = distance2(c, palette_[i]); d < bestD) bestD = d, best = i;
    if (bestD > kNewColourDistance2 && palette_.size() < kPaletteSize) {
      best = palette_.size();
      palette_.push_back(c);
    }
    return cache_[c] = static_cast<std::uint8_t>(best);
  }

  // The pending frame's rectangle: where `indices` differs from the frame shown before it.
  void changedRect(const std::vector<std::uint8_t>& indices) {
    int x0 = 0, y0 = 0, x1 = width_ - 1, y1 = height_ - 1;
    if (!previous_.empty()) {
      x0 = width_, y0 = height_, x1 = -1, y1 = -1;
      for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
          const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
          if (indices[i] == previous_[i]) continue;
          x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
    }
    rect_ = {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
    transparent_ = !previous_.empty();
    pending_.clear();
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
        pending_.push_back(transparent_ && indices[i] == previous_[i] ? kUnchanged : indices[i]);
      }
  }

  bool writePending() {
    int delay = 0;
    for (int i = pendingStart_; i < pendingEnd_; ++i) delay += gifDelayCs(i, options_.fps);
    GraphicsControlBlock gcb{};
    gcb.DisposalMode = DISPOSE_DO_NOT;
    gcb.UserInputFlag = false;
    gcb.DelayTime = delay;
    gcb.TransparentColor = transparent_ ? kUnchanged : NO_TRANSPARENT_COLOR;
    GifByteType extension[4];
    const std::size_t length = EGifGCBToExtension(&gcb, extension);
    if (EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(length), extension) != GIF_OK) {
      error_ = fail("frame delay");
      return false;
    }
    if (EGifPutImageDesc(gif_, rect_[0], rect_[1], rect_[2], rect_[3], false, nullptr) != GIF_OK) {
      error_ = fail("frame header");
      return false;
    }
    for (int y = 0; y < rect_[3]; ++y)
      if (EGifPutLine(gif_, pending_.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(rect_[2]), rect_[2]) != GIF_OK) {
        error_ = fail("frame pixels");
        return false;
      }
    return true;
  }

  std::filesystem::path path_;
  int width_, height_;
  EncodeOptions options_;
  GifFileType* gif_ = nullptr;
  std::string bytes_;
  std::string error_;
  std::vector<Rgb> palette_;
  std::unordered_map<Rgb, std::uint8_t> cache_;
  std::vector<std::uint8_t> previous_, pending_;
  std::array<int, 4> rect_{};
  bool transparent_ = false;  // the pending frame marks unchanged pixels (every frame but the first)
  int pendingStart_ = 0, pendingEnd_ = 0, frameCount_ = 0;
};

}  // namespace

EncoderResult makeGifEncoder(const std::filesystem::path& path, int width, int height, const EncodeOptions& options) {
  if (width <= 0 || height <= 0 || width > 65535 || height > 65535)
    return {nullptr, "cannot write " + path.string() + ": a GIF is 1 to 65535 pixels wide and high"};
  if (std::string why = fpsProblem(SequenceFormat::gif, options.fps); !why.empty())
    return {nullptr, "cannot write " + path.string() + ": " + why};
  auto encoder = std::make_unique<GifEncoder>(path, width, height, options);
  if (std::string error = encoder->open(); !error.empty()) return {nullptr, error};
  return {std::move(encoder), {}};
}

}  // namespace skewlab::encode
