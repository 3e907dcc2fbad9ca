// An MP4 read back with libavformat, independently of render/video_encoder: what its video stream
// says of itself, and how many packets it really holds. Tests link libav themselves.
#pragma once

#include <cstdint>
#include <string>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

namespace tiltwing {
namespace test {

// the first video stream of a file; all zero / NONE when the file does not open
struct Mp4Probe {
  AVCodecID codec = AV_CODEC_ID_NONE;
  int width = 0, height = 0, packets = 0;
  std::int64_t nb_frames = 0;  // as the container declares it
  double duration_s = 0;
  AVPixelFormat pix_fmt = AV_PIX_FMT_NONE;
};

// opens `path`, reads the stream parameters, then counts the stream's packets by demuxing them all
inline Mp4Probe probeMp4(const std::string& path) {
  Mp4Probe p;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) return p;
  avformat_find_stream_info(fmt, nullptr);
  const int vs = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (vs >= 0) {
    const AVStream* st = fmt->streams[vs];
    p.codec = st->codecpar->codec_id;
    p.width = st->codecpar->width;
    p.height = st->codecpar->height;
    p.pix_fmt = static_cast<AVPixelFormat>(st->codecpar->format);
    p.nb_frames = st->nb_frames;
    p.duration_s = st->duration * av_q2d(st->time_base);
    AVPacket* pkt = av_packet_alloc();
    while (av_read_frame(fmt, pkt) >= 0) {
      p.packets += pkt->stream_index == vs;
      av_packet_unref(pkt);
    }
    av_packet_free(&pkt);
  }
  avformat_close_input(&fmt);
  return p;
}

}  // namespace test
}  // namespace tiltwing
