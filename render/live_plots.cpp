// LivePlots: charts rebuilt from the history each frame (a few curves of at most a few thousand
// points: cheaper than keeping VTK tables in step with beads that appear).
#include "render/live_plots.hpp"

#include <vtkAxis.h>
#include <vtkAutoInit.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <string>

#include "render/colour_map.hpp"
#include "render/text_style.hpp"

// Without the 2-D context device the charts draw nothing (see line_chart.cpp).
VTK_MODULE_INIT(vtkRenderingContextOpenGL2);

namespace pf::render {
namespace {

using Colour = std::array<unsigned char, 3>;
constexpr Colour kBulkColour{31, 119, 180};  // the charts' first palette colour (Tableau blue)
constexpr Colour kReferenceColour{90, 90, 90};

Colour bead_colour(int saltation_order) {
  const Rgb c = saltation_colour(saltation_order);
  return {static_cast<unsigned char>(std::lround(255 * c[0])),
          static_cast<unsigned char>(std::lround(255 * c[1])),
          static_cast<unsigned char>(std::lround(255 * c[2]))};
}

struct Range {
  double lo = INFINITY, hi = -INFINITY;
  void add(std::span<const double> values, double scale = 1) {
    for (double v : values) {
      lo = std::min(lo, v * scale);
      hi = std::max(hi, v * scale);
    }
  }
};

void set_axis(vtkChartXY* chart, int which, const std::string& title, double lo, double hi,
              int label_px, int tick_px) {
  vtkAxis* axis = chart->GetAxis(which);
  axis->SetTitle(title);
  plain_text(axis->GetTitleProperties(), label_px, false);
  plain_text(axis->GetLabelProperties(), tick_px, false);
  axis->GetGridPen()->SetColor(205, 205, 205, 255);
  axis->SetBehavior(vtkAxis::FIXED);
  if (!(hi > lo)) hi = lo + 1;
  axis->SetRange(lo, hi);
}

// A line needs two points (VTK complains of one): the first frame draws axes only.
vtkPlot* add_series(vtkChartXY* chart, std::span<const double> x, std::span<const double> y,
                    double y_scale, const char* name, Colour colour, float width, bool points) {
  if (!points && x.size() < 2) return nullptr;
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> xs, ys;
  xs->SetName("x");
  ys->SetName(name);
  xs->SetNumberOfValues(vtkIdType(x.size()));
  ys->SetNumberOfValues(vtkIdType(y.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    xs->SetValue(vtkIdType(i), x[i]);
    ys->SetValue(vtkIdType(i), y[i] * y_scale);
  }
  table->AddColumn(xs);
  table->AddColumn(ys);
  vtkPlot* plot = chart->AddPlot(points ? vtkChart::POINTS : vtkChart::LINE);
  plot->SetInputData(table, 0, 1);
  plot->SetLabel(name);
  plot->SetColor(colour[0], colour[1], colour[2], 255);
  plot->SetWidth(width);
  if (auto* p = vtkPlotPoints::SafeDownCast(plot)) {
    p->SetMarkerStyle(points ? vtkPlotPoints::DIAMOND : vtkPlotPoints::NONE);
    p->SetMarkerSize(width * 4);
  }
  return plot;
}

}  // namespace

struct LivePlots::Impl {
  RenderOptions options;
  vtkNew<vtkContextActor> actor;
  vtkNew<vtkChartXY> velocity, lift, profile;
  int label_px = 11, tick_px = 10;

  Impl(const RenderOptions& opts, vtkRenderer* renderer) : options(opts) {
    const int strip = options.plot_height, width = options.width;
    tick_px = std::clamp(strip / 20, 9, 14);
    label_px = tick_px + 1;
    const bool velocity_on = options.plot_bead_velocity || options.plot_bulk_velocity;
    const int inset_w =
        options.profile_inset ? std::clamp(int(strip * 1.1), 160, std::max(160, width / 3)) : 0;
    const int charts = int(velocity_on) + int(options.plot_lift);
    const int chart_w = charts > 0 ? (width - inset_w) / charts : 0;
    int x0 = 0;
    const auto place = [&](vtkChartXY* chart, int w, const std::string& title) {
      chart->SetLayoutStrategy(vtkChart::FILL_RECT);
      chart->SetSize(vtkRectf(float(x0), 0.f, float(w), float(strip)));
      chart->SetTitle(title);
      plain_text(chart->GetTitleProperties(), label_px + 1, true);
      chart->GetLegend()->SetLabelSize(tick_px);
      chart->GetLegend()->GetBrush()->SetColor(255, 255, 255, 220);
      chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::LEFT);
      chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
      actor->GetScene()->AddItem(chart);
      x0 += w;
    };
    if (velocity_on) {
      place(velocity, chart_w,
            options.plot_bead_velocity ? "bead velocity (colour of the bead)" : "bulk velocity");
      velocity->SetShowLegend(options.plot_bulk_velocity && options.plot_bead_velocity);
    }
    if (options.plot_lift) place(lift, chart_w, "bead lift above the bottom wall");
    if (options.profile_inset) {
      place(profile, width - x0, "u(y)");
      profile->SetShowLegend(true);
    }
    actor->GetScene()->SetRenderer(renderer);
    renderer->AddActor(actor);
  }

  double time_axis_max(const PlotHistory& h) const {
    const double t = std::max(h.last_time_s(), 1e-3);
    return options.plot_time_max_s >= t ? options.plot_time_max_s : t;
  }

  void update_velocity(const PlotHistory& h, double vmax) {
    velocity->ClearPlots();
    Range y;
    y.add(std::array{0.0, vmax});
    const float width = std::max(1.5f, options.plot_height / 100.f);
    if (options.plot_bead_velocity) {
      for (const auto& [id, b] : h.beads()) {
        y.add(b.vx_m_s);
        vtkPlot* p = add_series(velocity, b.t_s, b.vx_m_s, 1, ("bead " + std::to_string(id)).c_str(),
                                bead_colour(b.saltation_order), width, false);
        if (p) p->SetLegendVisibility(false);
      }
    }
    if (options.plot_bulk_velocity && !h.bulk_t_s().empty()) {
      y.add(h.bulk_velocity_m_s());
      add_series(velocity, h.bulk_t_s(), h.bulk_velocity_m_s(), 1, "bulk flow", kBulkColour,
                 width + 1, false);
    }
    if (options.plot_bead_velocity && options.saltation_markers) {
      for (const auto& [id, b] : h.beads()) {
        const double ts = b.first_saltation_time_s;
        if (ts < 0 || b.t_s.empty()) continue;
        const double v = PlotHistory::vx_at(b, ts);
        vtkPlot* p = add_series(velocity, std::array{ts}, std::array{v}, 1,
                                ("saltation " + std::to_string(id)).c_str(),
                                bead_colour(b.saltation_order), width + 1, true);
        p->SetLegendVisibility(false);
      }
    }
    const double pad = 0.05 * (y.hi - y.lo);
    set_axis(velocity, vtkAxis::BOTTOM, "t (s)", 0, time_axis_max(h), label_px, tick_px);
    set_axis(velocity, vtkAxis::LEFT, "v_x (m/s)", y.lo - pad, y.hi + pad, label_px, tick_px);
  }

  void update_lift(const PlotHistory& h, const FrameData& f) {
    lift->ClearPlots();
    Range y;
    double diameter_mm = 1;
    for (const ParticleGlyph& p : f.particles) diameter_mm = std::max(diameter_mm, 2e3 * p.radius_m);
    y.add(std::array{0.0, diameter_mm});
    const float width = std::max(1.5f, options.plot_height / 100.f);
    for (const auto& [id, b] : h.beads()) {
      y.add(b.lift_m, 1e3);
      vtkPlot* p = add_series(lift, b.t_s, b.lift_m, 1e3, ("lift " + std::to_string(id)).c_str(),
                              bead_colour(b.saltation_order), width, false);
      if (p) p->SetLegendVisibility(false);
    }
    const double pad = 0.05 * (y.hi - y.lo);
    set_axis(lift, vtkAxis::BOTTOM, "t (s)", 0, time_axis_max(h), label_px, tick_px);
    set_axis(lift, vtkAxis::LEFT, "lift (mm)", y.lo - pad, y.hi + pad, label_px, tick_px);
  }

  void update_profile(const FrameData& f, double vmax) {
    profile->ClearPlots();
    const double x = profile_x_m(options, f);
    const int i = std::clamp(int(std::floor(x / f.dx_m)), 0, f.nx - 1);
    std::vector<double> y_mm(std::size_t(f.ny)), u(std::size_t(f.ny));
    Range ur;
    ur.add(std::array{0.0, vmax});
    for (int j = 0; j < f.ny; ++j) {
      y_mm[std::size_t(j)] = (j + 0.5) * f.dx_m * 1e3;
      u[std::size_t(j)] = f.ux_m_s[std::size_t(j) * f.nx + i];
    }
    ur.add(u);
    const float width = std::max(1.5f, options.plot_height / 100.f);
    char name[64];
    std::snprintf(name, sizeof name, "x = %.3f m", x);
    add_series(profile, u, y_mm, 1, name, {0, 0, 0}, width, false);
    if (f.reference_profile_m_s.size() == std::size_t(f.ny)) {
      ur.add(f.reference_profile_m_s);
      const std::string ref =
          f.reference_profile_name.empty() ? std::string("reference") : f.reference_profile_name;
      vtkPlot* p = add_series(profile, f.reference_profile_m_s, y_mm, 1, ref.c_str(),
                              kReferenceColour, width, false);
      if (p) p->GetPen()->SetLineType(vtkPen::DASH_LINE);
    }
    set_axis(profile, vtkAxis::BOTTOM, "u (m/s)", std::min(0.0, ur.lo), ur.hi * 1.05, label_px,
             tick_px);
    set_axis(profile, vtkAxis::LEFT, "y (mm)", 0, f.ny * f.dx_m * 1e3, label_px, tick_px);
  }
};

LivePlots::LivePlots(const RenderOptions& options, vtkRenderer* renderer)
    : impl_(std::make_unique<Impl>(options, renderer)) {}
LivePlots::~LivePlots() = default;

void LivePlots::update(const PlotHistory& history, const FrameData& frame, double velocity_max_m_s) {
  if (impl_->options.plot_bead_velocity || impl_->options.plot_bulk_velocity)
    impl_->update_velocity(history, velocity_max_m_s);
  if (impl_->options.plot_lift) impl_->update_lift(history, frame);
  if (impl_->options.profile_inset) impl_->update_profile(frame, velocity_max_m_s);
}

double LivePlots::profile_x_m(const RenderOptions& options, const FrameData& frame) {
  return options.profile_x_m >= 0 ? std::min(options.profile_x_m, frame.length_m())
                                  : 0.5 * frame.length_m();
}

}  // namespace pf::render
