// ComparisonLayout: the frames of several runs at the same instant stacked top to bottom, each
// under a label strip (comparison films, `pipeflow film`, issue 15).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "render/image.hpp"

namespace pf::render {

// A white strip of width x height pixels with `text` in black on its left (VTK text on OSMesa).
Image render_label_strip(const std::string& text, int width, int height);

class ComparisonLayout {
 public:
  // One label per panel; each strip is label_height_px tall (the first gap_px rows of the strips
  // after the first are the white gap between panels).
  explicit ComparisonLayout(std::vector<std::string> labels, int label_height_px = 30,
                            int gap_px = 6);

  // panels.size() must equal the number of labels; narrower panels are centred on white. The
  // strips are drawn once, at the first call's widest panel. Throws std::invalid_argument.
  Image compose(std::span<const Image> panels);

  // Row of the composed image where panel k's picture begins (after the first compose).
  int panel_top(std::size_t k) const { return panel_tops_.at(k); }

 private:
  std::vector<std::string> labels_;
  int label_height_px_, gap_px_;
  std::vector<Image> strips_;
  std::vector<int> panel_tops_;
};

}  // namespace pf::render
