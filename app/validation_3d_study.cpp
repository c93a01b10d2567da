// The lab's validation in 3D (see validation_3d_study.hpp).
#include "app/validation_3d_study.hpp"

#include <fmt/format.h>

#include <string>
#include <vector>

#include "app/study_report.hpp"

namespace pf::app {

namespace {

// docs/validation.md: the lab timed 25 beads at a mean 0.479 m/s; the study's own 2D
// simulation of its five beads gave 0.522 m/s.
constexpr double kLabBeadVelocity_m_s = 0.479;
constexpr double kStudySimulationBeadVelocity_m_s = 0.522;
constexpr const char* kLab2dScene = "scenes/validation-lab.yaml";
constexpr const char* kLab3dScene = "scenes/pipe3d-lab.yaml";
constexpr const char* kStudy3dScene = "scenes/pipe3d-validation.yaml";

// --quick: the pipeline on a coarse 3D pipe (dx = 5 mm: 20 cells across, a 20 mm sphere 4 cells
// wide) for 0.05 s, after the study's own quick settings (which are 2D's).
const std::vector<std::string> kQuick3d = {"lattice.dx_m=0.005", "lattice.dt_s=2.5e-4",
                                           "run.duration_s=0.05", "output.interval_s=0.005"};

// Full: as long as each set-up's 2D case (the lab scene 2 s, the study's 1 s); the 3D scenes'
// own default is a short check.
CaseKey case_3d(const StudyCases& cases, const char* scene, const char* name, double duration_s) {
  CaseKey k{0.020, 1.0, scene};
  k.name = name;
  k.scene_overrides = cases.settings().quick
                          ? kQuick3d
                          : std::vector<std::string>{fmt::format("run.duration_s={:g}", duration_s)};
  return k;
}

}  // namespace

int validation_3d_study(StudyCases& cases) {
  const CaseKey lab_2d{0.020, 1.0, kLab2dScene};
  const CaseKey study_2d{0.020, 1.0, ""};
  const CaseKey lab_3d = case_3d(cases, kLab3dScene, "lab3d", 2.0);
  const CaseKey study_3d = case_3d(cases, kStudy3dScene, "study3d", 1.0);
  const int code = cases.ensure({lab_3d, study_3d, lab_2d, study_2d});
  const CaseResult lab3 = cases.result(lab_3d), study3 = cases.result(study_3d);
  const CaseResult lab2 = cases.result(lab_2d), study2 = cases.result(study_2d);
  Report report(cases, "validation-3d",
                "Validation in 3D: 20 mm spheres at 1.0 m/s in the round pipe, against the lab, "
                "the study and the 2D model",
                cases.settings().quick
                    ? "> **Quick run**: 3D at dx = 5 mm, dt = 2.5e-4 s, 0.05 s; 2D at the study's "
                      "quick settings — for checking the pipeline, not for the numbers."
                    : "3D: dx = 2 mm (50 cells across, a sphere 10 cells wide), dt = 0.1 ms; 2D: "
                      "dx = 1 mm, dt = 1e-5 s, as `pipeflow study validation`. The lab scenes run "
                      "2 s, the study's 1 s.");
  report.paragraph(
      "The two set-ups of `pipeflow study validation`, each in 2D (disks in the study's slab) and "
      "in 3D (spheres in the round pipe). **Lab** (`" + std::string(kLab3dScene) +
      "`): a pump holds the bulk velocity at 1.0 m/s and the spheres are spaced as the lab fed "
      "them; the lab timed 25 beads at a mean 0.479 m/s. **Study** (`" + std::string(kStudy3dScene) +
      "`): five spheres a radius apart on the pipe bottom, V = 1.0 m/s on the centreline, no "
      "pump; the study's 2D simulation gave 0.522 m/s. The error is that of the stable velocity "
      "(the mean over the last 20% of the samples). No model parameter was chosen by looking at "
      "these numbers; the 3D spheres are their own hydrodynamic bodies (the 2D disk-for-sphere "
      "mapping does not apply).");
  const auto row = [](const std::string& name, const std::string& geometry, const CaseResult& r,
                      double reference) {
    return std::vector<std::string>{name, geometry, r.status, fmt::format("{:.3f}", reference),
                                    fmt::format("{:.4f}", r.mean_particle_vx_m_s),
                                    fmt::format("{:.4f}", r.stable_particle_vx_m_s),
                                    r.stable_steady ? "yes" : "no",
                                    signed_percent(r.stable_particle_vx_m_s, reference),
                                    fmt::format("{}", r.saltation_count)};
  };
  report.table("validation_3d.csv",
               {"case", "geometry", "status", "reference_m_s", "mean_vx_m_s", "stable_vx_m_s",
                "steady", "stable_error", "saltated"},
               {row("lab", "pipe3d", lab3, kLabBeadVelocity_m_s),
                row("lab", "channel2d", lab2, kLabBeadVelocity_m_s),
                row("study", "pipe3d", study3, kStudySimulationBeadVelocity_m_s),
                row("study", "channel2d", study2, kStudySimulationBeadVelocity_m_s)});
  report.chart("velocity.png",
               chart_spec("Mean bead velocity, d = 20 mm, 1.0 m/s", "time (s)", "mean v_x (m/s)",
                          {velocity_curve(lab3, "lab, 3D spheres"),
                           velocity_curve(lab2, "lab, 2D disks"),
                           velocity_curve(study3, "study, 3D spheres"),
                           velocity_curve(study2, "study, 2D disks")}));
  report.stacked("final_frame.png", {lab3, study3},
                 "Final frames in 3D: the lab scene above, the study's below (the mid-plane, "
                 "each sphere drawn where it projects onto it)");
  report.finish();
  return code;
}

}  // namespace pf::app
