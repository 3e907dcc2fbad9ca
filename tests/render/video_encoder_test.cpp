// Encode short clips and read them back with libavformat: codec, size, frame count, duration.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include "common/atomic_file.h"
#include "render/video_encoder.h"
#include "tests/support/mp4_probe.h"

namespace tiltwing {
namespace {

std::vector<std::uint8_t> testFrame(int w, int h, int k) {
  std::vector<std::uint8_t> rgb(static_cast<size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &rgb[(static_cast<size_t>(y) * w + x) * 3];
      p[0] = static_cast<std::uint8_t>(x + 4 * k);
      p[1] = static_cast<std::uint8_t>(y);
      p[2] = ((x / 16 + y / 16 + k) % 2) ? 200 : 30;
    }
  }
  return rgb;
}

std::string tempPath(const std::string& name) { return ::testing::TempDir() + name; }

TEST(VideoEncoder, ClipReadsBackWithSizeCodecFramesAndDuration) {
  const std::string path = tempPath("clip.mp4");
  std::remove(path.c_str());
  VideoEncoderSettings s;
  s.width = 320;
  s.height = 240;
  s.fps = 30;
  {
    VideoEncoder enc(path, s);
    for (int k = 0; k < 45; ++k) enc.addFrame(testFrame(320, 240, k).data(), k % 2 == 1);
    EXPECT_FALSE(std::filesystem::exists(path)) << "output must appear only when finished";
    enc.finish();
    EXPECT_EQ(enc.framesWritten(), 45);
  }
  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(VideoEncoder::tempPathFor(path)));
  const test::Mp4Probe p = test::probeMp4(path);
  EXPECT_EQ(p.codec, AV_CODEC_ID_H264);
  EXPECT_EQ(p.width, 320);
  EXPECT_EQ(p.height, 240);
  EXPECT_EQ(p.pix_fmt, AV_PIX_FMT_YUV420P);
  EXPECT_EQ(p.packets, 45);
  EXPECT_EQ(p.nb_frames, 45);
  EXPECT_NEAR(p.duration_s, 1.5, 1e-6);
}

TEST(VideoEncoder, AbandonedEncoderLeavesNoFile) {
  const std::string path = tempPath("abandoned.mp4");
  std::remove(path.c_str());
  {
    VideoEncoderSettings s;
    s.width = 64;
    s.height = 64;
    VideoEncoder enc(path, s);
    enc.addFrame(testFrame(64, 64, 0).data());
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(VideoEncoder::tempPathFor(path)));
}

TEST(VideoEncoder, BadSettingsNameTheSetting) {
  const std::string path = tempPath("bad.mp4");
  auto message = [&](VideoEncoderSettings s) -> std::string {
    try {
      VideoEncoder enc(path, s);
    } catch (const VideoError& e) {
      return e.what();
    }
    return "";
  };
  VideoEncoderSettings odd;
  odd.width = 321;
  EXPECT_NE(message(odd).find("even"), std::string::npos);
  VideoEncoderSettings fps;
  fps.fps = 0;
  EXPECT_NE(message(fps).find("fps"), std::string::npos);
  VideoEncoderSettings crf;
  crf.crf = 60;
  EXPECT_NE(message(crf).find("crf"), std::string::npos);
  VideoEncoderSettings codec;
  codec.codec = "no-such-codec";
  EXPECT_NE(message(codec).find("no-such-codec"), std::string::npos);
  VideoEncoderSettings preset;
  preset.preset = "warp";
  EXPECT_NE(message(preset).find("preset"), std::string::npos);
}

TEST(VideoEncoder, UnwritableFolderIsOutputError) {
  VideoEncoderSettings s;
  s.width = 64;
  s.height = 64;
  EXPECT_THROW(VideoEncoder("/nonexistent-dir/x.mp4", s), OutputError);
}

TEST(VideoEncoder, FullDiskIsOutputError) {
  // the temporary file is a link to /dev/full, whose writes fail with ENOSPC like a full disk
  const std::string path = tempPath("full.mp4");
  const std::string tmp = VideoEncoder::tempPathFor(path);
  std::remove(tmp.c_str());
  std::remove(path.c_str());
  ASSERT_EQ(::symlink("/dev/full", tmp.c_str()), 0);
  VideoEncoderSettings s;
  s.width = 320;
  s.height = 240;
  s.crf = 0;  // lossless: large packets reach the disk quickly
  bool thrown = false;
  try {
    VideoEncoder enc(path, s);
    for (int k = 0; k < 60; ++k) enc.addFrame(testFrame(320, 240, k).data());
    enc.finish();
  } catch (const OutputError& e) {
    thrown = true;
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_TRUE(thrown);
  EXPECT_FALSE(std::filesystem::exists(path));
  std::remove(tmp.c_str());
}

}  // namespace
}  // namespace tiltwing
