// render_line_chart: a vtkChartXY in a vtkContextActor on a vtkGenericOpenGLRenderWindow over a
// fresh OSMesa context (platform.md recipe), read back into an Image.
#include "render/line_chart.hpp"

#include <vtkAutoInit.h>
#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "render/offscreen_window.hpp"
#include "render/osmesa_context.hpp"
#include "render/text_style.hpp"

// Factories (platform.md step 3). FrameRenderer registers the first two as well, but its object
// file is only linked into programs that use it; charts alone need their own. Without
// vtkRenderingContextOpenGL2 the chart has no 2-D context device and draws nothing.
VTK_MODULE_INIT(vtkRenderingOpenGL2);
VTK_MODULE_INIT(vtkRenderingFreeType);
VTK_MODULE_INIT(vtkRenderingContextOpenGL2);

namespace pf::render {
namespace {

constexpr std::array<std::array<unsigned char, 3>, 10> kPalette{{{31, 119, 180},
                                                                 {255, 127, 14},
                                                                 {44, 160, 44},
                                                                 {214, 39, 40},
                                                                 {148, 103, 189},
                                                                 {140, 86, 75},
                                                                 {227, 119, 194},
                                                                 {127, 127, 127},
                                                                 {188, 189, 34},
                                                                 {23, 190, 207}}};

std::string series_label(const ChartSeries& s, std::size_t index) {
  return "series " + std::to_string(index) + (s.name.empty() ? "" : " (\"" + s.name + "\")");
}

void validate(const ChartSpec& spec) {
  if (spec.width < kMinChartWidth || spec.height < kMinChartHeight) {
    throw std::invalid_argument("line chart \"" + spec.title + "\": size " +
                                std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                                " is below the minimum " + std::to_string(kMinChartWidth) + "x" +
                                std::to_string(kMinChartHeight));
  }
  if (spec.series.empty()) {
    throw std::invalid_argument("line chart \"" + spec.title + "\": no series to draw");
  }
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const ChartSeries& s = spec.series[k];
    if (s.x.size() != s.y.size()) {
      throw std::invalid_argument("line chart \"" + spec.title + "\": " + series_label(s, k) +
                                  " has " + std::to_string(s.x.size()) + " x values but " +
                                  std::to_string(s.y.size()) + " y values");
    }
    if (s.x.empty()) {
      throw std::invalid_argument("line chart \"" + spec.title + "\": " + series_label(s, k) +
                                  " has no points");
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        throw std::invalid_argument("line chart \"" + spec.title + "\": " + series_label(s, k) +
                                    " point " + std::to_string(i) + " is not finite");
      }
    }
  }
}

struct Bounds {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
};

// Data bounds widened by 4 % of the span (or by 1 / 5 % of |value| when the span is zero), so
// that markers on the extremes are not cut in half by the plot frame.
Bounds padded_bounds(const ChartSpec& spec) {
  Bounds b;
  for (const ChartSeries& s : spec.series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      b.x0 = std::min(b.x0, s.x[i]);
      b.x1 = std::max(b.x1, s.x[i]);
      b.y0 = std::min(b.y0, s.y[i]);
      b.y1 = std::max(b.y1, s.y[i]);
    }
  }
  for (auto [lo, hi] : {std::pair{&b.x0, &b.x1}, std::pair{&b.y0, &b.y1}}) {
    const double span = *hi - *lo;
    const double pad = span > 0 ? 0.04 * span : std::max(0.05 * std::abs(*lo), 1.0);
    *lo -= pad;
    *hi += pad;
  }
  return b;
}

// The plot corner that the fewest data cover (points, and samples along drawn lines), so that
// the legend hides as little as possible. Returns {horizontal, vertical} vtkChartLegend alignment.
std::pair<int, int> quiet_corner(const ChartSpec& spec, const Bounds& b) {
  constexpr double kCornerW = 0.4, kCornerH = 0.3;  // legend box, as a fraction of the plot
  constexpr int kSamplesPerSegment = 16;
  std::array<long, 4> hits{};  // top-right, top-left, bottom-right, bottom-left
  auto count = [&](double x, double y) {
    const double u = (x - b.x0) / (b.x1 - b.x0), v = (y - b.y0) / (b.y1 - b.y0);
    hits[0] += u > 1 - kCornerW && v > 1 - kCornerH;
    hits[1] += u < kCornerW && v > 1 - kCornerH;
    hits[2] += u > 1 - kCornerW && v < kCornerH;
    hits[3] += u < kCornerW && v < kCornerH;
  };
  for (const ChartSeries& s : spec.series) {
    const bool line = s.style != ChartSeries::Style::kPoints;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      count(s.x[i], s.y[i]);
      if (line && i + 1 < s.x.size()) {
        for (int k = 1; k < kSamplesPerSegment; ++k) {
          const double f = double(k) / kSamplesPerSegment;
          count(s.x[i] + f * (s.x[i + 1] - s.x[i]), s.y[i] + f * (s.y[i + 1] - s.y[i]));
        }
      }
    }
  }
  const auto best =
      std::min_element(hits.begin(), hits.end()) - hits.begin();  // ties: top-right first
  return {best % 2 == 0 ? vtkChartLegend::RIGHT : vtkChartLegend::LEFT,
          best < 2 ? vtkChartLegend::TOP : vtkChartLegend::BOTTOM};
}

}  // namespace

std::array<unsigned char, 3> chart_palette_colour(std::size_t index) {
  return kPalette[index % kPalette.size()];
}

Image render_line_chart(const ChartSpec& spec) {
  validate(spec);
  const int w = spec.width, h = spec.height;
  // Font sizes follow the smaller side: 600 px gives a 20 px title, 14 px labels.
  const int side = std::min(w, h);
  const int title_px = std::clamp(side / 30, 12, 32);
  const int note_px = std::clamp(side / 42, 10, 24);
  const int label_px = std::clamp(side / 42, 10, 24);
  const int tick_px = std::clamp(side / 50, 9, 20);
  const int pad = std::max(4, side / 100);
  const int header_px =
      (spec.title.empty() ? 0 : title_px + pad) + (spec.note.empty() ? 0 : note_px + pad) + pad;

  // Declared first so that it outlives (and is current for) every VTK object below.
  OsmesaContext context(w, h);

  vtkNew<vtkGenericOpenGLRenderWindow> window;
  configure_offscreen_window(window, w, h);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  window->AddRenderer(renderer);

  vtkNew<vtkChartXY> chart;
  chart->SetLayoutStrategy(vtkChart::FILL_RECT);  // below the header strip
  chart->SetSize(vtkRectf(0, 0, float(w), float(h - header_px)));
  chart->SetShowLegend(true);
  chart->GetLegend()->SetLabelSize(label_px);
  chart->GetLegend()->GetBrush()->SetColor(255, 255, 255, 220);
  const Bounds bounds = padded_bounds(spec);
  const auto [legend_h, legend_v] = quiet_corner(spec, bounds);
  chart->GetLegend()->SetHorizontalAlignment(legend_h);
  chart->GetLegend()->SetVerticalAlignment(legend_v);
  for (auto [which, title] : {std::pair{int(vtkAxis::BOTTOM), &spec.x_label},
                              std::pair{int(vtkAxis::LEFT), &spec.y_label}}) {
    vtkAxis* axis = chart->GetAxis(which);
    axis->SetTitle(*title);
    plain_text(axis->GetTitleProperties(), label_px, true);
    plain_text(axis->GetLabelProperties(), tick_px, false);
    axis->GetGridPen()->SetColor(220, 220, 220, 255);
    // Range: the padded data bounds (matplotlib-like margins); vtkAxis still places its ticks on
    // nice values inside them. Rounding the range itself out to ticks (vtkAxis::NiceMinMax) can
    // waste a third of the plot.
    const bool x_axis = which == int(vtkAxis::BOTTOM);
    const double lo = x_axis ? bounds.x0 : bounds.y0, hi = x_axis ? bounds.x1 : bounds.y1;
    axis->SetBehavior(vtkAxis::FIXED);
    axis->SetRange(lo, hi);
  }

  std::size_t auto_colour = 0;
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const ChartSeries& s = spec.series[k];
    vtkNew<vtkTable> table;
    vtkNew<vtkDoubleArray> xs, ys;
    xs->SetName("x");
    ys->SetName(s.name.empty() ? ("series " + std::to_string(k)).c_str() : s.name.c_str());
    xs->SetNumberOfValues(vtkIdType(s.x.size()));
    ys->SetNumberOfValues(vtkIdType(s.y.size()));
    std::copy(s.x.begin(), s.x.end(), xs->GetPointer(0));
    std::copy(s.y.begin(), s.y.end(), ys->GetPointer(0));
    table->AddColumn(xs);
    table->AddColumn(ys);

    const bool line = s.style != ChartSeries::Style::kPoints;
    vtkPlot* plot = chart->AddPlot(line ? vtkChart::LINE : vtkChart::POINTS);
    plot->SetInputData(table, 0, 1);
    plot->SetLabel(ys->GetName());
    const bool automatic = s.colour == std::array<unsigned char, 3>{0, 0, 0};
    const auto c = automatic ? chart_palette_colour(auto_colour++) : s.colour;
    plot->SetColor(c[0], c[1], c[2], 255);
    plot->SetWidth(std::max(1.5f, float(side) / 300));
    if (auto* points = vtkPlotPoints::SafeDownCast(plot)) {  // vtkPlotLine is a vtkPlotPoints too
      points->SetMarkerStyle(s.style == ChartSeries::Style::kLine ? vtkPlotPoints::NONE
                                                                  : vtkPlotPoints::CIRCLE);
      points->SetMarkerSize(std::max(5.f, float(side) / 80));
    }
  }

  vtkNew<vtkContextActor> chart_actor;
  chart_actor->GetScene()->AddItem(chart);
  chart_actor->GetScene()->SetRenderer(renderer);
  renderer->AddActor(chart_actor);

  // Title and note: centred text in the header strip (display coordinates, y up).
  vtkNew<vtkTextActor> title, note;
  int y_top = h - pad;
  for (auto [actor, text, size, bold] : {std::tuple{title.Get(), &spec.title, title_px, true},
                                         std::tuple{note.Get(), &spec.note, note_px, false}}) {
    if (text->empty()) continue;
    actor->SetInput(text->c_str());
    plain_text(actor->GetTextProperty(), size, bold);
    actor->GetTextProperty()->SetJustificationToCentered();
    actor->GetTextProperty()->SetVerticalJustificationToTop();
    actor->SetDisplayPosition(w / 2, y_top);
    renderer->AddActor2D(actor);
    y_top -= size + pad;
  }

  window->Render();
  return read_back(window, w, h);
}

void write_line_chart_png(const ChartSpec& spec, const std::string& path) {
  write_png(render_line_chart(spec), path);
}

}  // namespace pf::render
