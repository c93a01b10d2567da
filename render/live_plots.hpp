// LivePlots: the plot strip under the pipe (issue 15) — each bead's vx(t) in its saltation
// colour with a marker where it first saltated, the bulk velocity(t), each bead's lift(t), and
// the u(y) inset against the reference profile. VTK charts (vtkChartXY) in a context actor of
// the frame's background renderer. Internal to FrameRenderer: VTK types are only forward-declared.
#pragma once

#include <memory>

#include "render/frame_data.hpp"
#include "render/plot_history.hpp"
#include "render/render_options.hpp"

class vtkRenderer;

namespace pf::render {

class LivePlots {
 public:
  // The strip is the bottom options.plot_height pixels of an options.width-wide frame.
  LivePlots(const RenderOptions& options, vtkRenderer* renderer);
  ~LivePlots();
  LivePlots(const LivePlots&) = delete;
  LivePlots& operator=(const LivePlots&) = delete;

  // Redraws the charts from the history so far and the frame's profile; velocity_max_m_s is the
  // top of the frame's colour scale (the plots' velocity axes reach at least that far).
  void update(const PlotHistory& history, const FrameData& frame, double velocity_max_m_s);

  // Where the profile is taken for this frame: options.profile_x_m, or mid-length when negative.
  static double profile_x_m(const RenderOptions& options, const FrameData& frame);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pf::render
