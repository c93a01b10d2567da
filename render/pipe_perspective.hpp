// PipePerspective: a 3D run's spheres inside a translucent pipe, seen from the front and a little
// above, in a strip under the mid-plane picture (issue 14; output.perspective_view). The mid-plane
// shows the flow; this shows where the spheres are across the pipe. Internal to FrameRenderer:
// VTK types are only forward-declared.
#pragma once

#include <memory>
#include <span>

#include "render/colour_map.hpp"
#include "render/frame_data.hpp"

class vtkRenderWindow;

namespace pf::render {

class PipePerspective {
 public:
  // Draws into its own renderer on `window`.
  explicit PipePerspective(vtkRenderWindow* window);
  ~PipePerspective();
  PipePerspective(const PipePerspective&) = delete;
  PipePerspective& operator=(const PipePerspective&) = delete;

  // The rectangle it fills, in the window's normalised coordinates.
  void place(double x0, double y0, double x1, double y1);
  // The frame's particles (x along the pipe, y up from its lowest cell, z_m towards the viewer),
  // colours[k] for particles[k]; hidden when the frame is not of a round pipe (pipe_diameter_m 0).
  void update(const FrameData& frame, std::span<const Rgb> colours);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pf::render
