#include "video_encoder.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <mutex>
#include <string>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/dict.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace synopset::video {
namespace {

std::string av_error(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

std::string lower_extension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

/// Encoder settings for a codec: the FFmpeg encoder's name and its private options.
struct CodecChoice {
  const char* encoder;
  const char* muxer;
};

CodecChoice choice_for(Codec codec) {
  return codec == Codec::h264 ? CodecChoice{"libx264", "mp4"} : CodecChoice{"libvpx-vp9", "webm"};
}

}  // namespace

Codec codec_for_path(const std::filesystem::path& file) {
  const std::string ext = lower_extension(file);
  if (ext == ".mp4") return Codec::h264;
  if (ext == ".webm") return Codec::vp9;
  throw VideoError(file.string() + ": the output must end in .mp4 (H.264) or .webm (VP9), got '" + ext + "'");
}

struct VideoEncoder::Impl {
  std::filesystem::path file;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  std::int64_t written = 0;
  bool header = false, finished = false;

  ~Impl() {
    if (header && !finished) av_write_trailer(format);  // leaves a playable, if short, file
    if (format && format->pb) avio_closep(&format->pb);
    avformat_free_context(format);
    avcodec_free_context(&codec);
    av_frame_free(&frame);
    av_packet_free(&packet);
    sws_freeContext(sws);
  }

  [[noreturn]] void fail(const std::string& what, int code) const {
    throw VideoError(file.string() + ": " + what + (code < 0 ? ": " + av_error(code) : std::string()));
  }

  void open_codec(Codec c, int width, int height, double fps, int crf) {
    const CodecChoice choice = choice_for(c);
    const AVCodec* encoder = avcodec_find_encoder_by_name(choice.encoder);
    if (!encoder) fail(std::string("FFmpeg has no ") + choice.encoder + " encoder", 0);
    codec = avcodec_alloc_context3(encoder);
    if (!codec) fail("cannot allocate the encoder", AVERROR(ENOMEM));
    const AVRational rate = av_d2q(fps, 100000);
    codec->width = width;
    codec->height = height;
    codec->pix_fmt = AV_PIX_FMT_YUV420P;
    codec->time_base = av_inv_q(rate);
    codec->framerate = rate;
    codec->gop_size = std::max(1, static_cast<int>(std::lround(2.0 * fps)));  // a key frame every 2 s
    codec->color_range = AVCOL_RANGE_MPEG;
    codec->colorspace = AVCOL_SPC_SMPTE170M;  // swscale's default RGB -> YUV matrix
    codec->bit_rate = 0;                      // constant quality
    const std::string crf_text = std::to_string(crf);
    av_opt_set(codec->priv_data, "crf", crf_text.c_str(), 0);
    if (c == Codec::h264) {
      av_opt_set(codec->priv_data, "preset", "medium", 0);
    } else {
      av_opt_set(codec->priv_data, "deadline", "good", 0);
      av_opt_set(codec->priv_data, "cpu-used", "4", 0);
      av_opt_set(codec->priv_data, "row-mt", "1", 0);
    }
    if (format->oformat->flags & AVFMT_GLOBALHEADER) codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    if (const int rc = avcodec_open2(codec, encoder, nullptr); rc < 0)
      fail(std::string("cannot open the ") + choice.encoder + " encoder", rc);
  }

  void open(Codec c, int width, int height, double fps, int crf) {
    const CodecChoice choice = choice_for(c);
    if (const int rc = avformat_alloc_output_context2(&format, nullptr, choice.muxer, file.c_str()); rc < 0)
      fail("cannot make the container", rc);
    open_codec(c, width, height, fps, crf);
    stream = avformat_new_stream(format, nullptr);
    if (!stream) fail("cannot add the video stream", AVERROR(ENOMEM));
    stream->time_base = codec->time_base;
    stream->avg_frame_rate = codec->framerate;
    if (const int rc = avcodec_parameters_from_context(stream->codecpar, codec); rc < 0)
      fail("cannot describe the video stream", rc);
    if (const int rc = avio_open(&format->pb, file.c_str(), AVIO_FLAG_WRITE); rc < 0)
      fail("cannot open for writing", rc);
    AVDictionary* options = nullptr;
    if (c == Codec::h264) av_dict_set(&options, "movflags", "+faststart", 0);  // playable while loading
    const int rc = avformat_write_header(format, &options);
    av_dict_free(&options);
    if (rc < 0) fail("cannot write the container header", rc);
    header = true;
    frame = av_frame_alloc();
    packet = av_packet_alloc();
    if (!frame || !packet) fail("cannot allocate frames", AVERROR(ENOMEM));
    frame->format = codec->pix_fmt;
    frame->width = width;
    frame->height = height;
    if (const int r = av_frame_get_buffer(frame, 0); r < 0) fail("cannot allocate a frame", r);
    sws = sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P, SWS_BICUBIC,
                         nullptr, nullptr, nullptr);
    if (!sws) fail("cannot make the RGBA -> YUV converter", 0);
  }

  /// Sends `f` (null: flush) and writes every packet the encoder has ready.
  void send(AVFrame* f) {
    if (const int rc = avcodec_send_frame(codec, f); rc < 0) fail("the encoder refused a frame", rc);
    for (;;) {
      const int rc = avcodec_receive_packet(codec, packet);
      if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
      if (rc < 0) fail("the encoder failed", rc);
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      const int wrc = av_interleaved_write_frame(format, packet);  // takes the packet's data
      if (wrc < 0) fail("cannot write a packet", wrc);
    }
  }
};

VideoEncoder::VideoEncoder(const std::filesystem::path& file, int width, int height, double fps, int crf)
    : impl_(std::make_unique<Impl>()) {
  static std::once_flag quiet;  // libx264 reports its settings at info level: keep the terminal to ours
  std::call_once(quiet, [] { av_log_set_level(AV_LOG_ERROR); });
  impl_->file = file;
  impl_->open(codec_for_path(file), width, height, fps, crf);
}

VideoEncoder::~VideoEncoder() = default;

void VideoEncoder::write(const renderer::Image& image) {
  Impl& m = *impl_;
  if (image.width != m.codec->width || image.height != m.codec->height)
    m.fail("VideoEncoder::write: a " + std::to_string(image.width) + "x" + std::to_string(image.height) +
               " image for a " + std::to_string(m.codec->width) + "x" + std::to_string(m.codec->height) +
               " video",
           0);
  if (const int rc = av_frame_make_writable(m.frame); rc < 0) m.fail("cannot reuse the frame", rc);
  // Bottom-up rows: start at the last row and step backwards.
  const int stride = 4 * image.width;
  const std::uint8_t* src[1] = {image.rgba.data() + static_cast<std::size_t>(image.height - 1) * stride};
  const int src_stride[1] = {-stride};
  sws_scale(m.sws, src, src_stride, 0, image.height, m.frame->data, m.frame->linesize);
  m.frame->pts = m.written++;
  m.send(m.frame);
}

void VideoEncoder::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  m.send(nullptr);
  if (const int rc = av_write_trailer(m.format); rc < 0) m.fail("cannot finish the file", rc);
  m.finished = true;
  if (const int rc = avio_closep(&m.format->pb); rc < 0) m.fail("cannot close the file", rc);
}

std::int64_t VideoEncoder::frames() const {
  return impl_->written;
}

}  // namespace synopset::video
