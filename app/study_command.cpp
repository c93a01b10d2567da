// The study's tables and figures (see study_command.hpp).
#include "app/study_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

#include "app/atomic_file.hpp"
#include "app/drawing.hpp"
#include "app/scene_error.hpp"
#include "app/study_panels.hpp"
#include "engine/diag/linear_fit.hpp"
#include "render/line_chart.hpp"

namespace pf::app {

namespace fs = std::filesystem;

namespace {

// docs/method.md section 8.
const std::vector<double> kDiameters_m = {0.010, 0.012, 0.014, 0.016, 0.018, 0.020};
const std::vector<double> kVelocities_m_s = {1.0, 1.5, 2.0, 2.5, 3.0};

std::vector<CaseKey> grid(const std::vector<double>& diameters, const std::vector<double>& velocities) {
  std::vector<CaseKey> keys;
  for (double d : diameters)
    for (double v : velocities) keys.push_back({d, v});
  return keys;
}

std::string mm(double d) { return fmt::format("{:g}", d * 1e3); }

render::ChartSpec chart_spec(std::string title, std::string x_label, std::string y_label,
                             std::vector<render::ChartSeries> series, std::string note = "") {
  render::ChartSpec spec;
  spec.title = std::move(title);
  spec.x_label = std::move(x_label);
  spec.y_label = std::move(y_label);
  spec.series = std::move(series);
  spec.note = std::move(note);
  return spec;
}

std::string fit_note(const diag::LinearFit& f, const std::string& y, const std::string& x) {
  return fmt::format("fit: {} = {:.4f} {} {:+.4f}, R^2 = {:.3f}", y, f.slope, x, f.intercept, f.r_squared);
}

// Report text, the CSV tables and plots beside it, all written at the end.
class Report {
 public:
  Report(const StudyCases& cases, const std::string& name, const std::string& title)
      : cases_(cases), dir_(fs::path(cases.settings().out_dir) / name) {
    fs::create_directories(dir_);
    text_ = fmt::format("# {}\n\n", title);
    if (cases.settings().quick)
      text_ += "> **Quick run**: dx = 2 mm, dt = 2e-5 s, 0.25 s of physical time per case — for "
               "checking the pipeline, not for the study's numbers.\n\n";
    else
      text_ += "Full settings: dx = 1 mm, dt = 1e-5 s, 1.0 s of physical time per case, base scene "
               "`" + cases.settings().base_scene + "`.\n\n";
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
    for (double t : panel_times(end_s, 5))
      in_time.push_back(case_frame_at(one, t, fmt::format("{}, t = {:.2f} s", one_label, t)));
    panels("panels_in_time.png", in_time, "The beads of " + one_label + " at five times");
    std::vector<std::optional<PanelFrame>> at_once;
    for (const CaseResult& r : results)
      at_once.push_back(case_frame_at(r, end_s / 2, fmt::format("{}, t = {:.2f} s", case_label(r),
                                                                end_s / 2)));
    panels("panels_mid_run.png", at_once, "Every case half-way through the run");
  }
  void finish() {
    write_file_atomically((dir_ / "report.md").string(), text_);
    if (!cases_.settings().quiet) fmt::print(stderr, "wrote {}\n", (dir_ / "report.md").string());
  }

 private:
  const StudyCases& cases_;
  fs::path dir_;
  std::string text_;
};

render::ChartSeries velocity_curve(const CaseResult& r, const std::string& label) {
  render::ChartSeries s;
  s.name = label;
  s.x = r.times_s;
  s.y = r.swarm_vx_m_s;
  s.style = render::ChartSeries::Style::kLine;
  return s;
}

// "C" when the swarm accelerates hardest at the start (concave rise), "S"
// when the acceleration peaks later (an inflection: sigmoidal rise).
std::string curve_shape(const CaseResult& r) {
  const auto& v = r.swarm_vx_m_s;
  const auto& t = r.times_s;
  if (v.size() < 6) return "?";
  const auto peak = std::max_element(v.begin(), v.end()) - v.begin();
  if (peak < 3) return "?";
  double best = -1e300;
  std::size_t at = 0;
  for (std::size_t k = 1; k <= static_cast<std::size_t>(peak); ++k) {
    const double a = (v[k] - v[k - 1]) / (t[k] - t[k - 1]);
    if (a > best) {
      best = a;
      at = k;
    }
  }
  return at <= std::max<std::size_t>(1, peak / 10) ? "C" : "S";
}

// The two validation references (docs/validation.md): the lab's 25 beads in
// a pumped, steady flow, and the study's own 2D simulation of 5 beads.
constexpr double kLabBeadVelocity_m_s = 0.479;
constexpr double kStudySimulationBeadVelocity_m_s = 0.522;
constexpr const char* kLabScene = "scenes/validation-lab.yaml";

std::string signed_percent(double measured, double reference) {
  return fmt::format("{:+.1f}%", 100.0 * (measured / reference - 1.0));
}

int validation_study(StudyCases& cases) {
  const CaseKey study_key{0.020, 1.0, ""};
  const CaseKey lab_key{0.020, 1.0, kLabScene};
  const int code = cases.ensure({study_key, lab_key});
  const CaseResult study = cases.result(study_key);
  const CaseResult lab = cases.result(lab_key);
  Report report(cases, "validation", "Validation: 20 mm beads at 1.0 m/s, against the lab and the study");
  report.paragraph(
      "Two scenes, each against its own reference (docs/validation.md). **Lab** (`" +
      std::string(kLabScene) +
      "`): the experiment's steady flow, a pump holding the bulk velocity at 1.0 m/s, three beads "
      "spaced as 25 beads over 4 m; the lab timed 25 beads at a mean 0.479 m/s. **Study** (`" +
      cases.settings().base_scene +
      "`): the study's 2D set-up, five beads a radius apart, V = 1.0 m/s on the centreline, no "
      "pump; the study's own simulation gave 0.522 m/s. The error is that of the stable velocity "
      "(the mean over the last 20% of the samples), the beads' velocity once it has settled; the "
      "run mean, which includes the start from rest, is shown beside it. No model parameter was "
      "chosen by looking at these numbers.");
  const auto row = [](const std::string& name, const CaseResult& r, double reference) {
    return std::vector<std::string>{name, r.status, fmt::format("{:.3f}", reference),
                                    fmt::format("{:.4f}", r.mean_particle_vx_m_s),
                                    fmt::format("{:.4f}", r.stable_particle_vx_m_s),
                                    r.stable_steady ? "yes" : "no",
                                    signed_percent(r.stable_particle_vx_m_s, reference),
                                    fmt::format("{}", r.saltation_count)};
  };
  report.table("validation.csv",
               {"case", "status", "reference_m_s", "mean_vx_m_s", "stable_vx_m_s", "steady",
                "stable_error", "saltated"},
               {row("lab", lab, kLabBeadVelocity_m_s),
                row("study", study, kStudySimulationBeadVelocity_m_s)});
  const render::ChartSpec chart =
      chart_spec("Mean bead velocity, d = 20 mm, 1.0 m/s", "time (s)", "mean v_x (m/s)",
                 {velocity_curve(lab, "lab scene (pumped, 3 beads)"),
                  velocity_curve(study, "study scene (5 beads, no pump)")});
  report.chart("velocity.png", chart);
  report.stacked("final_frame.png", {lab, study}, "Final frames: the lab scene above, the study's below");
  report.figure_panels({lab, study}, study, "the study scene", [](const CaseResult& r) {
    return std::string(r.key.scene_path.empty() ? "study scene" : "lab scene");
  });
  report.finish();
  return code;
}

int picture_sweep(StudyCases& cases, const std::string& name, const std::string& title,
                  const std::vector<CaseKey>& keys, const std::string& varied) {
  const int code = cases.ensure(keys);
  Report report(cases, name, title);
  std::vector<CaseResult> results;
  std::vector<std::vector<std::string>> rows;
  for (const CaseKey& k : keys) {
    const CaseResult r = cases.result(k);
    results.push_back(r);
    rows.push_back({mm(k.diameter_m), fmt::format("{:g}", k.velocity_m_s), r.status,
                    fmt::format("{}", r.saltation_count), fmt::format("{:.4f}", r.mean_particle_vx_m_s)});
  }
  report.table(name + ".csv", {"d_mm", "V_m_s", "status", "saltating", "mean_vx_m_s"}, rows);
  report.stacked("stacked.png", results,
                 "Final frames, " + varied + " rising from top to bottom; particles coloured by "
                 "saltation order (1st red, 2nd yellow, 3rd green, never black)");
  const auto label = [](const CaseResult& r) {
    return fmt::format("d = {} mm, V = {:g} m/s", mm(r.key.diameter_m), r.key.velocity_m_s);
  };
  report.figure_panels(results, results.back(), label(results.back()), label);
  report.finish();
  return code;
}

int saltation_table(StudyCases& cases) {
  const auto keys = grid(kDiameters_m, kVelocities_m_s);
  const int code = cases.ensure(keys);
  Report report(cases, "saltation-table", "Number of saltating particles (of 5)");
  std::vector<std::string> header = {"d_mm"};
  for (double v : kVelocities_m_s) header.push_back(fmt::format("V={:g}", v));
  std::vector<std::vector<std::string>> rows;
  for (double d : kDiameters_m) {
    std::vector<std::string> row = {mm(d)};
    for (double v : kVelocities_m_s) {
      const CaseResult r = cases.result({d, v});
      row.push_back(r.status == "completed" ? fmt::format("{}", r.saltation_count) : r.status);
    }
    rows.push_back(row);
  }
  report.table("saltation_table.csv", header, rows);
  report.finish();
  return code;
}

int critical_velocity(StudyCases& cases) {
  // Bisection per diameter on [lo, hi] for the lowest V at which particle 1
  // saltates, all diameters advancing together so their cases run in parallel.
  const double tolerance = cases.settings().quick ? 0.25 : 0.1;
  struct Search {
    double d, lo, hi;
    bool found_hi;
  };
  std::vector<Search> searches;
  for (double d : kDiameters_m) searches.push_back({d, 0.5, 3.0, false});
  int code = 0;
  std::vector<CaseKey> ends;
  for (const Search& s : searches) {
    ends.push_back({s.d, s.lo});
    ends.push_back({s.d, s.hi});
  }
  code = std::max(code, cases.ensure(ends));
  for (Search& s : searches) {
    s.found_hi = cases.result({s.d, s.hi}).particle_1_saltated;
    // Cases already run (the saltation table's grid) narrow the bracket for free.
    for (double v : kVelocities_m_s) {
      const CaseResult r = cases.result({s.d, v});
      if (r.status != "completed" || !s.found_hi) continue;
      if (r.particle_1_saltated && v < s.hi) s.hi = v;
      if (!r.particle_1_saltated && v > s.lo && v < s.hi) s.lo = v;
    }
  }
  while (true) {
    std::vector<CaseKey> round;
    for (const Search& s : searches)
      if (s.found_hi && s.hi - s.lo > tolerance) round.push_back({s.d, 0.5 * (s.lo + s.hi)});
    if (round.empty()) break;
    code = std::max(code, cases.ensure(round));
    for (Search& s : searches) {
      if (!s.found_hi || s.hi - s.lo <= tolerance) continue;
      const double mid = 0.5 * (s.lo + s.hi);
      (cases.result({s.d, mid}).particle_1_saltated ? s.hi : s.lo) = mid;
    }
  }
  Report report(cases, "critical-velocity", "Critical velocity: lowest V at which particle 1 saltates");
  report.paragraph(fmt::format("Bisection on V in [0.5, 3.0] m/s to {:g} m/s; the critical velocity "
                               "is the upper end of the final bracket.", tolerance));
  std::vector<std::vector<std::string>> rows;
  std::vector<double> x, y;
  for (const Search& s : searches) {
    const bool saltated_at_lo = cases.result({s.d, 0.5}).particle_1_saltated;
    std::string value = !s.found_hi ? "> 3.0" : (saltated_at_lo ? "<= 0.5" : fmt::format("{:.3f}", s.hi));
    rows.push_back({mm(s.d), value});
    if (s.found_hi && !saltated_at_lo) {
      x.push_back(s.d * 1e3);
      y.push_back(s.hi);
    }
  }
  report.table("critical_velocity.csv", {"d_mm", "critical_V_m_s"}, rows);
  if (x.size() >= 2) {
    report.fitted_chart("critical_velocity.png", "Critical velocity against diameter", "d (mm)",
                        "V_c (m/s)", "critical velocity", x, y, "V_c", "d_mm");
  } else {
    report.paragraph("Fewer than two diameters have a bracketed critical velocity: no fit.");
  }
  report.finish();
  return code;
}

int velocity_curves(StudyCases& cases) {
  const std::vector<double> velocities = {1.0, 1.5};
  const int code = cases.ensure(grid(kDiameters_m, velocities));
  Report report(cases, "velocity-curves", "Mean particle velocity against time");
  std::vector<std::vector<std::string>> rows;
  for (double v : velocities) {
    render::ChartSpec chart =
        chart_spec(fmt::format("Mean particle velocity, V = {:g} m/s", v), "time (s)", "mean v_x (m/s)", {});
    for (double d : kDiameters_m) {
      const CaseResult r = cases.result({d, v});
      chart.series.push_back(velocity_curve(r, "d = " + mm(d) + " mm"));
      rows.push_back({mm(d), fmt::format("{:g}", v), curve_shape(r),
                      fmt::format("{:.4f}", r.stable_particle_vx_m_s)});
    }
    report.chart(fmt::format("velocity_v{:g}.png", v), chart);
  }
  report.paragraph("Shape: C when the swarm accelerates hardest at the start (concave rise), S when "
                   "the acceleration peaks later (sigmoidal).");
  report.table("velocity_curves.csv", {"d_mm", "V_m_s", "shape", "stable_vx_m_s"}, rows);
  report.finish();
  return code;
}

int stable_velocity(StudyCases& cases) {
  const auto keys = grid({0.010}, kVelocities_m_s);
  const int code = cases.ensure(keys);
  Report report(cases, "stable-velocity", "Stable particle velocity against flow velocity, d = 10 mm");
  std::vector<std::vector<std::string>> rows;
  std::vector<double> x, y;
  for (const CaseKey& k : keys) {
    const CaseResult r = cases.result(k);
    rows.push_back({fmt::format("{:g}", k.velocity_m_s), fmt::format("{:.4f}", r.stable_particle_vx_m_s),
                    r.stable_steady ? "yes" : "no"});
    if (r.status == "completed") {
      x.push_back(k.velocity_m_s);
      y.push_back(r.stable_particle_vx_m_s);
    }
  }
  report.table("stable_velocity.csv", {"V_m_s", "stable_vx_m_s", "steady"}, rows);
  if (x.size() >= 2) {
    report.fitted_chart("stable_velocity.png", "Stable particle velocity, d = 10 mm", "V (m/s)",
                        "stable v_x (m/s)", "stable velocity", x, y, "v_s", "V");
  }
  report.finish();
  return code;
}

}  // namespace

int study_command(const std::string& name, const StudySettings& settings) {
  StudyCases cases(settings);
  const std::map<std::string, std::function<int()>> studies = {
      {"validation", [&] { return validation_study(cases); }},
      {"flow-sweep",
       [&] {
         return picture_sweep(cases, "flow-sweep", "Flow sweep: d = 12 mm, V = 1.0 ... 3.0 m/s",
                              grid({0.012}, kVelocities_m_s), "V");
       }},
      {"diameter-sweep",
       [&] {
         return picture_sweep(cases, "diameter-sweep", "Diameter sweep: V = 3.0 m/s, d = 10 ... 20 mm",
                              grid(kDiameters_m, {3.0}), "d");
       }},
      {"saltation-table", [&] { return saltation_table(cases); }},
      {"critical-velocity", [&] { return critical_velocity(cases); }},
      {"velocity-curves", [&] { return velocity_curves(cases); }},
      {"stable-velocity", [&] { return stable_velocity(cases); }},
  };
  try {
    if (name == "all") {
      int worst = 0;
      // The table first: its 30 cases contain most of the other studies' cases.
      for (const char* n : {"saltation-table", "validation", "flow-sweep", "diameter-sweep",
                            "velocity-curves", "stable-velocity", "critical-velocity"})
        worst = std::max(worst, studies.at(n)());
      return worst;
    }
    const auto it = studies.find(name);
    if (it == studies.end()) {
      fmt::print(stderr,
                 "error: unknown study '{}'; expected one of validation, flow-sweep, "
                 "diameter-sweep, saltation-table, critical-velocity, velocity-curves, "
                 "stable-velocity, all\n",
                 name);
      return kExitBadInput;
    }
    return it->second();
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
}

}  // namespace pf::app
