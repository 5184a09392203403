// mp4_encoder: RGBA frames -> H.264 (libx264 through libavcodec) in MP4 (libavformat), streamed:
// each add() converts (libswscale, BT.709 limited range, the matrix players assume for HD) and
// encodes one frame, and the muxer writes packets into the temp file as they come. finish() drains
// the encoder, writes the trailer (+faststart: the moov index moved before the media data, so a
// browser can start playing before the whole file arrives) and renames.
// It does NOT scale: an odd width/height is padded by repeating the last column/row (yuv420p
// stores chroma per 2x2 block, so its sizes must be even), or link FFmpeg: ffmpeg_api loads it at
// the first MP4.
#include "encode/sequence_encoder.hpp"

#include "encode/ffmpeg_api.hpp"

#include <cstdio>
#include <cstring>
#include <system_error>
#include <vector>

namespace skewlab::encode {
namespace {

// Loaded by makeMp4Encoder before any encoder exists.
const FfmpegApi& ff() { return *loadFfmpeg().api; }

std::string avError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  ff().av_strerror(code, buf, sizeof buf);
  return buf;
}

class Mp4Encoder final : public SequenceEncoder {
 public:
  Mp4Encoder(std::filesystem::path path, int width, int height, EncodeOptions options)
      : path_(std::move(path)), temp_(tempPathFor(path_)), width_(width), height_(height),
        evenWidth_(width + (width & 1)), evenHeight_(height + (height & 1)), options_(options) {}

  ~Mp4Encoder() override {
    close();
    if (!finished_) std::remove(temp_.c_str());
  }

  std::string open() {
    if (ff().avformat_alloc_output_context2(&format_, nullptr, "mp4", temp_.c_str()) < 0 || !format_)
      return "cannot write " + path_.string() + ": libavformat has no mp4 muxer";
    const AVCodec* codec = ff().avcodec_find_encoder_by_name("libx264");
    if (!codec) return "cannot write " + path_.string() + ": libavcodec was built without libx264";
    stream_ = ff().avformat_new_stream(format_, nullptr);
    codec_ = ff().avcodec_alloc_context3(codec);
    if (!stream_ || !codec_) return "cannot write " + path_.string() + ": out of memory";
    codec_->width = evenWidth_;
    codec_->height = evenHeight_;
    codec_->pix_fmt = AV_PIX_FMT_YUV420P;
    codec_->time_base = AVRational{1, options_.fps};
    codec_->framerate = AVRational{options_.fps, 1};
    codec_->gop_size = options_.fps * 2;
    codec_->color_range = AVCOL_RANGE_MPEG;
    codec_->colorspace = AVCOL_SPC_BT709;
    codec_->color_primaries = AVCOL_PRI_BT709;
    codec_->color_trc = AVCOL_TRC_BT709;
    if (format_->oformat->flags & AVFMT_GLOBALHEADER) codec_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    // High profile at crf 23 ("veryfast" keeps encoding behind rendering; "animation" tunes for
    // flat areas and sharp edges, which is what the renderer draws).
    ff().av_opt_set(codec_->priv_data, "preset", "veryfast", 0);
    ff().av_opt_set(codec_->priv_data, "tune", "animation", 0);
    ff().av_opt_set(codec_->priv_data, "crf", "23", 0);
    if (int e = ff().avcodec_open2(codec_, codec, nullptr); e < 0) return "cannot start H.264 for " + path_.string() + ": " + avError(e);
    if (int e = ff().avcodec_parameters_from_context(stream_->codecpar, codec_); e < 0) return "cannot write " + path_.string() + ": " + avError(e);
    stream_->time_base = codec_->time_base;
    stream_->avg_frame_rate = codec_->framerate;
    if (int e = ff().avio_open(&format_->pb, temp_.c_str(), AVIO_FLAG_WRITE); e < 0)
      return "cannot write " + path_.string() + ": " + avError(e);
    AVDictionary* muxerOptions = nullptr;
    ff().av_dict_set(&muxerOptions, "movflags", "+faststart", 0);
    const int e = ff().avformat_write_header(format_, &muxerOptions);
    ff().av_dict_free(&muxerOptions);
    if (e < 0) return "cannot write " + path_.string() + ": " + avError(e);
    frame_ = ff().av_frame_alloc();
    packet_ = ff().av_packet_alloc();
    if (!frame_ || !packet_) return "cannot write " + path_.string() + ": out of memory";
    frame_->format = codec_->pix_fmt;
    frame_->width = evenWidth_;
    frame_->height = evenHeight_;
    if (int a = ff().av_frame_get_buffer(frame_, 0); a < 0) return "cannot write " + path_.string() + ": " + avError(a);
    scaler_ = ff().sws_getContext(evenWidth_, evenHeight_, AV_PIX_FMT_RGBA, evenWidth_, evenHeight_, AV_PIX_FMT_YUV420P,
                             SWS_POINT | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr, nullptr, nullptr);
    if (!scaler_) return "cannot write " + path_.string() + ": libswscale cannot convert RGBA to yuv420p";
    ff().sws_setColorspaceDetails(scaler_, ff().sws_getCoefficients(SWS_CS_ITU709), 1, ff().sws_getCoefficients(SWS_CS_ITU709), 0, 0,
                             1 << 16, 1 << 16);
    padded_.resize(static_cast<std::size_t>(evenWidth_) * static_cast<std::size_t>(evenHeight_) * 4);
    return {};
  }

  EncodeResult add(const render::RgbaImage& image) override {
    if (!error_.empty()) return {error_};
    if (std::string bad = checkFrameSize(image, width_, height_, pts_, path_); !bad.empty()) return {error_ = bad};
    const std::size_t row = static_cast<std::size_t>(width_) * 4, evenRow = static_cast<std::size_t>(evenWidth_) * 4;
    for (int y = 0; y < evenHeight_; ++y) {
      const std::uint8_t* src = image.pixels.data() + static_cast<std::size_t>(std::min(y, height_ - 1)) * row;
      std::uint8_t* dst = padded_.data() + static_cast<std::size_t>(y) * evenRow;
      std::memcpy(dst, src, row);
      if (evenWidth_ != width_) std::memcpy(dst + row, src + row - 4, 4);
    }
    if (int e = ff().av_frame_make_writable(frame_); e < 0) return {error_ = "cannot encode " + path_.string() + ": " + avError(e)};
    const std::uint8_t* planes[1] = {padded_.data()};
    const int strides[1] = {static_cast<int>(evenRow)};
    ff().sws_scale(scaler_, planes, strides, 0, evenHeight_, frame_->data, frame_->linesize);
    frame_->pts = pts_++;
    return {error_ = send(frame_)};
  }

  EncodeResult finish() override {
    if (!error_.empty()) return {error_};
    if (pts_ == 0) return {error_ = "no frames to write to " + path_.string()};
    if (std::string e = send(nullptr); !e.empty()) return {error_ = e};
    if (int e = ff().av_write_trailer(format_); e < 0) return {error_ = "cannot write " + path_.string() + ": " + avError(e)};
    if (format_->pb->error < 0) return {error_ = "cannot write " + path_.string() + ": " + avError(format_->pb->error)};
    ff().avio_flush(format_->pb);
    if (format_->pb->error < 0) return {error_ = "cannot write " + path_.string() + ": " + avError(format_->pb->error)};
    if (int e = ff().avio_closep(&format_->pb); e < 0) return {error_ = "cannot write " + path_.string() + ": " + avError(e)};
    std::error_code ec;
    std::filesystem::rename(temp_, path_, ec);
    if (ec) return {error_ = "cannot write " + path_.string() + ": rename failed: " + ec.message()};
    finished_ = true;
    return {};
  }

 private:
  // Sends a frame (nullptr: drain) and writes every packet the encoder hands back.
  std::string send(AVFrame* frame) {
    if (int e = ff().avcodec_send_frame(codec_, frame); e < 0) return "cannot encode " + path_.string() + ": " + avError(e);
    for (;;) {
      const int e = ff().avcodec_receive_packet(codec_, packet_);
      if (e == AVERROR(EAGAIN) || e == AVERROR_EOF) return {};
      if (e < 0) return "cannot encode " + path_.string() + ": " + avError(e);
      ff().av_packet_rescale_ts(packet_, codec_->time_base, stream_->time_base);
      packet_->stream_index = stream_->index;
      const int w = ff().av_interleaved_write_frame(format_, packet_);
      if (w < 0) return "cannot write " + path_.string() + ": " + avError(w);
      if (format_->pb->error < 0) return "cannot write " + path_.string() + ": " + avError(format_->pb->error);
    }
  }

  void close() {
    if (scaler_) ff().sws_freeContext(scaler_), scaler_ = nullptr;
    ff().av_packet_free(&packet_);
    ff().av_frame_free(&frame_);
    ff().avcodec_free_context(&codec_);
    if (format_) {
      if (format_->pb) ff().avio_closep(&format_->pb);
      ff().avformat_free_context(format_);
      format_ = nullptr;
    }
  }

  std::filesystem::path path_, temp_;
  int width_, height_, evenWidth_, evenHeight_;
  EncodeOptions options_;
  AVFormatContext* format_ = nullptr;
  AVStream* stream_ = nullptr;
  AVCodecContext* codec_ = nullptr;
  AVFrame* frame_ = nullptr;
  AVPacket* packet_ = nullptr;
  SwsContext* scaler_ = nullptr;
  std::vector<std::uint8_t> padded_;
  std::string error_;
  std::int64_t pts_ = 0;
  bool finished_ = false;
};

}  // namespace

EncoderResult makeMp4Encoder(const std::filesystem::path& path, int width, int height, const EncodeOptions& options) {
  if (width <= 0 || height <= 0) return {nullptr, "cannot write " + path.string() + ": empty frames"};
  if (std::string why = fpsProblem(SequenceFormat::mp4, options.fps); !why.empty())
    return {nullptr, "cannot write " + path.string() + ": " + why};
  const FfmpegLoadResult& loaded = loadFfmpeg();
  if (loaded.api == nullptr) return {nullptr, "cannot write " + path.string() + ": " + loaded.error};
  ff().av_log_set_level(AV_LOG_ERROR);
  auto encoder = std::make_unique<Mp4Encoder>(path, width, height, options);
  if (std::string error = encoder->open(); !error.empty()) return {nullptr, error};
  return {std::move(encoder), {}};
}

}  // namespace skewlab::encode
