// FrameRenderer: draws one FrameData off-screen (VTK on an OSMesa context, no X server) to RGB8.
#pragma once

#include <array>
#include <memory>
#include <utility>

#include "render/frame_data.hpp"
#include "render/image.hpp"
#include "render/render_options.hpp"

namespace pf::render {

// Owns an OSMesa context and one VTK pipeline that is reused between frames: per frame only the
// speed array, the particle points, trails, arrows and title change. Not thread-safe; several
// renderers may live in one thread (each makes its own context current when it renders).
// Requires the executable to be linked through pf_use_render / pf_render (GLX shim, platform.md).
class FrameRenderer {
 public:
  explicit FrameRenderer(RenderOptions options = {});
  ~FrameRenderer();
  FrameRenderer(FrameRenderer&&) noexcept;
  FrameRenderer& operator=(FrameRenderer&&) noexcept;
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // Draws the frame: velocity-magnitude bands, iso-lines, walls, particle disks (periodic images
  // across the seam included), trails, colour bar in m/s and the title, and the teaching plots
  // and labels that are on (RenderOptions). Also records what trails and plots need of the past.
  // The image is options.width x options.frame_height(). Throws std::invalid_argument on inconsistent sizes.
  Image render(const FrameData& frame);

  // The velocity-colour range [min, max] in m/s the frame would be drawn with.
  std::pair<double, double> velocity_range(const FrameData& frame) const;
  const RenderOptions& options() const;
  // Forgets the past frames: trails and the live plots' curves (e.g. between different runs).
  void clear_trails();
  // Image coordinates (column, row from the top, in pixels) of a point of the pipe section in the
  // last rendered frame, e.g. to find a particle in a test.
  std::array<double, 2> to_pixel(double x_m, double y_m) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pf::render
