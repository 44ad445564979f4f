#pragma once
// usc-testbed's public API, videos: an episode recorded frame by frame, its overlay and the frame writer.
// docs/video.md.
#include "metrics/video_frame.h"
#include "video/video_episode.h"
#include "video/video_overlay.h"
