// StudyCases: the (diameter, flow velocity) cases of the study (docs/method.md
// section 8), run once each into DIR/cases/ and reused by every study.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pf::app {

struct CaseKey {
  CaseKey() = default;
  CaseKey(double diameter, double velocity, std::string scene = {})
      : diameter_m(diameter), velocity_m_s(velocity), scene_path(std::move(scene)) {}

  double diameter_m = 0;
  double velocity_m_s = 0;
  // A scene of its own (its diameter, flow and duration as written; the keys
  // above only label it), or empty: the study's base scene at (d, V).
  std::string scene_path;
  // With scene_path: the case's folder name (empty: the scene's stem) and --set overrides applied
  // after the study's own, so that several cases can share one scene.
  std::string name;
  std::vector<std::string> scene_overrides;
  bool operator<(const CaseKey& o) const {
    if (scene_path != o.scene_path) return scene_path < o.scene_path;
    if (name != o.name) return name < o.name;
    return diameter_m != o.diameter_m ? diameter_m < o.diameter_m : velocity_m_s < o.velocity_m_s;
  }
};

// One finished case, read back from its summary.json and particles.csv.
struct CaseResult {
  CaseKey key;
  std::string folder;
  std::string status;
  int saltation_count = 0;
  bool particle_1_saltated = false;
  double mean_particle_vx_m_s = 0;
  double stable_particle_vx_m_s = 0;
  bool stable_steady = false;
  std::vector<double> times_s;      // output samples
  std::vector<double> swarm_vx_m_s;  // mean v_x of the particles at each sample
  // The time of each frame, frames/frame_k.png at frame_times_s[k]: every sample's time, or every
  // n-th one with output.frame_interval_s = n output.interval_s (the case's scene echo).
  std::vector<double> frame_times_s;
  std::string last_frame;           // PNG path, empty when none
};

struct StudySettings {
  std::string base_scene = "scenes/validation.yaml";
  std::string out_dir;       // DIR (cases under DIR/cases)
  std::string executable;    // this program
  bool quick = false;
  int jobs = 0;              // 0: cores
  bool quiet = false;
};

// The case's last PNG frame (frame names sort in time order); empty when it has none.
std::string last_frame_in(const std::string& case_folder);

class StudyCases {
 public:
  explicit StudyCases(StudySettings settings);

  // Runs the cases not yet on disk (in parallel); returns the worst exit code.
  int ensure(const std::vector<CaseKey>& keys);
  CaseResult result(const CaseKey& key) const;
  // The overrides a case runs with (for the report).
  std::vector<std::string> overrides(const CaseKey& key) const;
  const StudySettings& settings() const { return settings_; }
  std::string folder(const CaseKey& key) const;

 private:
  StudySettings settings_;
};

}  // namespace pf::app
