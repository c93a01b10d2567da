// `pipeflow run` and `pipeflow resume` (see run_command.hpp): load, validate,
// step, record, checkpoint, summarise.
#include "app/run_command.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "app/atomic_file.hpp"
#include "app/background_film_recorder.hpp"
#include "app/drawing.hpp"
#include "app/drawing_core_loan.hpp"
#include "app/frame_adapter.hpp"
#include "app/mpi_session.hpp"
#include "app/output_cadence.hpp"
#include "app/pipe_run.hpp"
#include "app/progress_reporter.hpp"
#include "app/run_recorders.hpp"
#include "app/run_resume.hpp"
#include "app/run_summary.hpp"
#include "app/scene_error.hpp"
#include "app/scene_json.hpp"
#include "app/scene_loader.hpp"
#include "app/stop_signal.hpp"
#include "engine/sim/checkpoint.hpp"
#include "engine/sim/simulation.hpp"

namespace pf::app {

namespace {

namespace fs = std::filesystem;

// Everything a run writes each output interval, in the order of docs/method.md section 6: the CSV
// samples every time, a frame (PNG, MP4, VTK) when the step is also on the frame cadence.
class RunOutputs {
 public:
  RunOutputs(const Scene& scene, const std::string& out_dir, const OutputMarks* resumed)
      : flow_(out_dir + "/flow.csv", resumed != nullptr),
        particles_(out_dir + "/particles.csv", resumed != nullptr),
        adapter_(scene.name) {
    if (scene.simulation.particles.layout == sim::ParticleLayout::kBed)
      bed_.emplace(out_dir, resumed != nullptr);
    const OutputSettings& o = scene.output;
    if (o.png_frames || o.video || o.vtk) {
      render::RecorderOutputs files{o.png_frames, o.video, o.vtk, 0, ""};
      if (resumed) {
        files.first_frame = resumed->frames;
        segment_ = resumed->video_segment + 1;
        files.video_stem = fmt::format("{}.part{}", scene.name, segment_ + 1);
      }
      // With a core to spare, the frames are drawn beside the time loop (its results are the
      // same for any thread count); on one thread the loop waits for each.
      if (core_loan_.possible() && drawing_available()) {
        auto background = std::make_unique<BackgroundFilmRecorder>([=, this, name = scene.name] {
          block_stop_signals_on_this_thread();
          core_loan_.take_the_lent_core();
          return make_film_recorder(out_dir, name, o, files);
        });
        background_ = background.get();
        recorder_ = std::move(background);
      } else {
        recorder_ = make_film_recorder(out_dir, scene.name, o, files);
      }
    }
  }

  // Before each step: a core lent to the drawing while a frame is drawn, and the error a frame
  // met on the drawing thread, which stops the run at the step after it.
  void before_step() {
    if (!background_) return;
    background_->throw_if_a_frame_failed();
    core_loan_.before_step(background_->drawing());
  }
  // Before a checkpoint, and before the run calls itself completed: every frame handed over is
  // on disk, or its error is thrown.
  void settle_frames() {
    if (background_) background_->wait_for_the_frame_in_hand();
  }

  void record(sim::Simulation& simulation, bool with_frame) {
    simulation.sample_particles();
    const sim::FlowSample flow = simulation.sample();
    flow_.record(flow);
    particles_.record(simulation);
    if (bed_) bed_->record(simulation, flow);
    if (recorder_ && with_frame) recorder_->record(adapter_.frame(simulation));
  }

  void finish() {
    core_loan_.end();
    if (recorder_) recorder_->finish();
  }
  long frames() const { return recorder_ ? recorder_->frames_recorded() : 0; }
  const sim::FlowSample& last_flow() const { return flow_.last(); }
  const std::optional<BedRecorder>& bed() const { return bed_; }
  OutputMarks marks(double wall_time_s, double checkpoint_every_s) const {
    return {frames(),
            flow_.bytes(),
            particles_.bytes(),
            bed_ ? bed_->bed_bytes() : 0,
            bed_ ? bed_->profile_bytes() : 0,
            segment_,
            wall_time_s,
            checkpoint_every_s};
  }

 private:
  FlowRecorder flow_;
  ParticleRecorder particles_;
  std::optional<BedRecorder> bed_;
  FrameAdapter adapter_;
  std::unique_ptr<FilmRecorder> recorder_;
  DrawingCoreLoan core_loan_;
  BackgroundFilmRecorder* background_ = nullptr;  // recorder_, when it draws beside the loop
  int segment_ = 0;
};

// The scene as the run echoed it; read like any scene file (a folder or a broken file is refused).
Scene load_scene_echo(const std::string& out_dir) {
  const std::string echo = (fs::path(out_dir) / kSceneEchoFile).string();
  if (!fs::exists(echo)) {
    SceneProblem p;
    p.file = echo;
    p.message = "not found: is this the output folder of a pipeflow run?";
    throw SceneError({p});
  }
  return load_scene(echo);
}

}  // namespace

int run_command(const RunRequest& request) {
  Scene scene;
  std::string out_dir = request.out_dir;
  try {
    if (request.resume) {
      scene = load_scene_echo(out_dir);
    } else {
      std::vector<SceneOverride> overrides;
      for (const std::string& s : request.overrides) overrides.push_back(parse_override(s));
      scene = load_scene(request.scene_path, overrides);
    }
  } catch (const SceneError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
  // Under mpirun every rank would run the whole 2D case and write the same files at once (a
  // sweep's ranks run their cases in-process, with MPI initialised, and pass).
  if (scene.simulation.geometry != sim::Geometry::kPipe3d && !MpiSession::initialized() &&
      MpiSession::environment_size() > 1) {
    if (MpiSession::environment_rank() == 0)
      fmt::print(stderr,
                 "error: {}: a channel2d scene runs in one process; under mpirun only "
                 "geometry: pipe3d is split over ranks (or spread a sweep's cases: mpirun "
                 "pipeflow sweep)\n",
                 scene.file);
    return kExitBadInput;
  }
  if (scene.run.threads > 0) omp_set_num_threads(scene.run.threads);
  if (out_dir.empty()) out_dir = "runs/" + scene.name;
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) {
    fmt::print(stderr, "error: cannot create output folder {}: {}\n", out_dir, ec.message());
    return 1;
  }
  if (scene.simulation.geometry == sim::Geometry::kPipe3d) return run_pipe3d(scene, out_dir, request);

  std::unique_ptr<sim::Simulation> simulation;
  try {
    // A resumed bed is not settled again: the checkpoint holds the settled bed.
    simulation = std::make_unique<sim::Simulation>(
        scene.simulation,
        request.resume ? sim::InitialBed::kForRestore : sim::InitialBed::kSettled);
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "error: {}: {}\n", scene.file, e.what());
    return kExitBadInput;
  }
  // Printed even when quiet: the flow then starts from a bed that is still moving (a resumed
  // run has no settling of its own to report).
  const auto& settling = simulation->bed_settling();
  if (settling && !settling->at_rest)
    fmt::print(stderr,
               "warning: {}: the bed did not come to rest within particles.bed.settle_max_s = {} s "
               "of settling (its fastest bead still moves at {:.3g} m/s, above {:.3g} m/s); the "
               "flow starts from it; a longer settle_max_s lets it finish (docs/method.md "
               "section 10)\n",
               scene.file, scene.simulation.particles.settling.max_time_s, settling->max_speed_m_s,
               scene.simulation.particles.settling.rest_speed_m_s);

  const std::string hash = scene_hash(scene);
  const std::string checkpoint_path = (fs::path(out_dir) / kCheckpointFile).string();
  OutputMarks resumed;
  try {
    if (request.resume) {
      sim::CheckpointMeta expected;
      expected.scene_hash = hash;
      const sim::CheckpointMeta meta = sim::restore_checkpoint(checkpoint_path, *simulation, expected);
      resumed = OutputMarks::from_blob(meta.application);
      truncate_csv(out_dir + "/flow.csv", resumed.flow_csv_bytes);
      truncate_csv(out_dir + "/particles.csv", resumed.particles_csv_bytes);
      if (scene.simulation.particles.layout == sim::ParticleLayout::kBed) {
        truncate_csv(out_dir + "/bed.csv", resumed.bed_csv_bytes);
        truncate_csv(out_dir + "/bed_profile.csv", resumed.bed_profile_csv_bytes);
      }
    } else {
      write_file_atomically((fs::path(out_dir) / kSceneEchoFile).string(),
                            scene_to_json(scene).dump(2) + "\n");
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return request.resume ? kExitBadInput : 1;
  }
  const double checkpoint_every_s =
      request.checkpoint_every_s > 0 ? request.checkpoint_every_s : resumed.checkpoint_every_s;
  install_stop_handlers();

  const double dt = scene.simulation.lattice.dt_s;
  const long total_steps = std::lround(scene.run.duration_s / dt);
  const OutputCadence cadence = output_cadence(scene.output, dt);
  const long checkpoint_every = checkpoint_every_s > 0 ? std::max(1L, std::lround(checkpoint_every_s / dt)) : 0;
  const long cells = static_cast<long>(simulation->nx()) * simulation->ny();
  if (!request.quiet)
    fmt::print(stderr,
               "pipeflow {} {}: {} x {} lattice, tau0 = {:.6f}, {} particles, steps {} to {} of {} s -> {}\n",
               request.resume ? "resume" : "run", scene.name, simulation->nx(), simulation->ny(),
               simulation->fluid().collision().tau0,
               simulation->particles() ? simulation->particles()->disks().size() : 0,
               simulation->step_count(), total_steps, dt, out_dir);
  const OutputSettings& pictures = scene.output;
  if (!request.quiet && !drawing_available() &&
      (pictures.png_frames || pictures.video || pictures.vtk))
    fmt::print(stderr, "frames, video and VTK data are off: this build has no renderer\n");

  RunStatus status = RunStatus::kCompleted;
  std::string error;
  int exit_code = 0;
  const auto start = std::chrono::steady_clock::now();
  const auto wall = [&] {
    return resumed.wall_time_s +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  std::unique_ptr<RunOutputs> outputs;
  const auto checkpoint = [&] {
    sim::CheckpointMeta meta;
    meta.scene_hash = hash;
    outputs->settle_frames();
    meta.application = outputs->marks(wall(), checkpoint_every_s).to_blob();
    sim::write_checkpoint(checkpoint_path, *simulation, meta);
  };
  try {
    outputs = std::make_unique<RunOutputs>(scene, out_dir, request.resume ? &resumed : nullptr);
    ProgressReporter progress(total_steps, scene.run.duration_s, cells, request.quiet);
    if (!request.resume) outputs->record(*simulation, true);
    while (simulation->step_count() < total_steps) {
      outputs->before_step();
      simulation->step();
      const long step = simulation->step_count();
      if (cadence.is_sample_step(step)) outputs->record(*simulation, cadence.is_frame_step(step));
      if (checkpoint_every > 0 && step % checkpoint_every == 0 && step < total_steps) checkpoint();
      progress.update(step, simulation->time_s());
      if (const int signal = stop_requested()) {
        checkpoint();
        status = RunStatus::kInterrupted;
        exit_code = exit_code_for_signal(signal);
        error = fmt::format("stopped by signal {} at step {}; continue with: pipeflow resume {}",
                            signal, step, out_dir);
        break;
      }
    }
    progress.finish(simulation->step_count(), simulation->time_s());
    outputs->settle_frames();  // the last frame's error makes the run failed, not completed
  } catch (const std::exception& e) {
    // The last good checkpoint (if any) stays as it was: nothing is written
    // from a state that failed.
    mark_failed(e, status, error, exit_code);
  }
  // Close the video first: whatever happened above, what was written stays playable.
  long frames = 0;
  sim::FlowSample last;
  if (outputs) {
    try {
      outputs->finish();
    } catch (const std::exception& e) {
      // A video that cannot be closed fails a run that was otherwise complete; after another
      // failure the first error stays the run's.
      if (status == RunStatus::kCompleted) {
        mark_failed(e, status, error, exit_code);
      } else {
        fmt::print(stderr, "error: {}\n", e.what());
        exit_code = exit_code ? exit_code : 1;
      }
    }
    frames = outputs->frames();
    last = outputs->last_flow();
  }
  if (status == RunStatus::kCompleted) fs::remove(checkpoint_path, ec);

  nlohmann::json summary = run_summary(scene, *simulation, wall(), status, error, last, frames);
  if (outputs && outputs->bed()) summary["bed"] = outputs->bed()->summary(*simulation);
  try {
    write_file_atomically(out_dir + "/summary.json", summary.dump(2) + "\n");
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return exit_code ? exit_code : 1;
  }
  if (!request.quiet) {
    fmt::print(stderr,
               "{}: {} steps, {:.4f} s simulated in {:.2f} s wall ({:.0f} MLUPS); bulk velocity "
               "{:.4f} m/s; {} frames\n",
               status_name(status), simulation->step_count(), simulation->time_s(), wall(),
               summary["mlups"].get<double>(), last.bulk_velocity_m_s, frames);
    print_particle_results(summary);
    if (status == RunStatus::kInterrupted) fmt::print(stderr, "{}\n", error);
    fmt::print(stderr, "wrote {}/summary.json\n", out_dir);
  }
  return exit_code;
}

}  // namespace pf::app
