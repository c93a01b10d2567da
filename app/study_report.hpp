// Report: a study's report.md, with its tables (each also a CSV beside it), charts and
// panels, written at the end (shared by the studies of study_command.cpp and dense_bed_study.cpp).
#pragma once

#include <fmt/format.h>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/atomic_file.hpp"
#include "app/drawing.hpp"
#include "app/study_cases.hpp"
#include "app/study_panels.hpp"
#include "engine/diag/linear_fit.hpp"
#include "render/line_chart.hpp"

namespace pf::app {

inline render::ChartSpec chart_spec(std::string title, std::string x_label, std::string y_label,
                             std::vector<render::ChartSeries> series, std::string note = "") {
  render::ChartSpec spec;
  spec.title = std::move(title);
  spec.x_label = std::move(x_label);
  spec.y_label = std::move(y_label);
  spec.series = std::move(series);
  spec.note = std::move(note);
  return spec;
}

// A case's mean particle velocity against time, as a chart line.
inline render::ChartSeries velocity_curve(const CaseResult& r, const std::string& label) {
  render::ChartSeries s;
  s.name = label;
  s.x = r.times_s;
  s.y = r.swarm_vx_m_s;
  s.style = render::ChartSeries::Style::kLine;
  return s;
}

// "+14.3%": measured against reference.
inline std::string signed_percent(double measured, double reference) {
  return fmt::format("{:+.1f}%", 100.0 * (measured / reference - 1.0));
}

inline std::string fit_note(const diag::LinearFit& f, const std::string& y, const std::string& x) {
  return fmt::format("fit: {} = {:.4f} {} {:+.4f}, R^2 = {:.3f}", y, f.slope, x, f.intercept, f.r_squared);
}

// Report text, the CSV tables and plots beside it, all written at the end.
class Report {
 public:
  // settings: the line under the title on the cases' settings; empty: the study's own.
  Report(const StudyCases& cases, const std::string& name, const std::string& title,
         const std::string& settings = "")
      : cases_(cases), dir_(std::filesystem::path(cases.settings().out_dir) / name) {
    std::filesystem::create_directories(dir_);
    text_ = fmt::format("# {}\n\n", title);
    if (!settings.empty())
      text_ += settings + "\n\n";
    else if (cases.settings().quick)
      text_ += "> **Quick run**: dx = 2 mm, dt = 2e-5 s, 0.25 s of physical time per case — for "
               "checking the pipeline, not for the study's numbers.\n\n";
    else
      text_ += "Full settings: dx = 1 mm, dt = 1e-5 s, 1.0 s of physical time per sweep case "
               "(a case with its own scene, such as the lab's, runs that scene's duration), base "
               "scene `" + cases.settings().base_scene + "`.\n\n";
  }
  void paragraph(const std::string& p) { text_ += p + "\n\n"; }
  void table(const std::string& csv_name, const std::vector<std::string>& header,
             const std::vector<std::vector<std::string>>& rows) {
    std::string csv = fmt::format("{}\n", fmt::join(header, ","));
    text_ += "| " + fmt::format("{}", fmt::join(header, " | ")) + " |\n|";
    for (std::size_t k = 0; k < header.size(); ++k) text_ += "---|";
    text_ += "\n";
    for (const auto& row : rows) {
      text_ += "| " + fmt::format("{}", fmt::join(row, " | ")) + " |\n";
      csv += fmt::format("{}\n", fmt::join(row, ","));
    }
    text_ += fmt::format("\n(CSV: [{0}]({0}))\n\n", csv_name);
    write_file_atomically((dir_ / csv_name).string(), csv);
  }
  void chart(const std::string& png_name, const render::ChartSpec& spec) {
    if (write_chart_png(spec, (dir_ / png_name).string()))
      text_ += fmt::format("![{}]({})\n\n", spec.title, png_name);
    else
      text_ += fmt::format("*{}: no chart, this build has no renderer.*\n\n", spec.title);
  }
  // Points, their least-squares line, and the fit in the text and on the chart.
  void fitted_chart(const std::string& png_name, const std::string& title, const std::string& x_label,
                    const std::string& y_label, const std::string& series, const std::vector<double>& x,
                    const std::vector<double>& y, const std::string& y_symbol,
                    const std::string& x_symbol) {
    const diag::LinearFit fit = diag::fit_line(x, y);
    paragraph(fit_note(fit, y_symbol, x_symbol));
    render::ChartSeries measured{series, x, y, render::ChartSeries::Style::kPoints, {}};
    render::ChartSeries line{"linear fit", {x.front(), x.back()},
                             {fit.slope * x.front() + fit.intercept, fit.slope * x.back() + fit.intercept},
                             render::ChartSeries::Style::kLine, {}};
    chart(png_name, chart_spec(title, x_label, y_label, {measured, line}, fit_note(fit, y_symbol, x_symbol)));
  }
  void stacked(const std::string& png_name, const std::vector<CaseResult>& results,
               const std::string& caption) {
    std::vector<std::string> last_frames;
    for (const CaseResult& r : results)
      if (!r.last_frame.empty()) last_frames.push_back(r.last_frame);
    if (!write_stacked_png(last_frames, (dir_ / png_name).string())) return;
    text_ += fmt::format("![{0}]({1})\n\n*{0}*\n\n", caption, png_name);
  }
  // A study figure panel: the frames given stacked, each under its label.
  void panels(const std::string& png_name, const std::vector<std::optional<PanelFrame>>& frames,
              const std::string& caption) {
    std::vector<std::string> pngs, labels;
    for (const auto& f : frames) {
      if (!f) continue;
      pngs.push_back(f->png);
      labels.push_back(f->label);
    }
    if (!write_labelled_stack_png(pngs, labels, (dir_ / png_name).string())) return;
    text_ += fmt::format("![{0}]({1})\n\n*{0}*\n\n", caption, png_name);
  }
  // Figure 9/10 style: the beads of one case at five times, and every case at mid-run.
  void figure_panels(const std::vector<CaseResult>& results, const CaseResult& one,
                     const std::string& one_label,
                     const std::function<std::string(const CaseResult&)>& case_label) {
    const double end_s = one.times_s.empty() ? 0.0 : one.times_s.back();
    std::vector<std::optional<PanelFrame>> in_time;
    for (double t : panel_times(end_s, 5)) in_time.push_back(case_frame_at(one, t, one_label));
    panels("panels_in_time.png", in_time, "The beads of " + one_label + " at five times");
    std::vector<std::optional<PanelFrame>> at_once;
    for (const CaseResult& r : results)
      at_once.push_back(case_frame_at(r, end_s / 2, case_label(r)));
    panels("panels_mid_run.png", at_once, "Every case half-way through the run");
  }
  void finish() {
    write_file_atomically((dir_ / "report.md").string(), text_);
    if (!cases_.settings().quiet) fmt::print(stderr, "wrote {}\n", (dir_ / "report.md").string());
  }

 private:
  const StudyCases& cases_;
  std::filesystem::path dir_;
  std::string text_;
};

}  // namespace pf::app
