// ComparisonLayout: label strips rendered once, then stack_images per frame.
#include "render/comparison_layout.hpp"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <stdexcept>

#include "render/offscreen_window.hpp"
#include "render/osmesa_context.hpp"
#include "render/stacked_layout.hpp"
#include "render/text_style.hpp"

namespace pf::render {

Image render_label_strip(const std::string& text, int width, int height) {
  OsmesaContext context(width, height);  // outlives every VTK object below
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  configure_offscreen_window(window, width, height);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  window->AddRenderer(renderer);
  vtkNew<vtkTextActor> label;
  label->SetInput(text.c_str());
  plain_text(label->GetTextProperty(), std::max(9, height * 2 / 3), true);
  label->GetTextProperty()->SetVerticalJustificationToCentered();
  label->SetDisplayPosition(8, height / 2);
  renderer->AddActor2D(label);
  window->Render();
  return read_back(window, width, height);
}

ComparisonLayout::ComparisonLayout(std::vector<std::string> labels, int label_height_px,
                                   int gap_px)
    : labels_(std::move(labels)), label_height_px_(label_height_px), gap_px_(gap_px) {
  if (labels_.empty()) throw std::invalid_argument("ComparisonLayout: no panels");
  if (label_height_px_ < 12) throw std::invalid_argument("ComparisonLayout: label strip under 12 px");
}

Image ComparisonLayout::compose(std::span<const Image> panels) {
  if (panels.size() != labels_.size())
    throw std::invalid_argument("ComparisonLayout: " + std::to_string(panels.size()) +
                                " panels for " + std::to_string(labels_.size()) + " labels");
  if (strips_.empty()) {
    int width = 0;
    for (const Image& p : panels) width = std::max(width, p.width);
    for (std::size_t k = 0; k < labels_.size(); ++k) {
      const int gap = k == 0 ? 0 : gap_px_;
      Image strip = render_label_strip(labels_[k], width, label_height_px_);
      Image with_gap(width, gap + label_height_px_);
      std::copy(strip.rgb.begin(), strip.rgb.end(), with_gap.pixel(0, gap));
      strips_.push_back(std::move(with_gap));
    }
  }
  std::vector<Image> column;
  panel_tops_.clear();
  int y = 0;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    column.push_back(strips_[k]);
    y += strips_[k].height;
    panel_tops_.push_back(y);
    column.push_back(panels[k]);
    y += panels[k].height;
  }
  return stack_images(column, 0);
}

}  // namespace pf::render
