// The VTK render window over an OSMesa context that the renderer's pictures share
// (platform.md recipe), and reading its pixels back. Internal to render/: VTK types forward-declared.
#pragma once

#include "render/image.hpp"

class vtkGenericOpenGLRenderWindow;

namespace pf::render {

// Size, an external current context, no multisampling: ready to Render() off-screen.
void configure_offscreen_window(vtkGenericOpenGLRenderWindow* window, int width, int height);

// The back buffer as an Image, top row first (OpenGL rows run bottom-up).
Image read_back(vtkGenericOpenGLRenderWindow* window, int width, int height);

}  // namespace pf::render
