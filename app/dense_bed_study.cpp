// The dense-bed study (see dense_bed_study.hpp).
#include "app/dense_bed_study.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iterator>
#include <map>
#include <numeric>
#include <string>
#include <vector>

#include "app/csv_table.hpp"
#include "app/json_file.hpp"
#include "app/scene_loader.hpp"
#include "app/study_report.hpp"
#include "engine/dem/contact_stiffness.hpp"
#include "engine/diag/bed_load_laws.hpp"

namespace pf::app {

namespace fs = std::filesystem;

namespace {

constexpr const char* kBedScene = "scenes/dense-bed.yaml";
// The scene's bed: 300 beads of 6-10 mm. Other sizes keep its height: count x d^2 constant.
constexpr int kSceneBeads = 300;
constexpr double kSceneMeanDiameter_m = 0.008;
constexpr double kDuration_s = 0.15;
constexpr double kQuickDuration_s = 0.03;
// Random packings of spheres: 0.36 (close) to 0.40 (loose), the range a 3D bed would have.
constexpr double kSpherePorosityLow = 0.36, kSpherePorosityHigh = 0.40;

struct BedCase {
  double velocity_m_s;
  double min_diameter_m, max_diameter_m;
  double mean_diameter_m() const { return 0.5 * (min_diameter_m + max_diameter_m); }
};

// The flow sweep at the scene's sizes, then two other sizes at V = 2 m/s.
const std::vector<BedCase> kCases = {{0.5, 0.006, 0.010}, {1.0, 0.006, 0.010}, {2.0, 0.006, 0.010},
                                     {3.0, 0.006, 0.010}, {2.0, 0.005, 0.008}, {2.0, 0.010, 0.014}};

// Each case on three deposits of the same sizes: one 300-bead bed's packing moves q* by up to 40%
// at the same V (docs/study/README.md). The quick run keeps the first.
constexpr std::uint64_t kSeeds[] = {1, 2, 3};

std::vector<std::uint64_t> seeds(bool quick) {
  return quick ? std::vector<std::uint64_t>{kSeeds[0]}
               : std::vector<std::uint64_t>(std::begin(kSeeds), std::end(kSeeds));
}

int bead_count(const BedCase& c, bool quick) {
  const double ratio = kSceneMeanDiameter_m / c.mean_diameter_m();
  const int count = static_cast<int>(std::lround(kSceneBeads * ratio * ratio));
  return quick ? std::max(10, count / 10) : count;
}

// What the contact stiffness of a case depends on besides its V, from the base scene.
struct BedMaterial {
  double particle_density_kg_m3;
  double slab_thickness_m;
};

BedMaterial scene_material() {
  const sim::SimulationConfig base = load_scene(kBedScene).simulation;
  return {base.particles.density_kg_m3, base.lattice.thickness_m};
}

CaseKey case_key(const BedCase& c, std::uint64_t seed, bool quick, const BedMaterial& material) {
  CaseKey k(c.mean_diameter_m(), c.velocity_m_s, kBedScene);
  k.name = fmt::format("bed_d{:g}-{:g}mm_v{:g}_s{}", 1e3 * c.min_diameter_m, 1e3 * c.max_diameter_m,
                       c.velocity_m_s, seed);
  const double stiffness_N_m = dem::bed_contact_stiffness_N_m(
      material.particle_density_kg_m3, material.slab_thickness_m, c.velocity_m_s);
  const double duration_s = quick ? kQuickDuration_s : kDuration_s;
  k.scene_overrides = {
      fmt::format("name=dense-bed-d{:g}mm-v{:g}", 1e3 * c.mean_diameter_m(), c.velocity_m_s),
      fmt::format("initial_flow.velocity_m_s={:g}", c.velocity_m_s),
      fmt::format("drive.target_bulk_velocity_m_s={:g}", c.velocity_m_s),
      // The scene's overlap criterion at this case's V (docs/method.md section 10).
      fmt::format("contact.normal_stiffness_N_m={}", stiffness_N_m),
      fmt::format("contact.tangential_stiffness_N_m={}", stiffness_N_m),
      fmt::format("particles.count={}", bead_count(c, quick)),
      fmt::format("particles.bed.min_diameter_m={:g}", c.min_diameter_m),
      fmt::format("particles.bed.max_diameter_m={:g}", c.max_diameter_m),
      fmt::format("particles.bed.seed={}", seed), fmt::format("run.duration_s={:g}", duration_s),
      fmt::format("output.interval_s={:g}", quick ? 0.005 : 0.01),
      // The report shows each case's last frame only: the first and the last are rendered.
      fmt::format("output.frame_interval_s={:g}", duration_s)};
  return k;
}

// What a finished case says about its bed (summary.json "bed", bed_profile.csv).
struct BedResult {
  std::string status = "missing";
  int beads = 0;
  double median_diameter_m = 0;
  bool settled = false;
  double initial_porosity = 0, initial_surface_m = 0;
  double friction = 0;  // the contacts' Coulomb mu, the floor's too
  double hydrodynamic_radius_ratio = 1;
  double dx_m = 1e-3;
  // The case's own material (its summary's scene), for the Einstein number.
  double particle_density_kg_m3 = 0, fluid_density_kg_m3 = 0, gravity_m_s2 = 0;
  double shields = 0, transport_m2_s = 0, transport_kg_s = 0, saltating_fraction = 0;
  double porosity = 0, bed_shear_Pa = 0, mean_vx_m_s = 0;
  // Mean bead v_x per layer over the second half of the run: layer mid-height (m) -> v_x.
  std::map<double, double> profile;
  std::string last_frame;
};

BedResult read_bed_result(const StudyCases& cases, const CaseKey& key) {
  BedResult r;
  const fs::path folder = cases.folder(key);
  const nlohmann::json s = read_json_file(folder / "summary.json");
  if (s.is_null()) return r;
  r.status = s.value("status", "unknown");
  const nlohmann::json& bed = s["bed"];
  if (!bed.is_object()) return r;
  r.beads = bed.value("beads", 0);
  r.median_diameter_m = bed.value("median_diameter_m", 0.0);
  r.settled = bed.contains("settling") && bed["settling"].value("at_rest", false);
  if (bed.contains("initial")) {
    r.initial_porosity = bed["initial"].value("porosity", 0.0);
    r.initial_surface_m = bed["initial"].value("surface_height_m", 0.0);
  }
  r.friction = s["scene"]["contact"].value("friction", 0.0);
  r.hydrodynamic_radius_ratio = s["scene"]["coupling"].value("hydrodynamic_radius_ratio", 1.0);
  r.dx_m = s["scene"]["lattice"].value("dx_m", 1e-3);
  r.particle_density_kg_m3 = s["scene"]["particles"].value("density_kg_m3", 0.0);
  r.fluid_density_kg_m3 = s["scene"]["fluid"].value("density_kg_m3", 0.0);
  if (const nlohmann::json& g = s["scene"]["gravity_m_s2"]; g.is_array() && g.size() == 2)
    r.gravity_m_s2 = std::hypot(g[0].get<double>(), g[1].get<double>());
  const nlohmann::json& m = bed["second_half_means"];
  r.shields = m.value("shields_number", 0.0);
  r.transport_m2_s = m.value("transport_m2_s", 0.0);
  r.transport_kg_s = m.value("transport_kg_s", 0.0);
  r.saltating_fraction = m.value("saltating_fraction", 0.0);
  r.porosity = m.value("porosity", 0.0);
  r.bed_shear_Pa = m.value("bed_shear_Pa", 0.0);
  r.mean_vx_m_s = m.value("mean_vx_m_s", 0.0);

  const CsvTable profile = read_csv_table((folder / "bed_profile.csv").string());
  const int time = profile.column("time_s"), bottom = profile.column("bottom_m"),
            top = profile.column("top_m"), vx = profile.column("mean_vx_m_s");
  if (time >= 0 && bottom >= 0 && top >= 0 && vx >= 0 && !profile.rows.empty()) {
    const double half_s = 0.5 * profile.rows.back()[time];
    std::map<double, std::pair<double, int>> sums;
    for (const auto& row : profile.rows) {
      if (row[time] < half_s) continue;
      auto& [sum, n] = sums[0.5 * (row[bottom] + row[top])];
      sum += row[vx];
      ++n;
    }
    for (const auto& [height, sum_n] : sums) r.profile[height] = sum_n.first / sum_n.second;
  }
  r.last_frame = last_frame_in(folder.string());
  return r;
}

// The Shields number at which the fluid's shear on the bed surface equals the Coulomb friction of
// the whole bed's buoyant weight on the pipe floor, mu (1 - eps) h_b (rho_s - rho_f) g: beyond it
// the bed can slide as a plug (Wilson's sliding bed in pipelines), which no bed-load law for a
// bed on a fixed sub-bed describes.
double sliding_shields(const BedResult& r) {
  return r.median_diameter_m > 0
             ? r.friction * (1 - r.initial_porosity) * r.initial_surface_m / r.median_diameter_m
             : 0.0;
}

double einstein(const BedResult& r) {
  return diag::einstein_number(r.transport_m2_s, r.particle_density_kg_m3, r.fluid_density_kg_m3,
                               r.gravity_m_s2, r.median_diameter_m);
}

// Kozeny-Carman: permeability proportional to eps^3 / (1 - eps)^2 at the same grain size.
double kozeny_carman(double porosity) {
  return porosity * porosity * porosity / ((1 - porosity) * (1 - porosity));
}

std::string label(const BedCase& c) {
  return fmt::format("V = {:g} m/s, d = {:g}-{:g} mm", c.velocity_m_s, 1e3 * c.min_diameter_m,
                     1e3 * c.max_diameter_m);
}

// "mean (min-max)" of the values, or the one value.
std::string mean_and_range(const std::vector<double>& values, const char* format) {
  const double mean = std::accumulate(values.begin(), values.end(), 0.0) / values.size();
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  const std::string m = fmt::format(fmt::runtime(format), mean);
  if (values.size() < 2) return m;
  return fmt::format("{} ({}-{})", m, fmt::format(fmt::runtime(format), *low),
                     fmt::format(fmt::runtime(format), *high));
}

}  // namespace

int dense_bed_study(StudyCases& cases) {
  const bool quick = cases.settings().quick;
  const std::vector<std::uint64_t> bed_seeds = seeds(quick);
  std::vector<CaseKey> keys;  // case by case, each case's seeds in order
  const BedMaterial material = scene_material();
  for (const BedCase& c : kCases)
    for (const std::uint64_t seed : bed_seeds) keys.push_back(case_key(c, seed, quick, material));
  const int code = cases.ensure(keys);

  const std::string settings =
      quick
          ? "> **Quick run**: dx = 2 mm, dt = 2e-5 s, a tenth of the beads, 0.03 s per case — "
            "for checking the pipeline, not for the numbers."
          : fmt::format(
                "Base scene `{}` (0.5 m x 0.1 m pipe, dx = 1 mm, dt = 1e-5 s, pump at "
                "bulk V, regularized BGK with LES and the mixing-length wall model), "
                "{:g} s per case; beds of {} beads of 6-10 mm and as many of the other "
                "sizes as keep the same bed height (count x d^2 fixed). Contact "
                "stiffness k_n = k_t by the scene's overlap criterion at each case's V "
                "(overlaps below 0.5% of d at an impact of 2 V, k = rho_p pi t (2 V)^2 "
                "/ (4 beta^2): 8.3e4 N/m at 0.5 m/s, 3.0e6 N/m at 3 m/s; docs/method.md "
                "section 10). Each case runs on {} deposits (bed seeds {}), which "
                "differ in packing only. Rates and the Shields number are means over "
                "the second half of each run.",
                kBedScene, kDuration_s, kSceneBeads, bed_seeds.size(), fmt::join(bed_seeds, ", "));
  Report report(cases, "dense-bed", "Dense beds: transport against the Shields number", settings);

  const std::size_t per_case = bed_seeds.size();
  std::vector<BedResult> results;  // in the keys' order
  for (const CaseKey& k : keys) results.push_back(read_bed_result(cases, k));
  const auto result_of = [&](std::size_t case_index, std::size_t seed_index) -> const BedResult& {
    return results[case_index * per_case + seed_index];
  };

  std::vector<std::vector<std::string>> rows;
  std::vector<double> theta, q_star;
  for (std::size_t n = 0; n < kCases.size(); ++n) {
    const BedCase& c = kCases[n];
    for (std::size_t s = 0; s < per_case; ++s) {
      const BedResult& r = result_of(n, s);
      const double q = einstein(r);
      rows.push_back(
          {fmt::format("{:g}", c.velocity_m_s),
           fmt::format("{:g}-{:g}", 1e3 * c.min_diameter_m, 1e3 * c.max_diameter_m),
           fmt::format("{}", bed_seeds[s]), fmt::format("{:.2f}", 1e3 * r.median_diameter_m),
           fmt::format("{}", r.beads), r.status, r.settled ? "yes" : "no",
           fmt::format("{:.3f}", r.bed_shear_Pa), fmt::format("{:.4f}", r.shields),
           fmt::format("{:.3f}", sliding_shields(r)), fmt::format("{:.3e}", r.transport_m2_s),
           fmt::format("{:.4f}", q), fmt::format("{:.4f}", diag::meyer_peter_mueller(r.shields)),
           fmt::format("{:.4f}", diag::wong_parker(r.shields)),
           fmt::format("{:.3f}", r.mean_vx_m_s), fmt::format("{:.1f}", 100 * r.saltating_fraction),
           fmt::format("{:.3f}", r.porosity)});
      if (r.status == "completed") {
        theta.push_back(r.shields);
        q_star.push_back(q);
      }
    }
  }
  report.paragraph(
      "q_s is the beads' area flux per unit width (m^2/s, the 2D bed-load rate: the sum of "
      "pi r^2 v_x / L), q* = q_s / (sqrt(R g d50) d50) with R = 1.65, theta = tau_b / ((rho_s - "
      "rho_f) g d50), and tau_b the bed's share of the pump's pressure gradient, "
      "G (D - h_b) - tau_top (docs/method.md section 10). theta_slide = mu (1 - eps) h_b / d50 "
      "is the Shields number at which that shear equals the Coulomb friction (mu of the "
      "contacts) of the whole bed's buoyant weight on the pipe floor: near it the bed can "
      "slide as a plug, the sliding bed of slurry pipelines, which a law for grains moving "
      "over a fixed sub-bed does not describe. MPM: Meyer-Peter & Mueller 1948, "
      "q* = 8 (theta - 0.047)^1.5; WP: Wong & Parker 2006, q* = 3.97 (theta - 0.0495)^1.5.");
  report.table("dense_bed.csv",
               {"V_m_s", "d_mm", "seed", "d50_mm", "beads", "status", "settled", "tau_b_Pa",
                "theta", "theta_slide", "q_s_m2_s", "q_star", "q_star_MPM", "q_star_WP",
                "bead_vx_m_s", "saltating_pct", "porosity"},
               rows);

  if (!theta.empty()) {
    const double top = std::max(0.1, 1.1 * *std::max_element(theta.begin(), theta.end()));
    std::vector<double> law_theta, mpm, wp;
    for (int k = 0; k <= 60; ++k) {
      const double t = top * k / 60.0;
      law_theta.push_back(t);
      mpm.push_back(diag::meyer_peter_mueller(t));
      wp.push_back(diag::wong_parker(t));
    }
    report.chart(
        "transport_law.png",
        chart_spec(
            "Bed-load rate against the Shields number", "theta", "q*",
            {{"pipeflow (2D disks)", theta, q_star, render::ChartSeries::Style::kPoints, {}},
             {"Meyer-Peter & Mueller 1948", law_theta, mpm, render::ChartSeries::Style::kLine, {}},
             {"Wong & Parker 2006", law_theta, wp, render::ChartSeries::Style::kLine, {}}}));
    std::string ratios;
    for (std::size_t n = 0; n < kCases.size(); ++n) {
      std::vector<double> shields, slide, q, to_wp, to_mpm;
      for (std::size_t s = 0; s < per_case; ++s) {
        const BedResult& r = result_of(n, s);
        if (r.status != "completed") continue;
        shields.push_back(r.shields);
        slide.push_back(sliding_shields(r) > 0 ? r.shields / sliding_shields(r) : 0.0);
        q.push_back(einstein(r));
        const double wp_q = diag::wong_parker(r.shields);
        if (wp_q > 0) {
          to_wp.push_back(einstein(r) / wp_q);
          to_mpm.push_back(einstein(r) / diag::meyer_peter_mueller(r.shields));
        }
      }
      if (shields.empty()) continue;
      ratios += fmt::format(
          "- {}: theta = {} ({} theta_slide), q* = {}; {}\n", label(kCases[n]),
          mean_and_range(shields, "{:.3f}"), mean_and_range(slide, "{:.2f}"),
          mean_and_range(q, "{:.4f}"),
          to_wp.size() == shields.size()
              ? fmt::format("{} x Wong & Parker, {} x MPM", mean_and_range(to_wp, "{:.2f}"),
                            mean_and_range(to_mpm, "{:.2f}"))
              : "below both laws' threshold in some beds (they give no transport)");
    }
    report.paragraph((per_case > 1 ? fmt::format("Each case against the laws at its own theta, "
                                                 "the mean over its {} beds (and their range):",
                                                 per_case)
                                   : std::string("Each case against the laws at its own theta:")) +
                     "\n\n" + ratios);
  }

  std::vector<render::ChartSeries> profiles;
  for (std::size_t n = 0; n < kCases.size(); ++n) {
    if (kCases[n].min_diameter_m != kCases.front().min_diameter_m) continue;
    // The beds' layers share their heights (the same sizes): the mean over the beds per layer.
    std::map<double, std::pair<double, int>> layers;
    for (std::size_t s = 0; s < per_case; ++s)
      for (const auto& [height_m, vx] : result_of(n, s).profile) {
        layers[height_m].first += vx;
        ++layers[height_m].second;
      }
    if (layers.empty()) continue;
    render::ChartSeries series{fmt::format("V = {:g} m/s", kCases[n].velocity_m_s),
                               {},
                               {},
                               render::ChartSeries::Style::kLinePoints,
                               {}};
    for (const auto& [height_m, sum_n] : layers) {
      series.x.push_back(sum_n.first / sum_n.second);
      series.y.push_back(1e3 * height_m);
    }
    profiles.push_back(series);
  }
  if (!profiles.empty())
    report.chart(
        "bed_velocity_profiles.png",
        chart_spec("Bead velocity against height, d = 6-10 mm (second half, mean of the beds)",
                   "mean bead v_x (m/s)", "height above the bottom wall (mm)", profiles));

  // The 2D limit: a disk bed packs denser than a sphere bed, and its pores are slits.
  double porosity_sum = 0, smallest_d50 = INFINITY;
  int porosity_n = 0;
  for (const BedResult& r : results)
    if (r.initial_porosity > 0) {
      porosity_sum += r.initial_porosity;
      ++porosity_n;
      smallest_d50 = std::min(smallest_d50, r.median_diameter_m);
    }
  if (porosity_n > 0) {
    const double eps = porosity_sum / porosity_n;
    const double ratio = results.front().hydrodynamic_radius_ratio;
    // The fluid sees each disk at radius ratio x R: its solid fraction scales with ratio^2.
    const double hydraulic_eps = 1 - ratio * ratio * (1 - eps);
    const double throat_m = (1 - ratio) * smallest_d50;  // 2 (R - r_h) between touching disks
    report.paragraph(fmt::format(
        "**The 2D limit, measured.** The deposited disk beds have a porosity of {:.3f} (mean of "
        "the {} beds before the flow starts), against {:.2f}-{:.2f} for random packings of "
        "spheres: disks pack denser, and every pore is a slit through the slab's whole "
        "thickness, closed where two disks touch. The fluid sees each disk at {:.3f} R "
        "(`coupling.hydrodynamic_radius_ratio`, the disk-for-sphere mapping of "
        "docs/validation.md), so the bed's porosity as the fluid sees it is 1 - {:.3f}^2 (1 - "
        "{:.3f}) = {:.3f}, and two touching disks leave a throat of 2 (R - r_h) = {:.2f} mm "
        "for the smallest median size ({:.1f} lattice cells at dx = {:g} mm). By porosity alone "
        "(Kozeny-Carman, permeability proportional to eps^3 / (1 - eps)^2) the mapped bed would "
        "be {:.1f}-{:.1f} times as permeable as a sphere bed; but its seepage runs through "
        "throats one or two cells wide, which the lattice does not resolve, and through "
        "channels that a 3D bed would connect in a second direction. The seepage through these "
        "beds is therefore the least trustworthy part of the 2D model.",
        eps, porosity_n, kSpherePorosityLow, kSpherePorosityHigh, ratio, ratio, eps, hydraulic_eps,
        1e3 * throat_m, throat_m / results.front().dx_m, 1e3 * results.front().dx_m,
        kozeny_carman(hydraulic_eps) / kozeny_carman(kSpherePorosityHigh),
        kozeny_carman(hydraulic_eps) / kozeny_carman(kSpherePorosityLow)));
  }
  std::vector<CaseResult> frames;  // each case's first bed
  for (std::size_t n = 0; n < kCases.size(); ++n) {
    CaseResult c;
    c.last_frame = result_of(n, 0).last_frame;
    frames.push_back(c);
  }
  report.stacked("beds_at_the_end.png", frames,
                 fmt::format("Every case's last frame (bed seed {}), in the table's order",
                             bed_seeds.front()));
  report.finish();
  return code;
}

}  // namespace pf::app
