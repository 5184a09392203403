#pragma once
// ffmpeg_api: the FFmpeg functions mp4_encoder calls, resolved at the first MP4 from Debian's
// libavcodec, libavformat, libavutil and libswscale (dlopen by the sonames of the headers it was
// built with), so that a `skewlab` run that writes no MP4 does not load FFmpeg and the ~80 libraries
// it pulls in (codecs, image formats, network) at start-up.
// It does NOT wrap or change any call: each member is the library's own function.
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <string>

namespace skewlab::encode {

// X(library, function): every function mp4_encoder.cpp uses, with the library that defines it.
#define SKEWLAB_FFMPEG_FUNCTIONS(X)                                                                     \
  X(avutil, av_strerror) X(avutil, av_opt_set) X(avutil, av_dict_set) X(avutil, av_dict_free)          \
  X(avutil, av_frame_alloc) X(avutil, av_frame_get_buffer) X(avutil, av_frame_make_writable)           \
  X(avutil, av_frame_free) X(avutil, av_log_set_level)                                                 \
  X(avcodec, avcodec_find_encoder_by_name) X(avcodec, avcodec_alloc_context3) X(avcodec, avcodec_open2) \
  X(avcodec, avcodec_parameters_from_context) X(avcodec, av_packet_alloc) X(avcodec, avcodec_send_frame) \
  X(avcodec, avcodec_receive_packet) X(avcodec, av_packet_rescale_ts) X(avcodec, av_packet_free)        \
  X(avcodec, avcodec_free_context)                                                                     \
  X(avformat, avformat_alloc_output_context2) X(avformat, avformat_new_stream) X(avformat, avio_open)   \
  X(avformat, avformat_write_header) X(avformat, av_write_trailer) X(avformat, avio_flush)              \
  X(avformat, avio_closep) X(avformat, av_interleaved_write_frame) X(avformat, avformat_free_context)   \
  X(swscale, sws_getContext) X(swscale, sws_setColorspaceDetails) X(swscale, sws_getCoefficients)       \
  X(swscale, sws_scale) X(swscale, sws_freeContext)

struct FfmpegApi {
#define SKEWLAB_FFMPEG_MEMBER(library, name) decltype(&::name) name = nullptr;
  SKEWLAB_FFMPEG_FUNCTIONS(SKEWLAB_FFMPEG_MEMBER)
#undef SKEWLAB_FFMPEG_MEMBER
};

/// The functions, loaded once per process (thread-safe). On failure `api` is null and `error` says
/// which library or function is missing, in one line.
struct FfmpegLoadResult {
  const FfmpegApi* api = nullptr;
  std::string error;
};
const FfmpegLoadResult& loadFfmpeg();

}  // namespace skewlab::encode
