#pragma once
// Where the frames of `usc video` go (docs/video.md): an H.264 MP4 (yuv420p, plays in browsers) or
// a palette GIF encoded by ffmpeg from raw RGB frames, or numbered PNG files in a folder. Nothing
// half-written is left: the video (or the folder) is written under a temporary name next to its
// destination and renamed when the last frame is in; an error or an interrupted run removes it.
#include <memory>
#include <string>

#include "metrics/video_frame.h"

namespace usc {

class FfmpegPipe;

enum class VideoFormat { Mp4, Gif, PngFrames };
const char* to_string(VideoFormat f);

struct VideoTarget {
  std::string path;          // the file, or the folder without its trailing '/'
  VideoFormat format = VideoFormat::Mp4;
};

// "FILE.mp4" | "FILE.gif" (any case) | "DIR/" (PNG frames). Throws UscError naming --out otherwise.
VideoTarget parse_video_target(const std::string& out);
inline constexpr int kVideoMinSize = 64, kVideoMaxSize = 4096;
// Throws UscError for a size outside 64..4096 (odd for MP4: yuv420p halves both sides) or a frame
// rate outside 1..120 (1..50 for GIF, whose frame delays are whole hundredths of a second).
void check_video_settings(const VideoTarget& target, int size, int fps);

class VideoWriter {
 public:
  // Checks the destination and, for MP4 and GIF, finds ffmpeg (UscError saying it is missing and
  // that --out DIR/ writes PNG frames instead); then creates the temporary file or folder.
  VideoWriter(const VideoTarget& target, int size, int fps);
  // Without commit(): the temporary file or folder is removed and ffmpeg is stopped.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void add(const VideoFrame& frame);
  // Finishes the encoding and renames the result into place.
  void commit();
  int frames() const { return frames_; }
  const std::string& ffmpeg() const { return ffmpeg_; }  // the program used; empty for PNG frames

 private:
  VideoTarget target_;
  int size_;
  std::string tmp_, ffmpeg_;
  std::unique_ptr<FfmpegPipe> pipe_;
  int frames_ = 0;
  bool committed_ = false;
};

}  // namespace usc
