// The renderer's one text style (black Arial, no shadow), shared by frames, charts and labels.
// Internal to render/: the VTK type is only forward-declared.
#pragma once

class vtkTextProperty;

namespace pf::render {

void plain_text(vtkTextProperty* text, int size_px, bool bold);

}  // namespace pf::render
