// StackedLayout: one FrameRenderer reused for every panel, then a plain row copy.
#include "render/stacked_layout.hpp"

#include <algorithm>
#include <stdexcept>

namespace pf::render {
namespace {
RenderOptions without_trails(RenderOptions o) {
  o.trail_seconds = 0;
  return o;
}
}  // namespace

Image stack_images(std::span<const Image> panels, int gap_px) {
  if (panels.empty()) throw std::invalid_argument("stack_images: no panels");
  int width = 0, height = gap_px * int(panels.size() - 1);
  for (const Image& p : panels) {
    width = std::max(width, p.width);
    height += p.height;
  }
  Image out(width, height, 255);
  int y0 = 0;
  for (const Image& p : panels) {
    const int x0 = (width - p.width) / 2;
    for (int y = 0; y < p.height; ++y) {
      std::copy_n(p.pixel(0, y), std::size_t(p.width) * 3, out.pixel(x0, y0 + y));
    }
    y0 += p.height + gap_px;
  }
  return out;
}

StackedLayout::StackedLayout(RenderOptions panel, int gap_px)
    : renderer_(without_trails(std::move(panel))), gap_px_(gap_px) {}

Image StackedLayout::render(std::span<const FrameData> panels) {
  std::vector<Image> images;
  images.reserve(panels.size());
  for (const FrameData& f : panels) {
    renderer_.clear_trails();  // each panel is another run: no curves carried over
    images.push_back(renderer_.render(f));
  }
  return stack_images(images, gap_px_);
}

}  // namespace pf::render
