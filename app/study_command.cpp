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
#include "app/dense_bed_study.hpp"
#include "app/drawing.hpp"
#include "app/scene_error.hpp"
#include "app/study_panels.hpp"
#include "app/study_report.hpp"
#include "app/validation_3d_study.hpp"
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
      {"dense-bed", [&] { return dense_bed_study(cases); }},
      {"validation-3d", [&] { return validation_3d_study(cases); }},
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
                 "stable-velocity, all, dense-bed, validation-3d\n",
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
