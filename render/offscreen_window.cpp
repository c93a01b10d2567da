// configure_offscreen_window and read_back (see offscreen_window.hpp).
#include "render/offscreen_window.hpp"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>

namespace pf::render {

void configure_offscreen_window(vtkGenericOpenGLRenderWindow* window, int width, int height) {
  window->SetSize(width, height);
  window->SetOwnContext(false);
  window->SetReadyForRendering(true);
  window->SetIsCurrent(true);
  window->SetSupportsOpenGL(1);
  window->SetIsDirect(1);
  window->SetMultiSamples(0);
}

Image read_back(vtkGenericOpenGLRenderWindow* window, int width, int height) {
  vtkNew<vtkUnsignedCharArray> data;
  window->GetPixelData(0, 0, width - 1, height - 1, /*front=*/0, data, /*right=*/0);
  Image img(width, height);
  const unsigned char* src = data->GetPointer(0);
  for (int y = 0; y < height; ++y) {
    std::copy_n(src + std::size_t(height - 1 - y) * width * 3, std::size_t(width) * 3,
                img.rgb.data() + std::size_t(y) * width * 3);
  }
  return img;
}

}  // namespace pf::render
