// plain_text (see text_style.hpp).
#include "render/text_style.hpp"

#include <vtkTextProperty.h>

namespace pf::render {

void plain_text(vtkTextProperty* text, int size_px, bool bold) {
  text->SetColor(0, 0, 0);
  text->SetFontFamilyToArial();
  text->SetFontSize(size_px);
  text->SetBold(bold);
  text->ItalicOff();
  text->ShadowOff();
}

}  // namespace pf::render
