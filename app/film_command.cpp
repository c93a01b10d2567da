// `pipeflow film` (see film_command.hpp).
#include "app/film_command.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "app/case_runner.hpp"
#include "app/drawing.hpp"
#include "app/run_command.hpp"
#include "app/scene_error.hpp"
#include "app/scene_loader.hpp"

namespace pf::app {

namespace {

namespace fs = std::filesystem;

Scene scene_of_run(const std::string& run_dir) {
  return load_scene((fs::path(run_dir) / kSceneEchoFile).string());
}

// Film frame k stacks frame k of every run, which shows one moment only when the runs render at
// one cadence. Empty when they do; else the error, naming the first run that differs.
std::string mixed_frame_cadence(const std::vector<std::string>& inputs,
                                const std::vector<double>& frame_intervals_s) {
  constexpr double kSameInterval = 1e-9;  // relative: the same number written twice
  for (std::size_t k = 1; k < inputs.size(); ++k)
    if (std::abs(frame_intervals_s[k] - frame_intervals_s[0]) >
        kSameInterval * frame_intervals_s[0])
      return fmt::format(
          "film: {} renders a frame every {} s and {} every {} s, so the film's "
          "frames would put different times side by side: expected one "
          "output.frame_interval_s for every run",
          inputs[0], frame_intervals_s[0], inputs[k], frame_intervals_s[k]);
  return "";
}

}  // namespace

std::string default_film_label(const std::string& run_dir) {
  const Scene s = scene_of_run(run_dir);
  return fmt::format("{}: V = {:g} m/s", s.name, s.simulation.initial_flow.velocity_m_s);
}

int write_run_film(const std::vector<std::string>& run_dirs, const std::vector<std::string>& labels,
                   const std::string& out_dir, bool png_frames, bool quiet) {
  const std::string mp4 = (fs::path(out_dir) / "film.mp4").string();
  const std::string png = (fs::path(out_dir) / "film.png").string();
  try {
    std::vector<double> frame_intervals_s;
    for (const std::string& dir : run_dirs)
      frame_intervals_s.push_back(scene_of_run(dir).output.frame_interval_s);
    if (const std::string mixed = mixed_frame_cadence(run_dirs, frame_intervals_s);
        !mixed.empty()) {
      fmt::print(stderr, "error: {}\n", mixed);
      return kExitBadInput;
    }
    const render::VideoOptions video = scene_of_run(run_dirs.front()).output.video_options;
    const std::optional<long> frames = write_comparison_film(
        run_dirs, labels, mp4, png, png_frames ? (fs::path(out_dir) / "film_frames").string() : "", video);
    if (!frames) {
      fmt::print(stderr, "error: a film needs the renderer, and this build has none "
                         "(configured with PIPEFLOW_WITH_RENDER=OFF)\n");
      return kExitBadInput;
    }
    if (!quiet) fmt::print(stderr, "wrote {} ({} frames of {} runs) and {}\n", mp4, *frames,
                           run_dirs.size(), png);
  } catch (const SceneError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
  return 0;
}

int film_command(const FilmRequest& request) {
  if (request.inputs.size() < 2) {
    fmt::print(stderr, "error: film: expected at least two scenes or run folders, got {}\n",
               request.inputs.size());
    return kExitBadInput;
  }
  if (!request.labels.empty() && request.labels.size() != request.inputs.size()) {
    fmt::print(stderr, "error: film: {} --label for {} inputs; give one per input or none\n",
               request.labels.size(), request.inputs.size());
    return kExitBadInput;
  }
  std::vector<std::string> run_dirs;
  std::vector<RunRequest> runs;
  std::set<std::string> used;
  std::vector<double> frame_intervals_s;  // each input's, checked before anything runs
  try {
    std::vector<SceneOverride> overrides;
    for (const std::string& s : request.overrides) overrides.push_back(parse_override(s));
    for (const std::string& input : request.inputs) {
      if (fs::is_directory(input)) {
        // A folder that is no run is refused before anything runs.
        frame_intervals_s.push_back(scene_of_run(input).output.frame_interval_s);
        run_dirs.push_back(input);
        continue;
      }
      const Scene scene = load_scene(input, overrides);
      frame_intervals_s.push_back(scene.output.frame_interval_s);
      const std::string name = scene.name;
      std::string folder = name;
      for (int k = 2; used.count(folder); ++k) folder = fmt::format("{}_{}", name, k);
      used.insert(folder);
      RunRequest r;
      r.scene_path = input;
      r.out_dir = (fs::path(request.out_dir) / folder).string();
      r.overrides = request.overrides;
      r.overrides.push_back("output.png_frames=true");  // the film is made of the frames
      r.quiet = true;
      runs.push_back(r);
      run_dirs.push_back(r.out_dir);
    }
  } catch (const SceneError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
  if (const std::string mixed = mixed_frame_cadence(request.inputs, frame_intervals_s);
      !mixed.empty()) {
    fmt::print(stderr, "error: {}\n", mixed);
    return kExitBadInput;
  }
  std::error_code ec;
  fs::create_directories(request.out_dir, ec);
  if (ec) {
    fmt::print(stderr, "error: cannot create output folder {}: {}\n", request.out_dir, ec.message());
    return 1;
  }
  if (!runs.empty()) {
    if (!request.quiet)
      fmt::print(stderr, "film: running {} scenes together -> {}\n", runs.size(), request.out_dir);
    const int jobs = request.jobs > 0 ? request.jobs : static_cast<int>(runs.size());
    const int worst = run_cases_locally(request.executable, runs, jobs, request.quiet);
    if (worst != 0) {
      fmt::print(stderr, "error: film: a run failed (exit {}); see its folder under {}\n", worst,
                 request.out_dir);
      return worst;
    }
  }
  std::vector<std::string> labels = request.labels;
  if (labels.empty()) {
    try {
      for (const std::string& dir : run_dirs) labels.push_back(default_film_label(dir));
    } catch (const SceneError& e) {
      fmt::print(stderr, "error: {}\n", e.what());
      return kExitBadInput;
    }
  }
  return write_run_film(run_dirs, labels, request.out_dir, request.png_frames, request.quiet);
}

}  // namespace pf::app
