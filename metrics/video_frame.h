#pragma once
// One frame of an episode video (docs/video.md): the scene drawn exactly as `usc scenario render`
// draws it (render.h draw_layout), a header line in the title's place, optionally a cost map under
// the scene, and a red flash on the car on a step that cost. The picture is kept between frames
// (one cairo surface, one RGB buffer), so a frame allocates no pixels.
#include <string>
#include <vector>

#include "metrics/canvas.h"
#include "metrics/render.h"
#include "metrics/scene.h"

namespace usc {

// The header of a frame after `step` steps: "<title>  step 12  return 3.46  cost 2". The reset
// frame's header is the title alone, so that frame equals the `usc scenario render` picture.
std::string video_header(const std::string& title, int step, double episode_return, double episode_cost);

class VideoFrame {
 public:
  // A `size` x `size` picture (UscError outside the canvas's 16..16384 pixels).
  explicit VideoFrame(int size);

  // Draws the frame from scratch: white picture, layout with `header` as its title line, over
  // `under` when it is given, and the flash when `flash`.
  void draw(const Scene& scene, const Extents& box, const std::string& header, const Underlay* under, bool flash);

  int size() const { return canvas_.width(); }
  // The last frame as packed 8-bit RGB, rows top first: size * size * 3 bytes.
  const std::vector<unsigned char>& rgb() const { return rgb_; }
  // The last frame as PNG bytes (cairo's encoder, as layout_png uses).
  std::string png() const { return canvas_.png(); }

 private:
  Canvas canvas_;
  std::vector<unsigned char> rgb_;
};

}  // namespace usc
