// The 3D pipe's run loop (see pipe_run.hpp).
#include "app/pipe_run.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <memory>

#include "app/atomic_file.hpp"
#include "app/drawing.hpp"
#include "app/frame_adapter.hpp"
#include "app/progress_reporter.hpp"
#include "app/run_recorders.hpp"
#include "app/run_summary.hpp"
#include "app/scene_error.hpp"
#include "app/scene_json.hpp"
#include "app/stop_signal.hpp"
#include "engine/sim/pipe_simulation.hpp"

namespace pf::app {

int run_pipe3d(const Scene& scene, const std::string& out_dir, const RunRequest& request) {
  if (request.resume || request.checkpoint_every_s > 0) {
    fmt::print(stderr, "error: {}: checkpoints and resume are not available for geometry pipe3d yet\n",
               scene.file);
    return kExitBadInput;
  }
  std::unique_ptr<sim::PipeSimulation> simulation;
  try {
    simulation = std::make_unique<sim::PipeSimulation>(scene.simulation);
    write_file_atomically(out_dir + "/" + kSceneEchoFile, scene_to_json(scene).dump(2) + "\n");
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "error: {}: {}\n", scene.file, e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
  install_stop_handlers();
  const double dt = scene.simulation.lattice.dt_s;
  const long total_steps = std::lround(scene.run.duration_s / dt);
  const long output_every = std::max(1L, std::lround(scene.output.interval_s / dt));
  const lbm::PipeFluidSolver& fluid = simulation->fluid();
  const long cells = static_cast<long>(fluid.fluid_cells());
  if (!request.quiet)
    fmt::print(stderr,
               "pipeflow run {}: 3D pipe, {} x {} x {} D3Q19 lattice ({} fluid cells), tau0 = "
               "{:.6f}, {} steps of {} s -> {}\n",
               scene.name, fluid.nx(), fluid.n(), fluid.n(), cells, fluid.collision().tau0,
               total_steps, dt, out_dir);

  const OutputSettings& o = scene.output;
  RunStatus status = RunStatus::kCompleted;
  std::string error;
  int exit_code = 0;
  long frames = 0;
  sim::FlowSample last;
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<FilmRecorder> film;
  std::unique_ptr<VolumeRecorder> volume;
  try {
    FlowRecorder flow(out_dir + "/flow.csv", false);
    FrameAdapter adapter(scene.name);
    // The films and the mid-plane .vti as in 2D; with output.vtk also the whole 3D field.
    if (o.png_frames || o.video || o.vtk)
      film = make_film_recorder(out_dir, scene.name, o, {o.png_frames, o.video, o.vtk, 0, ""});
    if (o.vtk) volume = make_volume_recorder(out_dir, scene.name);
    const auto record = [&] {
      flow.record(simulation->sample());
      last = flow.last();
      if (film) film->record(adapter.frame(*simulation));
      if (volume) volume->record(adapter.volume(*simulation));
    };
    ProgressReporter progress(total_steps, scene.run.duration_s, cells, request.quiet);
    record();
    while (simulation->step_count() < total_steps) {
      simulation->step();
      const long step = simulation->step_count();
      if (step % output_every == 0) record();
      progress.update(step, simulation->time_s());
      if (const int signal = stop_requested()) {
        status = RunStatus::kInterrupted;
        exit_code = exit_code_for_signal(signal);
        error = fmt::format("stopped by signal {} at step {}", signal, step);
        break;
      }
    }
    progress.finish(simulation->step_count(), simulation->time_s());
  } catch (const std::exception& e) {
    mark_failed(e, status, error, exit_code);
  }
  if (film) {
    try {
      film->finish();
      frames = film->frames_recorded();
    } catch (const std::exception& e) {
      fmt::print(stderr, "error: {}\n", e.what());
      exit_code = exit_code ? exit_code : 1;
    }
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const nlohmann::json summary =
      pipe_run_summary(scene, *simulation, wall_s, status, error, last, frames);
  try {
    write_file_atomically(out_dir + "/summary.json", summary.dump(2) + "\n");
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return exit_code ? exit_code : 1;
  }
  if (!request.quiet)
    fmt::print(stderr,
               "{}: {} steps, {:.4f} s simulated in {:.2f} s wall ({:.1f} MLUPS); bulk velocity "
               "{:.4f} m/s; {} frames\nwrote {}/summary.json\n",
               status_name(status), simulation->step_count(), simulation->time_s(), wall_s,
               summary["mlups"].get<double>(), last.bulk_velocity_m_s, frames, out_dir);
  return exit_code;
}

}  // namespace pf::app
