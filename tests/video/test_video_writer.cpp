// Video output (video/video_writer.h, video/ffmpeg_pipe.h): --out parsing and the size and fps
// rules; PNG frame folders appear complete or not at all; an MP4 from ffmpeg that ffprobe reads
// back with the frame count, size, codec and pixel format (GIF: tests/cli/test_video.cpp); a
// failed or abandoned video leaves no file and no temporary behind.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "common/atomic_file.h"
#include "common/error.h"
#include "metrics/render.h"
#include "video/ffmpeg_pipe.h"
#include "video/video_writer.h"

namespace fs = std::filesystem;

namespace usc {
namespace {

std::string fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("usc_video_writer_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

std::string capture(const std::string& cmd) {
  std::unique_ptr<FILE, decltype(&pclose)> p(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  char buf[512];
  while (p && fgets(buf, sizeof buf, p.get())) out += buf;
  return out;
}

// A few distinct frames: a square that moves.
std::vector<std::unique_ptr<VideoFrame>> frames(int n, int size) {
  std::vector<std::unique_ptr<VideoFrame>> v;
  for (int k = 0; k < n; ++k) {
    Scene s;
    s.placement = {-1, -1, 1, 1};
    s.agent = {-0.8 + 0.3 * k, 0.0, 0.0};
    v.push_back(std::make_unique<VideoFrame>(size));
    v.back()->draw(s, {-1.5, -1.5, 1.5, 1.5}, "frame " + std::to_string(k), nullptr, k == 2);
  }
  return v;
}

std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> e;
  for (const auto& x : fs::directory_iterator(dir)) e.push_back(x.path().filename().string());
  std::sort(e.begin(), e.end());
  return e;
}

TEST(VideoTarget, ExtensionsAndFoldersAndTheirErrors) {
  EXPECT_EQ(parse_video_target("a/b.mp4").format, VideoFormat::Mp4);
  EXPECT_EQ(parse_video_target("b.MP4").format, VideoFormat::Mp4);
  EXPECT_EQ(parse_video_target("b.gif").format, VideoFormat::Gif);
  const VideoTarget d = parse_video_target("frames//");
  EXPECT_EQ(d.format, VideoFormat::PngFrames);
  EXPECT_EQ(d.path, "frames");
  for (const char* bad : {"x.avi", "x", "x.mp4.tmp", ""}) {
    try {
      parse_video_target(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const UscError& e) {
      // The library names the input ("out x.avi: ..."); the CLI writes --out in its place (cli/main.cpp).
      EXPECT_EQ(std::string(e.what()).rfind("out", 0), 0u) << e.what();
    }
  }
}

TEST(VideoTarget, SizeAndFrameRateRules) {
  const VideoTarget mp4 = parse_video_target("x.mp4"), gif = parse_video_target("x.gif"), png = parse_video_target("d/");
  EXPECT_NO_THROW(check_video_settings(mp4, 480, 25));
  EXPECT_NO_THROW(check_video_settings(gif, 481, 50));
  EXPECT_NO_THROW(check_video_settings(png, 4096, 120));
  EXPECT_THROW(check_video_settings(mp4, 481, 25), UscError);  // yuv420p: even sides
  EXPECT_THROW(check_video_settings(png, 63, 25), UscError);
  EXPECT_THROW(check_video_settings(png, 4098, 25), UscError);
  EXPECT_THROW(check_video_settings(mp4, 480, 0), UscError);
  EXPECT_THROW(check_video_settings(mp4, 480, 121), UscError);
  EXPECT_THROW(check_video_settings(gif, 480, 60), UscError);
}

TEST(VideoWriter, PngFramesAppearWhenCommittedAndOnlyThen) {
  const std::string d = fresh_dir("png");
  const auto f = frames(3, 64);
  {
    VideoWriter w(parse_video_target(d + "/out/"), 64, 25);
    for (const auto& x : f) w.add(*x);
    EXPECT_FALSE(fs::exists(d + "/out")) << "no folder before commit";
    w.commit();
  }
  EXPECT_EQ(entries(d + "/out"), (std::vector<std::string>{"frame-000000.png", "frame-000001.png", "frame-000002.png"}));
  EXPECT_EQ(read_file(d + "/out/frame-000002.png"), f[2]->png());
  EXPECT_EQ(entries(d), std::vector<std::string>{"out"}) << "no temporary folder left";
  // A folder with files in it is refused; an abandoned writer leaves nothing.
  EXPECT_THROW(VideoWriter(parse_video_target(d + "/out/"), 64, 25), UscError);
  {
    VideoWriter w(parse_video_target(d + "/other/"), 64, 25);
    w.add(*f[0]);
  }
  EXPECT_EQ(entries(d), std::vector<std::string>{"out"});
  // A frame of another size is an error.
  VideoWriter w(parse_video_target(d + "/third/"), 128, 25);
  EXPECT_THROW(w.add(*f[0]), UscError);
}

class WithFfmpeg : public ::testing::Test {
 protected:
  void SetUp() override {
    if (find_ffmpeg().empty() || capture("command -v ffprobe").empty()) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  }
  // ffprobe's view of the first video stream: "codec,width,height,pix_fmt,frames".
  static std::string probe(const std::string& file) {
    std::string s = capture("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                            "stream=codec_name,width,height,pix_fmt,nb_read_frames -of csv=p=0 '" + file + "'");
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    return s;
  }
};

TEST_F(WithFfmpeg, Mp4IsH264Yuv420pWithEveryFrame) {
  const std::string d = fresh_dir("mp4");
  const auto f = frames(5, 96);
  {
    VideoWriter w(parse_video_target(d + "/v.mp4"), 96, 25);
    for (const auto& x : f) w.add(*x);
    w.commit();
  }
  EXPECT_EQ(probe(d + "/v.mp4"), "h264,96,96,yuv420p,5");
  EXPECT_EQ(entries(d), std::vector<std::string>{"v.mp4"});
}

TEST_F(WithFfmpeg, AnAbandonedVideoLeavesNothingAndAnOldFileStays) {
  const std::string d = fresh_dir("abandon");
  write_file_atomic(d + "/v.mp4", "the previous video");
  const auto f = frames(2, 64);
  {
    VideoWriter w(parse_video_target(d + "/v.mp4"), 64, 25);
    w.add(*f[0]);
  }  // e.g. an exception in the episode
  EXPECT_EQ(entries(d), std::vector<std::string>{"v.mp4"});
  EXPECT_EQ(read_file(d + "/v.mp4"), "the previous video");
}

TEST_F(WithFfmpeg, AnFfmpegErrorIsOneLineWithItsReason) {
  // ffmpeg refuses an unknown option: finish() reports its exit code and last log line.
  FfmpegPipe p(find_ffmpeg(), {"-hide_banner", "-no-such-option"});
  try {
    p.finish();
    ADD_FAILURE() << "no error";
  } catch (const UscError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("ffmpeg failed with exit code"), std::string::npos) << m;
    EXPECT_NE(m.find("no-such-option"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos);
  }
  // Writing to an ffmpeg that has exited is an error, not a SIGPIPE.
  FfmpegPipe q(find_ffmpeg(), {"-hide_banner", "-no-such-option"});
  std::vector<unsigned char> big(1 << 20, 0);
  EXPECT_THROW(for (int k = 0; k < 64; ++k) q.write(big.data(), big.size()), UscError);
}

}  // namespace
}  // namespace usc
