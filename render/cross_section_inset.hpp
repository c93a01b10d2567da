// CrossSectionInset: one cross-section of a 3D pipe run, drawn beside the mid-plane in the same
// colours (issue 13): the speed on the section's cells, the circle of the wall, and where along
// the pipe it is taken. Internal to FrameRenderer: VTK types are only forward-declared.
#pragma once

#include <memory>

#include "render/frame_data.hpp"

class vtkLookupTable;
class vtkRenderWindow;

namespace pf::render {

class CrossSectionInset {
 public:
  // Draws into its own renderer on `window`, coloured through `bands` (the velocity bands' table).
  CrossSectionInset(vtkRenderWindow* window, vtkLookupTable* bands);
  ~CrossSectionInset();
  CrossSectionInset(const CrossSectionInset&) = delete;
  CrossSectionInset& operator=(const CrossSectionInset&) = delete;

  // The square it fills, in the window's normalised coordinates, and its label's font size.
  void place(double x0, double y0, double x1, double y1, int label_px);
  // The frame's cross_section; hidden when the frame has none.
  void update(const FrameData& frame);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pf::render
