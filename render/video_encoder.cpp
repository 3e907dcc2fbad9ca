#include "render/video_encoder.h"

#include <cstdio>

#include <unistd.h>

// the FFmpeg headers have no extern "C" guards
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "common/atomic_file.h"

namespace tiltwing {

namespace {

std::string avError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof(buf));
  return buf;
}

struct CodecCtxDeleter {
  void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct FrameDeleter {
  void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct PacketDeleter {
  void operator()(AVPacket* p) const { av_packet_free(&p); }
};
struct SwsDeleter {
  void operator()(SwsContext* s) const { sws_freeContext(s); }
};
// the muxer and its file: the file is closed before the context is freed
struct FormatCtxDeleter {
  void operator()(AVFormatContext* f) const {
    if (f->pb) avio_closep(&f->pb);
    avformat_free_context(f);
  }
};

}  // namespace

struct VideoEncoder::Impl {
  std::string path, tmp;
  VideoEncoderSettings s;
  std::unique_ptr<AVFormatContext, FormatCtxDeleter> fmt;
  std::unique_ptr<AVCodecContext, CodecCtxDeleter> codec;
  std::unique_ptr<AVFrame, FrameDeleter> frame;
  std::unique_ptr<AVPacket, PacketDeleter> packet;
  std::unique_ptr<SwsContext, SwsDeleter> sws;
  AVStream* stream = nullptr;
  int64_t next_pts = 0;
  bool header_written = false, finished = false;

  void fail(const std::string& what, int code) {
    throw OutputError(path + ": " + what + ": " + avError(code) + (code == AVERROR(ENOSPC) ? " (disk full)" : ""));
  }

  // sends one frame (or nullptr to flush) and writes every packet that comes out
  void encode(AVFrame* f) {
    int rc = avcodec_send_frame(codec.get(), f);
    if (rc < 0) fail("encoding failed", rc);
    for (;;) {
      rc = avcodec_receive_packet(codec.get(), packet.get());
      if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
      if (rc < 0) fail("encoding failed", rc);
      // without a duration the mp4 muxer drops the last frame's time and ffprobe counts one less
      if (packet->duration == 0) packet->duration = 1;
      av_packet_rescale_ts(packet.get(), codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      rc = av_interleaved_write_frame(fmt.get(), packet.get());
      if (rc < 0) fail("writing failed", rc);
      // buffered writes report errors on the I/O context
      if (fmt->pb && fmt->pb->error < 0) fail("writing failed", fmt->pb->error);
    }
  }
};

std::string VideoEncoder::tempPathFor(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
}

VideoEncoder::VideoEncoder(const std::string& path, const VideoEncoderSettings& s) : impl_(std::make_unique<Impl>()) {
  Impl& I = *impl_;
  I.path = path;
  I.tmp = tempPathFor(path);
  I.s = s;
  if (s.width < 2 || s.height < 2 || s.width % 2 || s.height % 2) {
    throw VideoError("video size must be even and at least 2x2 for yuv420p, got " + std::to_string(s.width) + "x" +
                     std::to_string(s.height));
  }
  if (s.fps < 1 || s.fps > 240) throw VideoError("video fps must be in [1, 240], got " + std::to_string(s.fps));
  if (s.crf < 0 || s.crf > 51) throw VideoError("video crf must be in [0, 51], got " + std::to_string(s.crf));
  av_log_set_level(AV_LOG_ERROR);  // x264 prints its statistics otherwise

  const AVCodec* codec = avcodec_find_encoder_by_name(s.codec.c_str());
  if (!codec) throw VideoError("video codec '" + s.codec + "' is not available in this libavcodec");
  AVFormatContext* fmt = nullptr;
  int rc = avformat_alloc_output_context2(&fmt, nullptr, "mp4", I.tmp.c_str());
  if (rc < 0 || !fmt) throw VideoError("cannot create an mp4 muxer: " + avError(rc));
  I.fmt.reset(fmt);
  I.stream = avformat_new_stream(fmt, nullptr);
  if (!I.stream) throw VideoError("cannot add a video stream");
  I.codec.reset(avcodec_alloc_context3(codec));
  if (!I.codec) throw VideoError("cannot allocate the codec context");
  AVCodecContext* c = I.codec.get();
  c->width = s.width;
  c->height = s.height;
  c->time_base = AVRational{1, s.fps};
  c->framerate = AVRational{s.fps, 1};
  c->pix_fmt = AV_PIX_FMT_YUV420P;
  c->gop_size = 2 * s.fps;  // a key frame every 2 s keeps seeking in players quick
  c->thread_count = s.threads;
  if (fmt->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (s.codec == "libx264" || s.codec == "libx264rgb") {
    static const char* const kPresets[] = {"ultrafast", "superfast", "veryfast", "faster", "fast",
                                           "medium",    "slow",      "slower",   "veryslow", "placebo"};
    bool known = false;
    for (const char* p : kPresets) known = known || s.preset == p;
    if (!known) {
      throw VideoError("video preset '" + s.preset +
                       "' is not a libx264 preset (ultrafast, superfast, veryfast, faster, fast, medium, slow, "
                       "slower, veryslow)");
    }
    av_opt_set(c->priv_data, "preset", s.preset.c_str(), 0);
    av_opt_set_double(c->priv_data, "crf", s.crf, 0);
  }
  rc = avcodec_open2(c, codec, nullptr);
  if (rc < 0) throw VideoError("cannot open video codec '" + s.codec + "': " + avError(rc));
  rc = avcodec_parameters_from_context(I.stream->codecpar, c);
  if (rc < 0) throw VideoError("cannot set stream parameters: " + avError(rc));
  I.stream->time_base = c->time_base;
  I.stream->avg_frame_rate = c->framerate;

  I.frame.reset(av_frame_alloc());
  I.packet.reset(av_packet_alloc());
  if (!I.frame || !I.packet) throw VideoError("cannot allocate frame buffers");
  I.frame->format = c->pix_fmt;
  I.frame->width = s.width;
  I.frame->height = s.height;
  rc = av_frame_get_buffer(I.frame.get(), 0);
  if (rc < 0) throw VideoError("cannot allocate a frame: " + avError(rc));
  I.sws.reset(sws_getContext(s.width, s.height, AV_PIX_FMT_RGB24, s.width, s.height, AV_PIX_FMT_YUV420P,
                             SWS_BILINEAR, nullptr, nullptr, nullptr));
  if (!I.sws) throw VideoError("cannot create the RGB to YUV converter");

  rc = avio_open(&fmt->pb, I.tmp.c_str(), AVIO_FLAG_WRITE);
  if (rc < 0) throw OutputError(path + ": cannot open for writing: " + avError(rc));
  rc = avformat_write_header(fmt, nullptr);
  if (rc < 0) {
    std::remove(I.tmp.c_str());
    I.fail("cannot write the mp4 header", rc);
  }
  I.header_written = true;
}

VideoEncoder::~VideoEncoder() {
  if (!impl_->finished) {
    impl_->fmt.reset();  // closes the file before removing it
    std::remove(impl_->tmp.c_str());
  }
}

void VideoEncoder::addFrame(const std::uint8_t* rgb, bool bottom_up) {
  Impl& I = *impl_;
  if (I.finished) throw VideoError(I.path + ": frame added after finish()");
  int rc = av_frame_make_writable(I.frame.get());
  if (rc < 0) I.fail("cannot reuse the frame buffer", rc);
  const int row = I.s.width * 3;
  // a negative stride walks OpenGL's bottom-up rows top-down: the flip costs nothing here
  const std::uint8_t* src[1] = {bottom_up ? rgb + static_cast<size_t>(I.s.height - 1) * row : rgb};
  const int stride[1] = {bottom_up ? -row : row};
  sws_scale(I.sws.get(), src, stride, 0, I.s.height, I.frame->data, I.frame->linesize);
  I.frame->pts = I.next_pts++;
  I.encode(I.frame.get());
}

void VideoEncoder::finish() {
  Impl& I = *impl_;
  if (I.finished) return;
  I.encode(nullptr);
  int rc = av_write_trailer(I.fmt.get());
  if (rc < 0) I.fail("cannot write the mp4 trailer", rc);
  avio_flush(I.fmt->pb);
  if (I.fmt->pb->error < 0) I.fail("writing failed", I.fmt->pb->error);
  rc = avio_closep(&I.fmt->pb);
  if (rc < 0) I.fail("closing failed", rc);
  I.finished = true;
  commitRename(I.tmp, I.path);
}

int VideoEncoder::framesWritten() const { return static_cast<int>(impl_->next_pts); }
const std::string& VideoEncoder::path() const { return impl_->path; }

}  // namespace tiltwing
