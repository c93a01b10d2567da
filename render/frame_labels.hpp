// FrameLabels: the teaching labels drawn over the pipe (issue 15) — bead numbers, a saltated
// bead's label in its saltation colour with the time it first saltated, a scale bar in mm, the
// simulated time, and the line where the profile inset is taken. 2-D actors of an overlay
// renderer in display pixels. Internal to FrameRenderer: VTK types are only forward-declared.
#pragma once

#include <memory>

#include "render/frame_data.hpp"
#include "render/render_options.hpp"

class vtkRenderer;

namespace pf::render {

// Where the pipe section lies in the frame: display pixels (from the bottom-left) of (0, 0) m.
struct PipePlacement {
  double x0_px = 0, y0_px = 0, pixels_per_m = 1;
};

// At most this many beads are labelled (the first by id); a bed of hundreds would be unreadable.
inline constexpr int kMaxLabelledBeads = 64;

class FrameLabels {
 public:
  FrameLabels(const RenderOptions& options, vtkRenderer* overlay);
  ~FrameLabels();
  FrameLabels(const FrameLabels&) = delete;
  FrameLabels& operator=(const FrameLabels&) = delete;

  void update(const FrameData& frame, const PipePlacement& pipe);

  // The scale bar's length: 1, 2 or 5 x 10^k mm, the longest not above an eighth of the pipe.
  static double scale_bar_mm(double pipe_length_m);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pf::render
