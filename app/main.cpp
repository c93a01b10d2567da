// The pipeflow command line: run, resume, check, sweep, film, study, bench, compare.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <filesystem>

#include "app/bench_command.hpp"
#include "app/check_command.hpp"
#include "app/drawing.hpp"
#include "app/film_command.hpp"
#include "app/run_command.hpp"
#include "app/scene_error.hpp"
#include "app/study_command.hpp"
#include "app/sweep_command.hpp"

namespace {
constexpr const char* kDefaultScene = "scenes/validation.yaml";

// This program's own path, to start sweep and study cases with.
std::string self_path(const char* argv0) {
  std::error_code ec;
  const std::string path = std::filesystem::read_symlink("/proc/self/exe", ec).string();
  return ec ? argv0 : path;
}

int run_cli(int argc, char** argv) {
  CLI::App cli{"pipeflow: LBM-DEM simulation and in-situ films of coarse particles in a pipe"};
  cli.require_subcommand(1);

  pf::app::RunRequest run;
  run.scene_path = kDefaultScene;
  CLI::App* run_cmd = cli.add_subcommand("run", "Run a scene and write its outputs");
  run_cmd->add_option("scene", run.scene_path, "YAML scene file")->capture_default_str();
  run_cmd->add_option("--out", run.out_dir, "Output folder (default runs/<scene name>)");
  run_cmd->add_option("--set", run.overrides, "Override a scene key: KEY.PATH=VALUE (repeatable)");
  run_cmd->add_flag("--quiet,-q", run.quiet, "No progress output");
  run_cmd->add_option("--checkpoint-every", run.checkpoint_every_s,
                      "Write DIR/checkpoint.pfck every T simulated seconds (always on SIGINT/SIGTERM)");

  pf::app::RunRequest resume;
  resume.resume = true;
  CLI::App* resume_cmd = cli.add_subcommand("resume", "Continue a stopped run from its checkpoint");
  resume_cmd->add_option("dir", resume.out_dir, "The run's output folder")->required();
  resume_cmd->add_option("--checkpoint-every", resume.checkpoint_every_s,
                         "Checkpoint interval in simulated seconds (default: the run's)");
  resume_cmd->add_flag("--quiet,-q", resume.quiet, "No progress output");

  std::string check_scene;
  std::vector<std::string> check_overrides;
  CLI::App* check_cmd = cli.add_subcommand("check", "Validate a scene without running it");
  check_cmd->add_option("scene", check_scene, "YAML scene file")->required();
  check_cmd->add_option("--set", check_overrides, "Override a scene key: KEY.PATH=VALUE");

  pf::app::SweepRequest sweep;
  CLI::App* sweep_cmd = cli.add_subcommand("sweep", "Run the cross product of varied scene keys");
  sweep_cmd->add_option("scene", sweep.scene_path, "YAML scene file")->required();
  sweep_cmd->add_option("--vary", sweep.axes, "KEY.PATH=V1,V2,... (repeatable)")->required();
  sweep_cmd->add_option("--set", sweep.overrides, "Override a scene key for every case");
  sweep_cmd->add_option("--out", sweep.out_dir, "Output folder (default sweeps/<scene name>)");
  sweep_cmd->add_option("--jobs,-j", sweep.jobs, "Cases run at once on this machine (default: cores)");
  sweep_cmd->add_option("--threads", sweep.threads_per_case, "OpenMP threads per case (default: cores / jobs)");
  sweep_cmd->add_flag("--quiet,-q", sweep.quiet, "No progress output");

  sweep_cmd->add_flag("--film", sweep.film,
                      "Also write DIR/film.mp4: the cases' frames stacked, each labelled by its values");

  pf::app::FilmRequest film;
  CLI::App* film_cmd = cli.add_subcommand(
      "film", "Comparison film: scenes run together (or finished run folders) stacked frame by frame");
  film_cmd->add_option("inputs", film.inputs, "Scene files to run, or finished run folders (two or more)")
      ->required();
  film_cmd->add_option("--label", film.labels, "Label of each input, in order (default: name and V)");
  film_cmd->add_option("--set", film.overrides, "Override a scene key of every scene run: KEY.PATH=VALUE");
  film_cmd->add_option("--out", film.out_dir, "Output folder: film.mp4, film.png, the runs")
      ->capture_default_str();
  film_cmd->add_option("--jobs,-j", film.jobs, "Scenes run at once (default: all)");
  film_cmd->add_flag("--png-frames", film.png_frames, "Also write DIR/film_frames/: the film frames as PNG (lossless)");
  film_cmd->add_flag("--quiet,-q", film.quiet, "No progress output");

  pf::app::BenchRequest bench;
  CLI::App* bench_cmd = cli.add_subcommand("bench", "Fluid-kernel MLUPS against the memory-bandwidth limit");
  bench_cmd->add_option("--size", bench.sizes, "Lattice WxH (repeatable; default 500x100 2000x400 8000x1600)");
  bench_cmd->add_option("--threads", bench.threads, "OpenMP threads (repeatable; default 1 and 2)");
  bench_cmd->add_option("--seconds", bench.min_seconds, "Minimum timing per measurement")->capture_default_str();
  bench_cmd->add_option("--pipe", bench.pipe_diameters,
                        "D3Q19 round pipe: cells across, on a (D+2)^3 lattice (repeatable; default 62, "
                        "the 64^3 class; 254 is the 256^3 class, 5.6 GB; 0 to skip)")
      ->capture_default_str();
  bench_cmd->add_flag("--json", bench.json, "Print JSON instead of a table");
  bench_cmd->add_option("--precision", bench.precisions,
                        "Population storage of the 2D and 3D kernels, float64 or float32 (repeatable; default float64)")
      ->check(CLI::IsMember({"float64", "float32"}));
  bench_cmd->add_option("--repeats", bench.repeats,
                        "Interleaved rounds of the fluid measurements, each keeping its best")
      ->capture_default_str();
  bench_cmd->add_option("--coupled", bench.coupled_scene,
                        "Scene for the coupled-step and frame-cost measurement ('' to skip)")
      ->capture_default_str();
  bench_cmd->add_option("--coupled-steps", bench.coupled_steps, "Steps timed on that scene")
      ->capture_default_str();
  bench_cmd->add_option("--dem-disks", bench.dem_disks,
                        "Disks in the settled beds whose DEM substep is timed (repeatable; 0 to skip)")
      ->capture_default_str();
  bench_cmd->add_option("--bed-beads", bench.bed_beads,
                        "Dense beds of these bead counts, scaled from --bed-scene with the pipe's "
                        "length: cost per step against the same lattice without beads (repeatable; "
                        "e.g. 50 300 3000)");
  bench_cmd->add_option("--bed-scene", bench.bed_scene, "Scene with a bed layout for --bed-beads")
      ->capture_default_str();
  bench_cmd
      ->add_option("--bed-steps", bench.bed_steps,
                   "Steps timed per bed and per bead-free lattice, in 4 alternating rounds")
      ->capture_default_str();

  std::string compare_a, compare_b, compare_diff;
  double compare_tolerance = 1e-3;
  CLI::App* compare_cmd = cli.add_subcommand(
      "compare", "Compare two PNG images: exit 0 when within tolerance, 1 when not, 2 on bad input");
  compare_cmd->add_option("a", compare_a, "First PNG")->required();
  compare_cmd->add_option("b", compare_b, "Second PNG")->required();
  compare_cmd
      ->add_option("--tolerance", compare_tolerance,
                   "Largest fraction of pixels allowed to differ (a pixel differs when a channel "
                   "is off by more than 32/255)")
      ->capture_default_str();
  compare_cmd->add_option("--diff", compare_diff, "Write a difference image here");

  std::string study_name;
  pf::app::StudySettings study;
  CLI::App* study_cmd = cli.add_subcommand("study", "Reproduce one of the study's tables or figures");
  study_cmd->add_option("name", study_name,
                        "validation, flow-sweep, diameter-sweep, saltation-table, "
                        "critical-velocity, velocity-curves, stable-velocity, all (those seven), dense-bed "
                        "or validation-3d")
      ->required();
  study_cmd->add_option("--out", study.out_dir, "Output folder (default studies)");
  study_cmd->add_option("--scene", study.base_scene, "Base scene")->capture_default_str();
  study_cmd->add_flag("--quick", study.quick, "Coarse, short cases (checks the pipeline in minutes)");
  study_cmd->add_option("--jobs,-j", study.jobs, "Cases run at once (default: cores)");
  study_cmd->add_flag("--quiet,-q", study.quiet, "No progress output");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : pf::app::kExitBadInput;
  }
  if (*run_cmd) return pf::app::run_command(run);
  if (*resume_cmd) return pf::app::run_command(resume);
  if (*check_cmd) return pf::app::check_command(check_scene, check_overrides);
  if (*sweep_cmd) {
    sweep.executable = self_path(argv[0]);
    return pf::app::sweep_command(sweep);
  }
  if (*film_cmd) {
    film.executable = self_path(argv[0]);
    return pf::app::film_command(film);
  }
  if (*study_cmd) {
    if (study.out_dir.empty()) study.out_dir = study.quick ? "studies-quick" : "studies";
    study.executable = self_path(argv[0]);
    return pf::app::study_command(study_name, study);
  }
  if (*bench_cmd) return pf::app::bench_command(bench);
  if (*compare_cmd)
    return pf::app::compare_images_command(compare_a, compare_b, compare_tolerance, compare_diff);
  return pf::app::kExitBadInput;
}
}  // namespace

// Every command reports its own errors; this is the last line of defence, so that a failure
// nobody foresaw still ends in one readable line and exit code 1 instead of an abort.
int main(int argc, char** argv) {
  try {
    return run_cli(argc, argv);
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
  } catch (...) {
    fmt::print(stderr, "error: an unexpected failure that carries no message\n");
  }
  return 1;
}
