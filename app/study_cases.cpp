// Study cases on disk (see study_cases.hpp).
#include "app/study_cases.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "app/case_runner.hpp"
#include "app/csv_table.hpp"
#include "app/json_file.hpp"
#include "app/output_cadence.hpp"
#include "app/study_panels.hpp"

namespace pf::app {

namespace fs = std::filesystem;

StudyCases::StudyCases(StudySettings settings) : settings_(std::move(settings)) {}

std::string StudyCases::folder(const CaseKey& k) const {
  if (!k.scene_path.empty())
    return (fs::path(settings_.out_dir) / "cases" /
            (k.name.empty() ? fs::path(k.scene_path).stem() : fs::path(k.name)))
        .string();
  return (fs::path(settings_.out_dir) / "cases" /
          fmt::format("d{:g}mm_v{:g}", k.diameter_m * 1e3, k.velocity_m_s))
      .string();
}

std::vector<std::string> StudyCases::overrides(const CaseKey& k) const {
  const bool own_scene = !k.scene_path.empty();
  std::vector<std::string> o = {"output.video=false", "output.png_frames=true", "run.threads=1"};
  if (!own_scene) {
    o.push_back(fmt::format("name=study-d{:g}mm-v{:g}", k.diameter_m * 1e3, k.velocity_m_s));
    o.push_back(fmt::format("particles.diameter_m={:g}", k.diameter_m));
    o.push_back(fmt::format("initial_flow.velocity_m_s={:g}", k.velocity_m_s));
  }
  if (settings_.quick) {
    // Half the resolution (dx = 2 mm, dt = 2e-5 s keeps the lattice velocity
    // and Mach number) and a quarter of the time: 1/32 of the work.
    for (const char* q : {"lattice.dx_m=0.002", "lattice.dt_s=2.0e-5", "lattice.thickness_m=0.001",
                          "run.duration_s=0.25", "output.interval_s=0.01"})
      o.push_back(q);
    // A frame at every sample: the quick panel times (0.05 s apart) are off a coarser grid.
    if (!own_scene) o.push_back("output.frame_interval_s=0.01");
  } else {
    if (!own_scene) o.push_back("run.duration_s=1.0");
    o.push_back("output.interval_s=0.02");
    // The reports show only the frames at 0.2, 0.4, 0.5, 0.6, 0.8 and 1.0 s (Report::figure_panels
    // and the last frame), all on a 0.1 s grid: the frames between them were rendered for nothing.
    // A case with its own scene keeps its own frames (its panel times are its own duration's).
    if (!own_scene) o.push_back("output.frame_interval_s=0.1");
  }
  if (own_scene) o.insert(o.end(), k.scene_overrides.begin(), k.scene_overrides.end());
  return o;
}

int StudyCases::ensure(const std::vector<CaseKey>& keys) {
  std::vector<RunRequest> missing;
  for (const CaseKey& k : keys) {
    const fs::path summary = fs::path(folder(k)) / "summary.json";
    const nlohmann::json s = read_json_file(summary);
    if (!s.is_null() && s.value("status", "") == "completed") continue;
    RunRequest r;
    r.scene_path = k.scene_path.empty() ? settings_.base_scene : k.scene_path;
    r.out_dir = folder(k);
    r.overrides = overrides(k);
    r.quiet = true;
    if (std::none_of(missing.begin(), missing.end(),
                     [&](const RunRequest& m) { return m.out_dir == r.out_dir; }))
      missing.push_back(r);
  }
  if (missing.empty()) return 0;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = settings_.jobs > 0 ? settings_.jobs : cores;
  if (!settings_.quiet) fmt::print(stderr, "running {} cases, {} at a time\n", missing.size(), jobs);
  return run_cases_locally(settings_.executable, missing, jobs, settings_.quiet);
}

CaseResult StudyCases::result(const CaseKey& key) const {
  CaseResult r;
  r.key = key;
  r.folder = folder(key);
  const nlohmann::json s = read_json_file(fs::path(r.folder) / "summary.json");
  if (s.is_null()) {
    r.status = "missing";
    return r;
  }
  r.status = s.value("status", "unknown");
  r.saltation_count = s.value("saltation_count", 0);
  r.mean_particle_vx_m_s = s.value("mean_particle_vx_m_s", 0.0);
  r.stable_particle_vx_m_s = s.value("stable_particle_vx_m_s", 0.0);
  r.stable_steady = s["stable_velocity_rule"].value("steady", false);
  for (const auto& p : s["particles"])
    if (p["id"] == 1) r.particle_1_saltated = p.value("saltated", false);
  // particles.csv: time_s,id,...,vx_m_s,...: average v_x over ids per time.
  const CsvTable particles = read_csv_table((fs::path(r.folder) / "particles.csv").string());
  std::map<double, std::pair<double, int>> by_time;
  for (const std::vector<double>& cells : particles.rows) {
    if (cells.size() < 5) continue;
    auto& [sum, n] = by_time[cells[0]];
    sum += cells[4];
    ++n;
  }
  for (const auto& [t, sum_n] : by_time) {
    r.times_s.push_back(t);
    r.swarm_vx_m_s.push_back(sum_n.first / sum_n.second);
  }
  // A case folder from before output.frame_interval_s has a frame at every sample.
  const nlohmann::json output =
      s.value(nlohmann::json::json_pointer("/scene/output"), nlohmann::json::object());
  const double interval_s = output.value("interval_s", 0.0);
  r.frame_times_s = frame_times(
      r.times_s, samples_per_frame(interval_s, output.value("frame_interval_s", interval_s)));
  r.last_frame = last_frame_in(r.folder);
  return r;
}

std::string last_frame_in(const std::string& case_folder) {
  std::string last;
  const fs::path frames = fs::path(case_folder) / "frames";
  if (fs::is_directory(frames))
    for (const auto& e : fs::directory_iterator(frames))
      if (e.path().extension() == ".png" && e.path().string() > last) last = e.path().string();
  return last;
}

}  // namespace pf::app
