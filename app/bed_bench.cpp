// Dense-bed cost per step (see bed_bench.hpp).
#include "app/bed_bench.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <stdexcept>

#include "app/particle_free_scene.hpp"
#include "app/scene_loader.hpp"
#include "engine/perf/fluid_benchmark.hpp"
#include "engine/sim/simulation.hpp"

namespace pf::app {

namespace {

std::array<double, static_cast<int>(sim::Phase::kCount)> phase_seconds(const sim::Simulation& s) {
  std::array<double, static_cast<int>(sim::Phase::kCount)> seconds{};
  for (int p = 0; p < static_cast<int>(sim::Phase::kCount); ++p)
    seconds[p] = s.timers().seconds(static_cast<sim::Phase>(p));
  return seconds;
}

struct TimedSteps {
  double cpu_s_per_step = 0;
  // Each phase's time over the timed steps only: the constructor's and the first step's maps
  // of every bead from scratch would otherwise count in the shares but not in the step time.
  std::array<double, static_cast<int>(sim::Phase::kCount)> phase_s{};
};

TimedSteps time_steps(sim::Simulation& simulation, long steps) {
  const auto phases_before = phase_seconds(simulation);
  const double start = perf::process_cpu_seconds();
  for (long s = 0; s < steps; ++s) simulation.step();
  TimedSteps timed;
  timed.cpu_s_per_step = (perf::process_cpu_seconds() - start) / static_cast<double>(steps);
  const auto phases_after = phase_seconds(simulation);
  for (std::size_t p = 0; p < timed.phase_s.size(); ++p)
    timed.phase_s[p] = phases_after[p] - phases_before[p];
  return timed;
}

// The bed and the same lattice without beads, timed in alternating rounds, each keeping its
// best round: on a shared machine whose speed swings by a third within minutes (2026-12-18), two
// measurements taken one after the other compared different machines.
constexpr long kRounds = 4;

struct BestOfRounds {
  TimedSteps coupled, fluid_only;
};

BestOfRounds time_in_rounds(sim::Simulation& coupled, sim::Simulation& fluid_only, long steps) {
  coupled.step();  // the first step maps every bead from scratch
  fluid_only.step();
  BestOfRounds best;
  const long per_round = std::max(1L, steps / kRounds);
  for (long round = 0; round < kRounds; ++round) {
    const TimedSteps c = time_steps(coupled, per_round);
    const TimedSteps f = time_steps(fluid_only, per_round);
    if (round == 0 || c.cpu_s_per_step < best.coupled.cpu_s_per_step) best.coupled = c;
    if (round == 0 || f.cpu_s_per_step < best.fluid_only.cpu_s_per_step) best.fluid_only = f;
  }
  return best;
}

}  // namespace

nlohmann::json bench_bed(const std::string& scene_path, int beads, long steps) {
  const Scene scene = load_scene(scene_path);
  sim::SimulationConfig config = scene.simulation;
  const int scene_beads = config.particles.count;
  if (config.particles.layout != sim::ParticleLayout::kBed || scene_beads <= 0)
    throw std::invalid_argument(scene_path + ": --bed-beads needs a scene with particles.layout: "
                                "bed and a particles.count");
  if (beads <= 0) throw std::invalid_argument("--bed-beads: a bed needs at least one bead");
  omp_set_num_threads(1);
  config.pipe.length_m *= static_cast<double>(beads) / scene_beads;
  config.particles.count = beads;

  const double placement_start = perf::process_cpu_seconds();
  sim::Simulation coupled(config);
  const double placement_s = perf::process_cpu_seconds() - placement_start;
  sim::Simulation fluid_only(without_particles(config));
  const BestOfRounds best = time_in_rounds(coupled, fluid_only, steps);
  const double coupled_s = best.coupled.cpu_s_per_step;
  const double fluid_s = best.fluid_only.cpu_s_per_step;
  nlohmann::json shares;
  double timed = 0;
  for (double seconds : best.coupled.phase_s) timed += seconds;
  for (int p = 0; p < static_cast<int>(sim::Phase::kCount); ++p)
    shares[std::string(sim::kPhaseNames[p])] = best.coupled.phase_s[p] / timed;

  return {{"kernel", "dense_bed"},
          {"scene", scene.name},
          {"beads", beads},
          {"nx", coupled.nx()},
          {"ny", coupled.ny()},
          {"pipe_length_m", config.pipe.length_m},
          {"threads", 1},
          {"placement_cpu_s", placement_s},
          {"settled_at_rest", coupled.bed_settling() && coupled.bed_settling()->at_rest},
          {"dem_substeps_per_step", coupled.dem_substeps()},
          {"coupled_cpu_ms_per_step", 1e3 * coupled_s},
          {"fluid_only_cpu_ms_per_step", 1e3 * fluid_s},
          {"cost_over_fluid_only", coupled_s / fluid_s},
          {"particle_cpu_us_per_bead_step", 1e6 * (coupled_s - fluid_s) / beads},
          {"rounds", kRounds},
          {"phase_share", shares}};
}

}  // namespace pf::app
