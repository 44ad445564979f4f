// Video files and PNG frame folders (video_writer.h).
#include "video/video_writer.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/error.h"
#include "video/ffmpeg_pipe.h"

namespace fs = std::filesystem;

namespace usc {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// ffmpeg's arguments: raw RGB frames on stdin, the container named explicitly because the
// temporary file has no extension to guess from.
std::vector<std::string> ffmpeg_args(VideoFormat f, int size, int fps, const std::string& out) {
  const std::string dims = std::to_string(size) + "x" + std::to_string(size);
  std::vector<std::string> a = {"-hide_banner", "-loglevel", "error", "-nostdin", "-y",
                                "-f", "rawvideo", "-pix_fmt", "rgb24", "-video_size", dims,
                                "-framerate", std::to_string(fps), "-i", "pipe:0"};
  if (f == VideoFormat::Mp4) {
    // veryfast: the drawings compress well, and the encoder keeps up with the frames on one core.
    a.insert(a.end(), {"-c:v", "libx264", "-preset", "veryfast", "-crf", "23", "-pix_fmt", "yuv420p",
                       "-movflags", "+faststart", "-f", "mp4", out});
  } else {
    // One palette for the whole clip, from the reset frame (it holds every colour of the scene
    // and the overlay's map), applied with dithering. A palette from all frames would make ffmpeg
    // hold every frame in memory until the last one (about 0.9 GB for 1000 frames at 480 px).
    a.insert(a.end(), {"-filter_complex",
                       "[0:v]split[a][b];[a]trim=end_frame=1,palettegen=stats_mode=full[p];[b][p]paletteuse=diff_mode=rectangle",
                       "-loop", "0", "-f", "gif", out});
  }
  return a;
}

std::string frame_name(int k) {
  char b[32];
  std::snprintf(b, sizeof b, "frame-%06d.png", k);
  return b;
}

}  // namespace

const char* to_string(VideoFormat f) {
  switch (f) {
    case VideoFormat::Mp4: return "mp4";
    case VideoFormat::Gif: return "gif";
    case VideoFormat::PngFrames: return "png";
  }
  return "mp4";
}

VideoTarget parse_video_target(const std::string& out) {
  if (out.empty()) throw InputError("out", "out: give FILE.mp4, FILE.gif or DIR/ (numbered PNG frames)");
  VideoTarget t;
  if (out.back() == '/') {
    t.path = out;
    while (t.path.size() > 1 && t.path.back() == '/') t.path.pop_back();
    t.format = VideoFormat::PngFrames;
    return t;
  }
  const std::string ext = lower(fs::path(out).extension().string());
  t.path = out;
  if (ext == ".mp4") t.format = VideoFormat::Mp4;
  else if (ext == ".gif") t.format = VideoFormat::Gif;
  else
    throw InputError("out", "out " + out + ": unknown video type '" + (ext.empty() ? std::string("(no extension)") : ext) +
                   "' (valid: .mp4, .gif, or a folder ending in / for PNG frames)");
  return t;
}

void check_video_settings(const VideoTarget& t, int size, int fps) {
  if (size < kVideoMinSize || size > kVideoMaxSize)
    throw InputError("size", "size: must be in " + std::to_string(kVideoMinSize) + ".." + std::to_string(kVideoMaxSize) +
                   " pixels, got " + std::to_string(size));
  if (t.format == VideoFormat::Mp4 && size % 2 != 0)
    throw InputError("size", "size: must be even for MP4 (H.264 yuv420p halves both sides), got " + std::to_string(size));
  const int max_fps = t.format == VideoFormat::Gif ? 50 : 120;
  if (fps < 1 || fps > max_fps)
    throw InputError("fps", "fps: must be in 1.." + std::to_string(max_fps) +
                   (t.format == VideoFormat::Gif ? " for GIF" : "") + ", got " + std::to_string(fps));
}

VideoWriter::VideoWriter(const VideoTarget& target, int size, int fps) : target_(target), size_(size) {
  check_video_settings(target, size, fps);
  std::error_code ec;
  const fs::path dest(target.path);
  if (target.format == VideoFormat::PngFrames) {
    if (fs::exists(dest, ec) && (!fs::is_directory(dest, ec) || !fs::is_empty(dest, ec)))
      throw InputError("out", "out " + target.path + "/: exists and is not an empty folder; give a new or empty folder");
  } else {
    if (fs::is_directory(dest, ec)) throw InputError("out", "out " + target.path + ": is a folder (add a trailing / for PNG frames)");
    ffmpeg_ = find_ffmpeg();
    if (ffmpeg_.empty())
      throw UscError("ffmpeg not found on PATH: install it (apt-get install ffmpeg, or scripts/install_deps.sh) "
                     "or use --out DIR/ to write numbered PNG frames");
  }
  const fs::path parent = dest.parent_path();
  if (!parent.empty()) {
    fs::create_directories(parent, ec);
    if (!fs::is_directory(parent, ec)) throw InputError("out", "out " + target.path + ": cannot create the folder " + parent.string());
  }
  tmp_ = (parent / ("." + dest.filename().string() + ".partial-" + std::to_string(::getpid()))).string();
  if (target.format == VideoFormat::PngFrames) {
    fs::remove_all(tmp_, ec);
    if (!fs::create_directory(tmp_, ec)) throw InputError("out", "out " + target.path + "/: cannot create " + tmp_ + ": " + ec.message());
  } else {
    pipe_ = std::make_unique<FfmpegPipe>(ffmpeg_, ffmpeg_args(target.format, size, fps, tmp_));
  }
}

VideoWriter::~VideoWriter() {
  if (committed_) return;
  pipe_.reset();  // kills ffmpeg before its file goes
  std::error_code ec;
  fs::remove_all(tmp_, ec);
}

void VideoWriter::add(const VideoFrame& frame) {
  if (frame.size() != size_)
    throw UscError("video: frame of " + std::to_string(frame.size()) + " pixels, the video has " + std::to_string(size_));
  if (pipe_) {
    pipe_->write(frame.rgb().data(), frame.rgb().size());
  } else {
    const std::string path = tmp_ + "/" + frame_name(frames_);
    const std::string png = frame.png();
    std::ofstream f(path, std::ios::binary);
    f.write(png.data(), static_cast<std::streamsize>(png.size()));
    f.close();
    if (!f) throw UscError(path + ": cannot write PNG frame");
  }
  ++frames_;
}

void VideoWriter::commit() {
  if (frames_ == 0) throw UscError("video: no frames to write");
  if (pipe_) pipe_->finish();
  std::error_code ec;
  if (target_.format == VideoFormat::PngFrames) fs::remove(target_.path, ec);  // an empty folder, checked at the start
  fs::rename(tmp_, target_.path, ec);
  if (ec) throw InputError("out", "out " + target_.path + ": cannot move the finished video into place: " + ec.message());
  committed_ = true;
}

}  // namespace usc
