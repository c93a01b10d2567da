// `pipeflow bench` (see bench_command.hpp).
#include "app/bench_command.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "app/bed_bench.hpp"
#include "app/drawing.hpp"
#include "app/particle_free_scene.hpp"
#include "app/scene_error.hpp"
#include "app/scene_loader.hpp"
#include "engine/perf/dem_benchmark.hpp"
#include "engine/perf/fluid_benchmark.hpp"
#include "engine/sim/simulation.hpp"

namespace pf::app {

namespace {

struct Size {
  int nx, ny;
};

Size parse_size(const std::string& s) {
  int nx = 0, ny = 0;
  char x = 0;
  if (std::sscanf(s.c_str(), "%d%c%d", &nx, &x, &ny) != 3 || (x != 'x' && x != 'X') || nx < 3 ||
      ny < 2)
    throw std::invalid_argument("--size expects WxH with W >= 3 and H >= 2, e.g. 500x100; got '" + s + "'");
  return {nx, ny};
}

struct KernelVariant {
  const char* name;
  lbm::CollisionOperator op;
  double smagorinsky_constant;
  lbm::StreamingScheme streaming;
};

const char* streaming_name(lbm::StreamingScheme s) { return s == lbm::StreamingScheme::kAa ? "aa" : "pull"; }

// The study's tau0 (docs/method.md section 2); C_s as the default scene. Each
// operator under both streaming schemes, BGK first in each (the LES cost is
// taken against the plain BGK of the same scheme).
constexpr double kStudyTau0 = 0.50003;
constexpr KernelVariant kVariants[] = {
    {"bgk", lbm::CollisionOperator::kBgk, 0.0, lbm::StreamingScheme::kAa},
    {"bgk+les", lbm::CollisionOperator::kBgk, 0.14, lbm::StreamingScheme::kAa},
    {"regularized+les", lbm::CollisionOperator::kRegularized, 0.14, lbm::StreamingScheme::kAa},
    {"bgk", lbm::CollisionOperator::kBgk, 0.0, lbm::StreamingScheme::kPull},
    {"bgk+les", lbm::CollisionOperator::kBgk, 0.14, lbm::StreamingScheme::kPull},
    {"regularized+les", lbm::CollisionOperator::kRegularized, 0.14, lbm::StreamingScheme::kPull},
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The coupled step on a real scene, with each phase's share, and the cost of
// one frame (render, PNG, H.264 encode) of that scene.
nlohmann::json bench_coupled(const BenchRequest& request, int threads) {
  omp_set_num_threads(threads);
  const Scene scene = load_scene(request.coupled_scene);
  sim::Simulation simulation(scene.simulation);
  // The same scene without its particles (the same wall model, pump and end walls): what the
  // particles themselves cost, in the same run. The two are timed in alternating rounds, so
  // that a change of the machine's load falls on both.
  sim::Simulation particle_free(without_particles(scene.simulation));
  simulation.step();
  particle_free.step();
  constexpr long kRounds = 4;
  double seconds = 0, particle_free_seconds = 0;
  for (long round = 0; round < kRounds; ++round) {
    const long steps = request.coupled_steps * (round + 1) / kRounds - request.coupled_steps * round / kRounds;
    const auto start = std::chrono::steady_clock::now();
    for (long s = 0; s < steps; ++s) simulation.step();
    seconds += seconds_since(start);
    const auto free_start = std::chrono::steady_clock::now();
    for (long s = 0; s < steps; ++s) particle_free.step();
    particle_free_seconds += seconds_since(free_start);
  }
  const double cells = static_cast<double>(simulation.nx()) * simulation.ny();
  const double coupled_mlups = 1e-6 * cells * request.coupled_steps / seconds;
  const double particle_free_mlups = 1e-6 * cells * request.coupled_steps / particle_free_seconds;
  nlohmann::json phases, phase_us, particle_free_phase_us;
  double timed = 0;
  for (int p = 0; p < static_cast<int>(sim::Phase::kCount); ++p)
    timed += simulation.timers().seconds(static_cast<sim::Phase>(p));
  // The timers ran from construction: the warm-up step is in them too.
  const double timed_steps = static_cast<double>(simulation.step_count());
  for (int p = 0; p < static_cast<int>(sim::Phase::kCount); ++p) {
    const double phase_s = simulation.timers().seconds(static_cast<sim::Phase>(p));
    phases[std::string(sim::kPhaseNames[p])] = phase_s / timed;
    phase_us[std::string(sim::kPhaseNames[p])] = 1e6 * phase_s / timed_steps;
    particle_free_phase_us[std::string(sim::kPhaseNames[p])] =
        1e6 * particle_free.timers().seconds(static_cast<sim::Phase>(p)) /
        static_cast<double>(particle_free.step_count());
  }
  // The fluid kernel alone on the same lattice with the scene's collision, in
  // the same minute: the coupled step's goal is a fraction of it.
  const perf::Throughput fluid_alone =
      perf::measure_fluid(simulation.nx(), simulation.ny(), simulation.fluid().collision(),
                          simulation.fluid().streaming(), request.min_seconds,
                          simulation.fluid().precision());

  const std::optional<FrameCost> frame_cost = measure_frame_cost(simulation, scene, 20);
  // The same frames with the teaching preset's plots and labels (issue 15), in the same minute.
  Scene teaching = scene;
  teaching.output.render = render::teaching_preset(scene.output.render);
  const std::optional<FrameCost> teaching_cost = measure_frame_cost(simulation, teaching, 20);
  const double step_s = seconds / request.coupled_steps;
  // Frames per simulated second at the scene's frame interval (its output interval unless
  // output.frame_interval_s renders less often). The JSON key keeps its name for its readers.
  const double frames_per_sim_s = 1.0 / scene.output.frame_interval_s;
  const double steps_per_sim_s = 1.0 / scene.simulation.lattice.dt_s;
  const perf::Throughput limit =
      perf::measure_stream_limit(simulation.nx(), simulation.ny(), request.min_seconds);
  nlohmann::json result = {
      {"kernel", "coupled"},
      {"scene", scene.name},
      {"precision", lbm::precision_name(simulation.fluid().precision())},
      {"streaming", streaming_name(simulation.fluid().streaming())},
      {"limit_mlups", limit.mlups},
      {"nx", simulation.nx()},
      {"ny", simulation.ny()},
      {"threads", threads},
      {"particles", simulation.particles() ? simulation.particles()->disks().size() : 0},
      {"dem_substeps_per_step", simulation.dem_substeps()},
      {"mlups", coupled_mlups},
      {"fluid_kernel_mlups", fluid_alone.mlups},
      {"fraction_of_fluid_kernel", coupled_mlups / fluid_alone.mlups},
      {"particle_free_mlups", particle_free_mlups},
      {"fraction_of_particle_free", coupled_mlups / particle_free_mlups},
      {"particle_free_fraction_of_fluid_kernel", particle_free_mlups / fluid_alone.mlups},
      {"phase_share", phases},
      {"phase_us_per_step", phase_us},
      {"particle_free_phase_us_per_step", particle_free_phase_us}};
  if (frame_cost) {
    const double frame_s = frame_cost->render_s + frame_cost->png_s + frame_cost->encode_s;
    result.update(nlohmann::json{{"frame_width", scene.output.render.width},
                                 {"frame_height", scene.output.render.height},
                                 {"render_ms", 1e3 * frame_cost->render_s},
                                 {"png_ms", 1e3 * frame_cost->png_s},
                                 {"encode_ms", 1e3 * frame_cost->encode_s},
                                 {"frame_ms", 1e3 * frame_s},
                                 {"render_overhead_at_output_interval",
                                  frame_s * frames_per_sim_s / (step_s * steps_per_sim_s)}});
  }
  if (frame_cost && teaching_cost) {
    const auto total = [](const FrameCost& c) { return c.render_s + c.png_s + c.encode_s; };
    const double run_s = step_s * steps_per_sim_s + total(*frame_cost) * frames_per_sim_s;
    result.update(nlohmann::json{
        {"teaching_frame_height", teaching.output.render.frame_height()},
        {"teaching_frame_ms", 1e3 * total(*teaching_cost)},
        {"teaching_added_to_run",
         (total(*teaching_cost) - total(*frame_cost)) * frames_per_sim_s / run_s}});
  }
  return result;
}

// A run on two or more threads draws its frames beside the time loop, which meanwhile steps on
// one thread fewer (app/background_film_recorder.hpp): a frame then costs the run only the
// steps that the slower loop does not make while it is drawn, the in-loop overhead times
// 1 - (MLUPS on one thread fewer) / (MLUPS on all). From the row of one thread fewer measured
// in the same run, when there is one.
void add_frames_drawn_beside(nlohmann::json& row, const std::vector<nlohmann::json>& measured) {
  const int threads = row["threads"].get<int>();
  if (threads < 2 || !row.contains("render_overhead_at_output_interval")) return;
  for (const nlohmann::json& fewer : measured) {
    if (fewer["threads"].get<int>() != threads - 1) continue;
    const double lost =
        std::max(0.0, 1.0 - fewer["mlups"].get<double>() / row["mlups"].get<double>());
    row["render_overhead_drawn_beside"] =
        row["render_overhead_at_output_interval"].get<double>() * lost;
    if (row.contains("teaching_added_to_run"))
      row["teaching_added_drawn_beside"] = row["teaching_added_to_run"].get<double>() * lost;
  }
}

// Dense beds of request.bed_beads beads (bed_bench.hpp), one row each.
nlohmann::json bench_beds(const BenchRequest& request) {
  nlohmann::json rows = nlohmann::json::array();
  if (request.bed_beads.empty()) return rows;
  if (!request.json)
    fmt::print("{:>6} {:>10} {:>12} {:>9} {:>14} {:>14} {:>8} {:>10} {:>14}\n", "beads", "lattice",
               "placement s", "substeps", "coupled ms", "fluid-only ms", "ratio", "DEM share",
               "us/bead/step");
  for (const int beads : request.bed_beads) {
    const nlohmann::json r = bench_bed(request.bed_scene, beads, request.bed_steps);
    rows.push_back(r);
    if (!request.json)
      fmt::print("{:>6} {:>10} {:>12.1f} {:>9} {:>14.2f} {:>14.2f} {:>7.1f}x {:>9.0f}% {:>14.2f}\n",
                 beads, fmt::format("{}x{}", r["nx"].get<int>(), r["ny"].get<int>()),
                 r["placement_cpu_s"].get<double>(), r["dem_substeps_per_step"].get<int>(),
                 r["coupled_cpu_ms_per_step"].get<double>(),
                 r["fluid_only_cpu_ms_per_step"].get<double>(),
                 r["cost_over_fluid_only"].get<double>(),
                 100 * r["phase_share"]["dem"].get<double>(),
                 r["particle_cpu_us_per_bead_step"].get<double>());
    std::fflush(stdout);
  }
  if (!request.json)
    fmt::print(
        "dense beds: {} scaled in bead count with the pipe's length (bed height fixed), one "
        "thread, CPU time, the best of 4 alternating rounds of --bed-steps / 4 steps each; "
        "placement = deposition and DEM settling; ratio = coupled step over the same "
        "lattice without beads.\n\n",
        request.bed_scene);
  return rows;
}

// The D3Q19 pipe kernel, pull and AA, against the copy of its 19 arrays and
// their in-place limit, MLUPS over fluid cells (the kernel updates only those)
// and over all cells (the limits').
nlohmann::json bench_pipe3d(const BenchRequest& request, const std::vector<int>& threads,
                            const std::vector<lbm::PopulationPrecision>& precisions) {
  nlohmann::json rows = nlohmann::json::array();
  std::vector<int> diameters;  // 0 (or less) skips the pipe
  for (int d : request.pipe_diameters)
    if (d > 0) diameters.push_back(d);
  if (!request.json && !diameters.empty())
    fmt::print("{:>15} {:>7} {:>16} {:>9} {:>9} {:>9} {:>12} {:>10} {:>14} {:>10}\n", "D3Q19 pipe",
               "threads", "kernel", "streaming", "precision", "MLUPS", "limit MLUPS", "% of limit",
               "in-place limit", "% in-place");
  for (int diameter : diameters) {
    const int n = diameter + 2;
    for (int t : threads) {
      omp_set_num_threads(t);
      const perf::Throughput limit = perf::measure_pipe_stream_limit(n, diameter, request.min_seconds);
      const perf::Throughput in_place =
          perf::measure_pipe_in_place_limit(n, diameter, request.min_seconds);
      for (const lbm::PopulationPrecision precision : precisions)
      for (const KernelVariant& v : kVariants) {
        lbm::CollisionParameters p;
        p.op = v.op;
        p.tau0 = kStudyTau0;
        p.smagorinsky_constant = v.smagorinsky_constant;
        const perf::Throughput fluid =
            perf::measure_pipe_fluid(n, diameter, p, request.min_seconds, precision, v.streaming);
        rows.push_back({{"nx", n},
                        {"ny", n},
                        {"nz", n},
                        {"diameter_cells", diameter},
                        {"threads", t},
                        {"precision", lbm::precision_name(precision)},
                        {"kernel", v.name},
                        {"streaming", streaming_name(v.streaming)},
                        {"mlups", fluid.mlups},
                        {"cpu_mlups", fluid.cpu_mlups},
                        {"limit_mlups", limit.mlups},
                        {"limit_cpu_mlups", limit.cpu_mlups},
                        {"limit_bandwidth_GB_s", limit.mlups * perf::kPipeBytesPerCellUpdate * 1e-3},
                        {"fraction_of_limit", fluid.mlups / limit.mlups},
                        {"in_place_limit_mlups", in_place.mlups},
                        {"in_place_limit_cpu_mlups", in_place.cpu_mlups},
                        {"fraction_of_in_place_limit", fluid.mlups / in_place.mlups},
                        {"steps", fluid.steps}});
        if (!request.json)
          fmt::print("{:>15} {:>7} {:>16} {:>9} {:>9} {:>9.1f} {:>12.1f} {:>9.0f}% {:>14.1f} {:>9.0f}%\n",
                     fmt::format("{}^3 D={}", n, diameter), t, v.name, streaming_name(v.streaming),
                     lbm::precision_name(precision), fluid.mlups, limit.mlups,
                     100 * fluid.mlups / limit.mlups, in_place.mlups, 100 * fluid.mlups / in_place.mlups);
        std::fflush(stdout);
      }
    }
  }
  if (!request.json && !diameters.empty())
    fmt::print("D3Q19 limit: a pure copy of the 19 population arrays (304 bytes per cell update, "
               "float64, two lattices, also for the float32 rows); in-place limit: the same arrays "
               "read and written back in one lattice (AA's pattern); kernel MLUPS count the fluid "
               "cells inside the circle.\n\n");
  return rows;
}

}  // namespace

int bench_command(const BenchRequest& request) {
  std::vector<Size> sizes;
  try {
    for (const std::string& s : request.sizes) sizes.push_back(parse_size(s));
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
  if (sizes.empty()) sizes = {{500, 100}, {2000, 400}, {8000, 1600}};
  std::vector<int> threads = request.threads.empty() ? std::vector<int>{1, 2} : request.threads;
  std::vector<lbm::PopulationPrecision> precisions;
  for (const std::string& p : request.precisions)
    precisions.push_back(p == "float32" ? lbm::PopulationPrecision::kFloat32
                                        : lbm::PopulationPrecision::kFloat64);
  if (precisions.empty()) precisions = {lbm::PopulationPrecision::kFloat64};
  // Every kernel variant under every precision, BGK first in each scheme of each precision.
  struct Measured {
    KernelVariant variant;
    lbm::PopulationPrecision precision;
  };
  std::vector<Measured> measured;
  for (const lbm::PopulationPrecision p : precisions)
    for (const KernelVariant& v : kVariants) measured.push_back({v, p});

  nlohmann::json rows = nlohmann::json::array();
  if (!request.json)
    fmt::print("{:>11} {:>7} {:>16} {:>9} {:>9} {:>9} {:>12} {:>10} {:>14} {:>10} {:>9} {:>9}\n",
               "lattice", "threads", "kernel", "streaming", "precision", "MLUPS", "limit MLUPS", "% of limit",
               "in-place limit", "% in-place", "LES cost", "CPU MLUPS");
  for (const Size& size : sizes) {
    for (int t : threads) {
      omp_set_num_threads(t);
      // Every measurement `repeats` times, interleaved, keeping each one's best: on a shared
      // machine the best of interleaved rounds compares kernels under the most similar load.
      perf::Throughput limit, in_place;
      std::vector<perf::Throughput> best(measured.size());
      const auto keep_best = [](perf::Throughput& kept, const perf::Throughput& t) {
        if (t.mlups > kept.mlups) kept = t;
      };
      for (int round = 0; round < std::max(1, request.repeats); ++round) {
        keep_best(limit, perf::measure_stream_limit(size.nx, size.ny, request.min_seconds));
        keep_best(in_place, perf::measure_in_place_limit(size.nx, size.ny, request.min_seconds));
        for (std::size_t k = 0; k < measured.size(); ++k) {
          const KernelVariant& v = measured[k].variant;
          lbm::CollisionParameters p;
          p.op = v.op;
          p.tau0 = kStudyTau0;
          p.smagorinsky_constant = v.smagorinsky_constant;
          keep_best(best[k], perf::measure_fluid(size.nx, size.ny, p, v.streaming, request.min_seconds,
                                                 measured[k].precision));
        }
      }
      double plain_bgk = 0;
      for (std::size_t k = 0; k < measured.size(); ++k) {
        const KernelVariant& v = measured[k].variant;
        const char* precision = lbm::precision_name(measured[k].precision);
        const perf::Throughput& fluid = best[k];
        if (v.op == lbm::CollisionOperator::kBgk && v.smagorinsky_constant == 0) plain_bgk = fluid.mlups;
        const double les_cost = plain_bgk > 0 ? plain_bgk / fluid.mlups - 1 : 0;
        rows.push_back({{"nx", size.nx},
                        {"ny", size.ny},
                        {"threads", t},
                        {"precision", precision},
                        {"kernel", v.name},
                        {"streaming", streaming_name(v.streaming)},
                        {"mlups", fluid.mlups},
                        {"cpu_mlups", fluid.cpu_mlups},
                        {"limit_mlups", limit.mlups},
                        {"limit_bandwidth_GB_s", limit.mlups * perf::kBytesPerCellUpdate * 1e-3},
                        {"fraction_of_limit", fluid.mlups / limit.mlups},
                        {"in_place_limit_mlups", in_place.mlups},
                        {"in_place_limit_cpu_mlups", in_place.cpu_mlups},
                        {"fraction_of_in_place_limit", fluid.mlups / in_place.mlups},
                        {"cost_over_bgk", les_cost},
                        {"steps", fluid.steps},
                        {"repeats", std::max(1, request.repeats)}});
        if (!request.json)
          fmt::print(
              "{:>11} {:>7} {:>16} {:>9} {:>9} {:>9.1f} {:>12.1f} {:>9.0f}% {:>14.1f} {:>9.0f}% {:>8.0f}% {:>9.1f}\n",
              fmt::format("{}x{}", size.nx, size.ny), t, v.name, streaming_name(v.streaming), precision,
              fluid.mlups, limit.mlups, 100 * fluid.mlups / limit.mlups, in_place.mlups,
              100 * fluid.mlups / in_place.mlups, 100 * les_cost, fluid.cpu_mlups);
        std::fflush(stdout);
      }
    }
  }
  if (!request.json)
    fmt::print("limit: a pure copy of the 9 population arrays (144 bytes per cell update, float64, "
               "two lattices); in-place limit: the 9 arrays read and written back in one lattice; "
               "LES cost: time over plain BGK of the same scheme and precision. float32 kernels "
               "move half the bytes of the float64 limits.\n\n");
  if (!request.json && !request.dem_disks.empty() && request.dem_disks.front() > 0)
    fmt::print("{:>11} {:>9} {:>16} {:>22} {:>14}\n", "DEM disks", "contacts", "ns / substep",
               "ns / disk / substep", "CPU ns / disk");
  for (const int disks : request.dem_disks) {
    if (disks <= 0) continue;
    const perf::DemThroughput d = perf::measure_dem(disks, request.min_seconds);
    rows.push_back({{"kernel", "dem"},
                    {"disks", d.disks},
                    {"contacts", d.contacts},
                    {"substeps", d.substeps},
                    {"ns_per_substep", d.ns_per_substep},
                    {"ns_per_disk_substep", d.ns_per_disk_substep},
                    {"cpu_ns_per_disk_substep", d.cpu_ns_per_disk_substep}});
    if (!request.json)
      fmt::print("{:>11} {:>9} {:>16.0f} {:>22.1f} {:>14.1f}\n", d.disks, d.contacts,
                 d.ns_per_substep, d.ns_per_disk_substep, d.cpu_ns_per_disk_substep);
    std::fflush(stdout);
  }
  if (!request.json && !request.dem_disks.empty() && request.dem_disks.front() > 0)
    fmt::print("DEM: settled beds of 6 mm disks (the study's row up to 5, four hexagonal layers "
               "beyond), one thread.\n\n");
  nlohmann::json pipe_rows = bench_pipe3d(request, threads, precisions);
  nlohmann::json bed_rows = nlohmann::json::array();
  try {
    bed_rows = bench_beds(request);
  } catch (const SceneError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
  std::vector<nlohmann::json> coupled;
  if (!request.coupled_scene.empty()) {
    try {
      for (int t : threads) {
        nlohmann::json c = bench_coupled(request, t);
        add_frames_drawn_beside(c, coupled);
        coupled.push_back(c);
        if (request.json) continue;
        fmt::print(
            "coupled {} ({}x{}, {} particles, {} DEM substeps/step), {} threads: {:.1f} MLUPS "
            "({:.2f} of the fluid kernel's {:.1f}; {:.2f} of the scene without particles, {:.1f} "
            "MLUPS, which is {:.2f} of the fluid kernel); "
            "share fluid {:.0f}%, coupling {:.0f}%, map {:.0f}%, DEM {:.0f}%\n",
            c["scene"].get<std::string>(), c["nx"].get<int>(), c["ny"].get<int>(),
            c["particles"].get<int>(), c["dem_substeps_per_step"].get<int>(), t,
            c["mlups"].get<double>(), c["fraction_of_fluid_kernel"].get<double>(),
            c["fluid_kernel_mlups"].get<double>(), c["fraction_of_particle_free"].get<double>(),
            c["particle_free_mlups"].get<double>(),
            c["particle_free_fraction_of_fluid_kernel"].get<double>(),
            100 * c["phase_share"]["fluid"].get<double>(),
            100 * c["phase_share"]["coupling"].get<double>(),
            100 * c["phase_share"]["map_particles"].get<double>(),
            100 * c["phase_share"]["dem"].get<double>());
        if (!c.contains("frame_ms")) {
          fmt::print("  frame: not measured, this build has no renderer\n");
          continue;
        }
        const std::string beside =
            c.contains("render_overhead_drawn_beside")
                ? fmt::format(
                      "; drawn beside it on its own thread, as a run on {} threads does, "
                      "about {:.0f}%",
                      t, 100 * c["render_overhead_drawn_beside"].get<double>())
                : (t > 1 ? std::string("; a run on this many threads draws it beside the loop")
                         : std::string());
        fmt::print(
            "  frame {}x{}: render {:.1f} ms + PNG {:.1f} ms + encode {:.1f} ms = {:.1f} ms; "
            "at the scene's frame interval, drawn in the time loop, rendering adds {:.0f}% to the "
            "run{}\n",
            c["frame_width"].get<int>(), c["frame_height"].get<int>(), c["render_ms"].get<double>(),
            c["png_ms"].get<double>(), c["encode_ms"].get<double>(), c["frame_ms"].get<double>(),
            100 * c["render_overhead_at_output_interval"].get<double>(), beside);
        if (c.contains("teaching_frame_ms"))
          fmt::print(
              "  teaching preset frame {}x{}: {:.1f} ms; it adds {:.1f}% to the run's wall "
              "time at the scene's frame interval, drawn in the time loop{}\n",
              c["frame_width"].get<int>(), c["teaching_frame_height"].get<int>(),
              c["teaching_frame_ms"].get<double>(), 100 * c["teaching_added_to_run"].get<double>(),
              c.contains("teaching_added_drawn_beside")
                  ? fmt::format(", about {:.1f}% drawn beside it",
                                100 * c["teaching_added_drawn_beside"].get<double>())
                  : std::string());
      }
    } catch (const SceneError& e) {
      fmt::print(stderr, "error: {}\n", e.what());
      return kExitBadInput;
    }
  }
  if (request.json) {
    for (const auto& c : coupled) rows.push_back(c);
    for (const auto& c : pipe_rows) rows.push_back(c);
    for (const auto& c : bed_rows) rows.push_back(c);
    fmt::print("{}\n", rows.dump(2));
  }
  return 0;
}

}  // namespace pf::app
