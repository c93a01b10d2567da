// The 3D pipe's run loop (see pipe_run.hpp).
#include "app/pipe_run.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <cmath>
#include <memory>
#include <optional>

#include "app/atomic_file.hpp"
#include "app/drawing.hpp"
#include "app/frame_adapter.hpp"
#include "app/mpi_session.hpp"
#include "app/mpi_slab_communicator.hpp"
#include "app/output_cadence.hpp"
#include "app/progress_reporter.hpp"
#include "app/run_recorders.hpp"
#include "app/run_resume.hpp"
#include "app/run_summary.hpp"
#include "app/scene_error.hpp"
#include "app/scene_json.hpp"
#include "app/stop_signal.hpp"
#include "engine/sim/pipe_checkpoint.hpp"
#include "engine/sim/pipe_simulation.hpp"

namespace pf::app {

int run_pipe3d(const Scene& scene, const std::string& out_dir, const RunRequest& request) {
  // Started by mpirun, the ranks share the pipe, one slab of x-planes each, and
  // rank 0 writes every output; inside an mpirun sweep (MPI already up) each
  // rank runs its own case whole.
  std::optional<MpiSession> mpi;
  std::unique_ptr<MpiSlabCommunicator> mpi_comm;
  if (MpiSession::launched_by_mpirun() && !MpiSession::initialized()) {
    mpi.emplace();
    mpi_comm = std::make_unique<MpiSlabCommunicator>();
  }
  SlabCommunicator& comm = mpi_comm ? static_cast<SlabCommunicator&>(*mpi_comm) : single_rank();
  const bool first = comm.is_first();
  const bool quiet = request.quiet || !first;
  std::unique_ptr<sim::PipeSimulation> simulation;
  try {
    simulation = std::make_unique<sim::PipeSimulation>(scene.simulation, comm);
  } catch (const std::invalid_argument& e) {
    if (first) fmt::print(stderr, "error: {}: {}\n", scene.file, e.what());
    return kExitBadInput;
  }
  const std::string hash = scene_hash(scene);
  const std::string checkpoint_path = out_dir + "/" + kCheckpointFile;
  OutputMarks resumed;
  try {
    // Every rank reads the checkpoint for its slab; rank 0 cuts the CSV back.
    if (request.resume) {
      sim::CheckpointMeta expected;
      expected.scene_hash = hash;
      resumed = OutputMarks::from_blob(
          sim::restore_pipe_checkpoint(checkpoint_path, *simulation, expected).application);
      if (first) truncate_csv(out_dir + "/flow.csv", resumed.flow_csv_bytes);
      if (first && simulation->has_spheres())
        truncate_csv(out_dir + "/particles.csv", resumed.particles_csv_bytes);
    } else if (first) {
      write_file_atomically(out_dir + "/" + kSceneEchoFile, scene_to_json(scene).dump(2) + "\n");
    }
  } catch (const std::exception& e) {
    if (first) fmt::print(stderr, "error: {}\n", e.what());
    return request.resume ? kExitBadInput : 1;
  }
  const double checkpoint_every_s =
      request.checkpoint_every_s > 0 ? request.checkpoint_every_s : resumed.checkpoint_every_s;
  install_stop_handlers();
  const double dt = scene.simulation.lattice.dt_s;
  const long total_steps = std::lround(scene.run.duration_s / dt);
  const OutputCadence cadence = output_cadence(scene.output, dt);
  const long checkpoint_every =
      checkpoint_every_s > 0 ? std::max(1L, std::lround(checkpoint_every_s / dt)) : 0;
  const lbm::PipeFluidSolver& fluid = simulation->fluid();
  const long cells = static_cast<long>(fluid.global_fluid_cells());
  if (!quiet)
    fmt::print(stderr,
               "pipeflow {} {}: 3D pipe, {} x {} x {} D3Q19 lattice ({} fluid cells) on {} "
               "rank(s), tau0 = {:.6f}, steps {} to {} of {} s -> {}\n",
               request.resume ? "resume" : "run", scene.name, fluid.slab().global_planes,
               fluid.n(), fluid.n(), cells, comm.ranks(), fluid.collision().tau0,
               simulation->step_count(), total_steps, dt, out_dir);

  const OutputSettings& o = scene.output;
  RunStatus status = RunStatus::kCompleted;
  std::string error;
  int exit_code = 0;
  long frames = 0;
  sim::FlowSample last;
  const auto start = std::chrono::steady_clock::now();
  const auto wall = [&] {
    return resumed.wall_time_s +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  std::unique_ptr<FilmRecorder> film;
  std::unique_ptr<VolumeRecorder> volume;
  try {
    std::optional<FlowRecorder> flow;
    if (first) flow.emplace(out_dir + "/flow.csv", request.resume);
    // The spheres' rows as the 2D run's particles.csv, with their z parts after them.
    std::optional<ParticleRecorder> particles;
    if (first && simulation->has_spheres())
      particles.emplace(out_dir + "/particles.csv", request.resume, true);
    FrameAdapter adapter(scene.name);
    if (o.render.cross_section_inset) adapter.add_cross_section(o.render.cross_section_x_m);
    // The films and the mid-plane .vti as in 2D; with output.vtk also the whole 3D field.
    // A resumed run continues the frame numbering in a new video segment, as in 2D.
    const bool pictures = o.png_frames || o.video || o.vtk;
    render::RecorderOutputs files{o.png_frames, o.video, o.vtk, 0, ""};
    const int segment = request.resume ? resumed.video_segment + 1 : 0;
    if (request.resume) {
      files.first_frame = resumed.frames;
      files.video_stem = fmt::format("{}.part{}", scene.name, segment + 1);
    }
    if (first && pictures) film = make_film_recorder(out_dir, scene.name, o, files);
    if (first && o.vtk) volume = make_volume_recorder(out_dir, scene.name, files.first_frame);
    // Collective: the sample and, on a frame step, the gathered fields on every rank (every rank
    // is at the same step, so all gather or none), the files on rank 0.
    const auto record = [&](bool with_frame) {
      simulation->sample_particles();
      last = simulation->sample();
      const bool draw = pictures && with_frame;
      const lbm::PipeMacroscopic* whole = draw ? &simulation->whole_macroscopic() : nullptr;
      std::string failure;
      if (first) {
        try {
          flow->record(last);
          if (particles) particles->record(*simulation);
          if (film && draw) film->record(adapter.frame(*simulation, *whole));
          if (volume && draw) volume->record(adapter.volume(*simulation, *whole));
        } catch (const std::exception& e) {
          failure = e.what();
          if (failure.empty()) failure = "writing the outputs failed";
        }
      }
      if (comm.max_over_ranks(failure.empty() ? 0 : 1))
        throw std::runtime_error(first ? failure : "rank 0 could not write the outputs");
    };
    // Collective: rank 0 gathers the slabs and writes the whole pipe.
    const auto checkpoint = [&] {
      sim::CheckpointMeta meta;
      meta.scene_hash = hash;
      const long film_frames = film ? film->frames_recorded() : 0;
      const long flow_bytes = flow ? flow->bytes() : 0;
      const long particle_bytes = particles ? particles->bytes() : 0;
      meta.application = OutputMarks{film_frames, flow_bytes, particle_bytes, 0, 0, segment,
                                     wall(),      checkpoint_every_s}
                             .to_blob();
      sim::write_pipe_checkpoint(checkpoint_path, *simulation, meta);
    };
    ProgressReporter progress(total_steps, scene.run.duration_s, cells, quiet);
    if (!request.resume) record(true);
    while (simulation->step_count() < total_steps) {
      simulation->step();
      const long step = simulation->step_count();
      if (cadence.is_sample_step(step)) record(cadence.is_frame_step(step));
      if (checkpoint_every > 0 && step % checkpoint_every == 0 && step < total_steps) checkpoint();
      progress.update(step, simulation->time_s());
      // Every rank stops at the same step, or the others would wait for it forever.
      if (const int signal = comm.max_over_ranks(stop_requested())) {
        checkpoint();
        status = RunStatus::kInterrupted;
        exit_code = exit_code_for_signal(signal);
        error = fmt::format("stopped by signal {} at step {}; continue with: pipeflow resume {}",
                            signal, step, out_dir);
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
  const double wall_s = wall();
  if (!first) return exit_code;
  std::error_code ec;
  if (status == RunStatus::kCompleted) std::filesystem::remove(checkpoint_path, ec);
  const nlohmann::json summary =
      pipe_run_summary(scene, *simulation, wall_s, status, error, last, frames);
  try {
    write_file_atomically(out_dir + "/summary.json", summary.dump(2) + "\n");
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return exit_code ? exit_code : 1;
  }
  if (!quiet)
    fmt::print(stderr,
               "{}: {} steps, {:.4f} s simulated in {:.2f} s wall ({:.1f} MLUPS); bulk velocity "
               "{:.4f} m/s; {} frames\nwrote {}/summary.json\n",
               status_name(status), simulation->step_count(), simulation->time_s(), wall_s,
               summary["mlups"].get<double>(), last.bulk_velocity_m_s, frames, out_dir);
  if (!quiet) print_particle_results(summary);
  return exit_code;
}

}  // namespace pf::app
