#include "video_decode.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

namespace synopset::testing {
namespace {

struct Demuxer {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVFrame* frame = av_frame_alloc();
  AVPacket* packet = av_packet_alloc();
  SwsContext* sws = nullptr;
  ~Demuxer() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    avformat_close_input(&format);
  }
};

void check(int rc, const char* what) {
  if (rc < 0)
    throw std::runtime_error(std::string("decode_video: ") + what + " failed (" + std::to_string(rc) + ")");
}

renderer::Image to_rgba(Demuxer& d) {
  const AVFrame* f = d.frame;
  d.sws = sws_getCachedContext(d.sws, f->width, f->height, static_cast<AVPixelFormat>(f->format), f->width,
                               f->height, AV_PIX_FMT_RGBA, SWS_BICUBIC, nullptr, nullptr, nullptr);
  renderer::Image img;
  img.width = f->width;
  img.height = f->height;
  img.rgba.resize(std::size_t(4) * f->width * f->height);
  const int stride = 4 * f->width;
  std::uint8_t* dst[1] = {img.rgba.data() + std::size_t(f->height - 1) * stride};  // bottom-up
  const int dst_stride[1] = {-stride};
  sws_scale(d.sws, f->data, f->linesize, 0, f->height, dst, dst_stride);
  return img;
}

void drain(Demuxer& d, DecodedVideo& out) {
  for (;;) {
    const int rc = avcodec_receive_frame(d.codec, d.frame);
    if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
    check(rc, "avcodec_receive_frame");
    out.frames.push_back(to_rgba(d));
  }
}

}  // namespace

DecodedVideo decode_video(const std::filesystem::path& file) {
  Demuxer d;
  check(avformat_open_input(&d.format, file.c_str(), nullptr, nullptr), "avformat_open_input");
  check(avformat_find_stream_info(d.format, nullptr), "avformat_find_stream_info");
  const AVCodec* decoder = nullptr;
  const int index = av_find_best_stream(d.format, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
  check(index, "av_find_best_stream");
  const AVStream* stream = d.format->streams[index];
  d.codec = avcodec_alloc_context3(decoder);
  check(avcodec_parameters_to_context(d.codec, stream->codecpar), "avcodec_parameters_to_context");
  check(avcodec_open2(d.codec, decoder, nullptr), "avcodec_open2");
  DecodedVideo out;
  out.codec = avcodec_get_name(stream->codecpar->codec_id);
  out.format = d.format->iformat->name;
  out.width = stream->codecpar->width;
  out.height = stream->codecpar->height;
  out.fps = av_q2d(stream->avg_frame_rate);
  out.duration_s = d.format->duration > 0 ? static_cast<double>(d.format->duration) / AV_TIME_BASE : 0.0;
  while (av_read_frame(d.format, d.packet) >= 0) {
    if (d.packet->stream_index == index) check(avcodec_send_packet(d.codec, d.packet), "avcodec_send_packet");
    av_packet_unref(d.packet);
    drain(d, out);
  }
  check(avcodec_send_packet(d.codec, nullptr), "flush");
  drain(d, out);
  return out;
}

namespace {

double psnr_of(double squared_error_sum, std::size_t n) {
  if (squared_error_sum == 0.0) return std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(255.0 * 255.0 / (squared_error_sum / static_cast<double>(n)));
}

void check_sizes(const renderer::Image& a, const renderer::Image& b) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("psnr: different sizes");
}

}  // namespace

double psnr(const renderer::Image& a, const renderer::Image& b) {
  check_sizes(a, b);
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i + 3 < a.rgba.size(); i += 4)
    for (int k = 0; k < 3; ++k, ++n) {
      const double e = double(a.rgba[i + k]) - double(b.rgba[i + k]);
      sum += e * e;
    }
  return psnr_of(sum, n);
}

double psnr_luma(const renderer::Image& a, const renderer::Image& b) {
  check_sizes(a, b);
  const auto luma = [](const std::uint8_t* p) { return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]; };
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i + 3 < a.rgba.size(); i += 4, ++n) {
    const double e = luma(&a.rgba[i]) - luma(&b.rgba[i]);
    sum += e * e;
  }
  return psnr_of(sum, n);
}

}  // namespace synopset::testing
