// `pipeflow sweep` (see sweep_command.hpp).
#include "app/sweep_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "app/atomic_file.hpp"
#include "app/case_runner.hpp"
#include "app/drawing.hpp"
#include "app/film_command.hpp"
#include "app/json_file.hpp"
#include "app/mpi_session.hpp"
#include "app/run_command.hpp"
#include "app/scene_error.hpp"
#include "app/sweep_plan.hpp"

namespace pf::app {

namespace {

namespace fs = std::filesystem;

RunRequest case_request(const SweepRequest& sweep, const SweepCase& c, const std::string& out_dir,
                        int threads) {
  RunRequest r;
  r.scene_path = sweep.scene_path;
  r.out_dir = (fs::path(out_dir) / c.folder).string();
  r.overrides = sweep.overrides;
  for (const SceneOverride& o : c.overrides) r.overrides.push_back(o.key_path + "=" + o.value);
  r.overrides.push_back(fmt::format("run.threads={}", threads));
  r.quiet = true;
  return r;
}

std::string number(const nlohmann::json& v) {
  if (v.is_number()) return fmt::format("{:.9g}", v.get<double>());
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  return "";
}

// One row per case from its summary.json: only simulated results, so that a
// local and an MPI run of the same sweep give the same file.
void write_sweep_csv(const std::vector<SweepAxis>& axes, const std::vector<SweepCase>& cases,
                     const std::string& out_dir) {
  std::string text = "case";
  for (const SweepAxis& a : axes) text += "," + a.key_path;
  text += ",status,steps,sim_time_s,saltation_count,mean_particle_vx_m_s,stable_particle_vx_m_s,"
          "final_bulk_velocity_m_s,particle_1_saltated,particle_1_first_saltation_time_s\n";
  for (const SweepCase& c : cases) {
    const nlohmann::json s = read_json_file(fs::path(out_dir) / c.folder / "summary.json");
    text += c.folder;
    for (const std::string& v : c.values) text += "," + v;
    if (s.is_null()) {
      text += ",missing,,,,,,,,\n";
      continue;
    }
    std::string p1_saltated, p1_time;
    for (const auto& p : s["particles"]) {
      if (p["id"] == 1) {
        p1_saltated = number(p["saltated"]);
        p1_time = number(p["first_saltation_time_s"]);
      }
    }
    text += fmt::format(",{},{},{},{},{},{},{},{},{}\n", s["status"].get<std::string>(),
                        number(s["steps"]), number(s["sim_time_s"]), number(s["saltation_count"]),
                        number(s["mean_particle_vx_m_s"]), number(s["stable_particle_vx_m_s"]),
                        number(s["flow"]["bulk_velocity_m_s"]), p1_saltated, p1_time);
  }
  write_file_atomically((fs::path(out_dir) / "sweep.csv").string(), text);
}

// The last PNG frame of every case, stacked in case order (the study's figures).
void write_stacked_picture(const std::vector<SweepCase>& cases, const std::string& out_dir) {
  std::vector<std::string> last_frames;
  for (const SweepCase& c : cases) {
    const fs::path frames = fs::path(out_dir) / c.folder / "frames";
    if (!fs::is_directory(frames)) return;
    fs::path last;
    for (const auto& entry : fs::directory_iterator(frames))
      if (entry.path().extension() == ".png" && entry.path() > last) last = entry.path();
    if (last.empty()) return;
    last_frames.push_back(last.string());
  }
  write_stacked_png(last_frames, (fs::path(out_dir) / "sweep.png").string());
}

// The cases' frames stacked in case order, each labelled by its varied values.
int write_case_film(const std::vector<SweepAxis>& axes, const std::vector<SweepCase>& cases,
                    const std::string& out_dir, bool quiet) {
  if (!drawing_available()) {  // the sweep's results stand; only the pictures are off
    fmt::print(stderr, "no film: this build has no renderer\n");
    return 0;
  }
  std::vector<std::string> dirs, labels;
  for (const SweepCase& c : cases) {
    dirs.push_back((fs::path(out_dir) / c.folder).string());
    std::string label = c.folder + ":";
    for (std::size_t a = 0; a < axes.size(); ++a)
      label += fmt::format("{} {} = {}", a ? "," : "", axes[a].key_path, c.values[a]);
    labels.push_back(label);
  }
  return write_run_film(dirs, labels, out_dir, false, quiet);
}

}  // namespace

int sweep_command(const SweepRequest& request) {
  std::vector<SweepAxis> axes;
  std::vector<SweepCase> cases;
  std::string scene_name;
  try {
    for (const std::string& a : request.axes) axes.push_back(parse_sweep_axis(a));
    cases = sweep_cases(axes);
    std::vector<SceneOverride> base;
    for (const std::string& s : request.overrides) base.push_back(parse_override(s));
    // Every case is validated before any runs, so a typo in the last value
    // does not surface hours into the sweep.
    for (const SweepCase& c : cases) {
      std::vector<SceneOverride> all = base;
      all.insert(all.end(), c.overrides.begin(), c.overrides.end());
      scene_name = load_scene(request.scene_path, all).name;
    }
  } catch (const SceneError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
  const std::string out_dir = request.out_dir.empty() ? "sweeps/" + scene_name : request.out_dir;
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) {
    fmt::print(stderr, "error: cannot create output folder {}: {}\n", out_dir, ec.message());
    return 1;
  }

  MpiSession mpi;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int worst = 0;
  if (mpi.size() > 1) {
    // Cases dealt round-robin over ranks; each rank runs its own in-process.
    const int threads = request.threads_per_case > 0 ? request.threads_per_case : 1;
    for (const SweepCase& c : cases) {
      if (c.index % mpi.size() != mpi.rank()) continue;
      worst = std::max(worst, run_command(case_request(request, c, out_dir, threads)));
    }
    worst = mpi.max_over_ranks(worst);
  } else {
    const int jobs = request.jobs > 0 ? request.jobs : cores;
    const int threads =
        request.threads_per_case > 0 ? request.threads_per_case : std::max(1, cores / jobs);
    if (!request.quiet)
      fmt::print(stderr, "sweep {}: {} cases, {} at a time, {} threads each -> {}\n", scene_name,
                 cases.size(), jobs, threads, out_dir);
    std::vector<RunRequest> requests;
    for (const SweepCase& c : cases) requests.push_back(case_request(request, c, out_dir, threads));
    worst = run_cases_locally(request.executable, requests, jobs, request.quiet);
  }
  if (mpi.rank() == 0) {
    try {
      write_sweep_csv(axes, cases, out_dir);
      write_stacked_picture(cases, out_dir);
    } catch (const std::exception& e) {
      fmt::print(stderr, "error: {}\n", e.what());
      worst = std::max(worst, 1);
    }
    if (!request.quiet) fmt::print(stderr, "wrote {}/sweep.csv\n", out_dir);
    if (request.film) worst = std::max(worst, write_case_film(axes, cases, out_dir, request.quiet));
  }
  return worst;
}

}  // namespace pf::app
