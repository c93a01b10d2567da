// FrameLabels: a pool of text actors for the beads, one for the time, polygons for the scale bar
// and the profile line, all placed in display pixels each frame.
#include "render/frame_labels.hpp"

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "render/colour_map.hpp"
#include "render/live_plots.hpp"
#include "render/text_style.hpp"

namespace pf::render {
namespace {

// Quads (x0, y0, x1, y1 in display pixels) as one polygon set.
void set_boxes(vtkPolyData* poly, const std::vector<std::array<double, 4>>& boxes) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> cells;
  for (const auto& b : boxes) {
    const vtkIdType ids[4] = {pts->InsertNextPoint(b[0], b[1], 0), pts->InsertNextPoint(b[2], b[1], 0),
                              pts->InsertNextPoint(b[2], b[3], 0), pts->InsertNextPoint(b[0], b[3], 0)};
    cells->InsertNextCell(4, ids);
  }
  poly->SetPoints(pts);
  poly->SetPolys(cells);
  poly->Modified();
}

vtkSmartPointer<vtkActor2D> box_actor(vtkPolyData* poly, const Rgb& colour, double opacity) {
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(poly);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor2D>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->SetOpacity(opacity);
  return actor;
}

void boxed_text(vtkTextActor* t, int size_px, const Rgb& background, double opacity) {
  plain_text(t->GetTextProperty(), size_px, false);
  t->GetTextProperty()->SetBackgroundColor(background[0], background[1], background[2]);
  t->GetTextProperty()->SetBackgroundOpacity(opacity);
  const double luminance = 0.299 * background[0] + 0.587 * background[1] + 0.114 * background[2];
  const double ink = luminance < 0.45 ? 1.0 : 0.0;  // white on dark label colours
  t->GetTextProperty()->SetColor(ink, ink, ink);
}

}  // namespace

struct FrameLabels::Impl {
  RenderOptions options;
  vtkRenderer* overlay;
  std::vector<vtkSmartPointer<vtkTextActor>> bead_labels;
  vtkNew<vtkTextActor> time_label, scale_label;
  vtkNew<vtkPolyData> scale_back, scale_bar, profile_white, profile_black;
  vtkSmartPointer<vtkActor2D> scale_back_actor, scale_bar_actor, profile_white_actor,
      profile_black_actor;
  int text_px = 14;

  Impl(const RenderOptions& opts, vtkRenderer* r) : options(opts), overlay(r) {
    text_px = std::clamp(options.height / 20, 10, 22);
    boxed_text(time_label, text_px + 4, {1, 1, 1}, 0.8);
    time_label->GetTextProperty()->SetVerticalJustificationToTop();
    time_label->SetVisibility(options.time_label);
    overlay->AddActor2D(time_label);

    scale_back_actor = box_actor(scale_back, {1, 1, 1}, 0.8);
    scale_bar_actor = box_actor(scale_bar, {0, 0, 0}, 1.0);
    plain_text(scale_label->GetTextProperty(), text_px, false);
    scale_label->GetTextProperty()->SetJustificationToCentered();
    for (vtkProp* p : {static_cast<vtkProp*>(scale_back_actor.Get()),
                       static_cast<vtkProp*>(scale_bar_actor.Get()),
                       static_cast<vtkProp*>(scale_label.Get())}) {
      p->SetVisibility(options.scale_bar);
      overlay->AddViewProp(p);
    }

    profile_white_actor = box_actor(profile_white, {1, 1, 1}, 1.0);
    profile_black_actor = box_actor(profile_black, {0, 0, 0}, 1.0);
    for (vtkActor2D* a : {profile_white_actor.Get(), profile_black_actor.Get()}) {
      a->SetVisibility(options.profile_inset);
      overlay->AddActor2D(a);
    }
  }

  void update_time(const FrameData& f, const PipePlacement& p) {
    char text[64];
    std::snprintf(text, sizeof text, "t = %.3f s", f.time_s);
    time_label->SetInput(text);
    time_label->SetDisplayPosition(int(p.x0_px + 6), int(p.y0_px + f.height_m() * p.pixels_per_m - 10));
  }

  void update_scale_bar(const FrameData& f, const PipePlacement& p) {
    const double mm = scale_bar_mm(f.length_m());
    const double bar_px = mm * 1e-3 * p.pixels_per_m, thick = std::max(3.0, text_px / 5.0);
    const double right = p.x0_px + f.length_m() * p.pixels_per_m - 10;
    const double top = p.y0_px + f.height_m() * p.pixels_per_m - 8;
    const double left = right - bar_px, bar_y = top - text_px - 8;
    set_boxes(scale_back, {{left - 6, bar_y - thick - 8, right + 6, top}});
    set_boxes(scale_bar, {{left, bar_y - thick, right, bar_y},
                          {left, bar_y - thick - 4, left + 2, bar_y + 4},
                          {right - 2, bar_y - thick - 4, right, bar_y + 4}});
    char text[32];
    std::snprintf(text, sizeof text, "%g mm", mm);
    scale_label->SetInput(text);
    scale_label->SetDisplayPosition(int((left + right) / 2), int(bar_y + 3));
  }

  void update_profile_line(const FrameData& f, const PipePlacement& p) {
    const double x = p.x0_px + LivePlots::profile_x_m(options, f) * p.pixels_per_m;
    const double y0 = p.y0_px, y1 = p.y0_px + f.height_m() * p.pixels_per_m;
    std::vector<std::array<double, 4>> white, black;
    for (double y = y0; y < y1; y += 12) {  // dashes: 8 px on, 4 px off
      const double ye = std::min(y + 8, y1);
      white.push_back({x - 2, y, x + 2, ye});
      black.push_back({x - 1, y, x + 1, ye});
    }
    set_boxes(profile_white, white);
    set_boxes(profile_black, black);
  }

  void update_beads(const FrameData& f, const PipePlacement& p) {
    std::size_t used = 0;
    for (const ParticleGlyph& g : f.particles) {
      if (used == std::size_t(kMaxLabelledBeads)) break;
      const bool saltated = options.saltation_markers && g.first_saltation_time_s >= 0;
      if (!options.bead_numbers && !saltated) continue;
      if (used == bead_labels.size()) {
        bead_labels.push_back(vtkSmartPointer<vtkTextActor>::New());
        bead_labels.back()->GetTextProperty()->SetJustificationToCentered();
        overlay->AddActor2D(bead_labels.back());
      }
      vtkTextActor* t = bead_labels[used++];
      char text[64];
      if (saltated && options.bead_numbers)
        std::snprintf(text, sizeof text, "%d: saltated %.3f s", g.id, g.first_saltation_time_s);
      else if (saltated)
        std::snprintf(text, sizeof text, "saltated %.3f s", g.first_saltation_time_s);
      else
        std::snprintf(text, sizeof text, "%d", g.id);
      boxed_text(t, text_px, saltated ? saltation_colour(g.saltation_order) : Rgb{1, 1, 1}, 0.85);
      t->GetTextProperty()->SetJustificationToCentered();
      t->SetInput(text);
      t->SetDisplayPosition(int(p.x0_px + g.x_m * p.pixels_per_m),
                            int(p.y0_px + (g.y_m + g.radius_m) * p.pixels_per_m + 4));
      t->SetVisibility(true);
    }
    for (std::size_t k = used; k < bead_labels.size(); ++k) bead_labels[k]->SetVisibility(false);
  }
};

FrameLabels::FrameLabels(const RenderOptions& options, vtkRenderer* overlay)
    : impl_(std::make_unique<Impl>(options, overlay)) {}
FrameLabels::~FrameLabels() = default;

void FrameLabels::update(const FrameData& frame, const PipePlacement& pipe) {
  if (impl_->options.time_label) impl_->update_time(frame, pipe);
  if (impl_->options.scale_bar) impl_->update_scale_bar(frame, pipe);
  if (impl_->options.profile_inset) impl_->update_profile_line(frame, pipe);
  impl_->update_beads(frame, pipe);
}

double FrameLabels::scale_bar_mm(double pipe_length_m) {
  const double limit = pipe_length_m * 1e3 / 8;
  double best = 1;
  for (double decade = 1e-3; decade <= 1e6; decade *= 10)
    for (double m : {1.0, 2.0, 5.0})
      if (m * decade <= limit) best = m * decade;
  return best;
}

}  // namespace pf::render
