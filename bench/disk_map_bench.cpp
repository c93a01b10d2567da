// Google Benchmark: the 2D IMB's per-step particle work outside the fluid kernel
// (engine/imb/imb_coupling.hpp): the map of the moved disks for the next step
// (traces, the covered list, fractions and solid velocities handed to the
// fluid) and the loads after it. Two scenes on the 500 x 100 lattice of the
// validation and dense-bed scenes (dx = 1 mm):
// - the validation's five 20 mm beads (hydrodynamic radius 8.16 cells),
//   rolling to and fro along the bottom by 2 cells at up to 6e-3 cells a step;
// - a dense bed of 300 beads of 6-10 mm (radius 2.45-4.08 cells) packed in
//   rows along the bottom, each swinging by 0.3 cells in a direction of its
//   own, so that a few cross into new cells every step.
// The fluid is never stepped: the map's cost does not depend on the flow.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "engine/imb/imb_coupling.hpp"

namespace {

using pf::imb::BodyLoad;
using pf::imb::ImbCoupling;
using pf::imb::SolidBody;
namespace lbm = pf::lbm;

constexpr int kNx = 500;
constexpr int kNy = 100;

lbm::FluidSolver channel() {
  lbm::CollisionParameters collision;
  collision.tau0 = 0.503;
  return lbm::FluidSolver(kNx, kNy, collision);
}

// Each bead swings about its place with an amplitude and phase of its own, so that the
// benchmark's state is the same whatever its iteration count (a drifting bed would pack and
// unpack as the benchmark ran longer).
struct SwingingBead {
  SolidBody at_rest;
  double amplitude_x, amplitude_y, phase;
};
constexpr double kSwingPeriodSteps = 2000.0;

std::vector<SwingingBead> saltating_beads() {
  std::vector<SwingingBead> beads;
  for (int b = 0; b < 5; ++b)
    beads.push_back({{100.0 + 20.0 * b + 0.3, 10.5, 0.0, 0.0, 0.0, 8.16}, 2.0, 0.1, 0.7 * b});
  return beads;
}

// 300 beads of radius 2.45-4.08 cells in rows along the bottom, swinging by up to 0.3 cells.
std::vector<SwingingBead> dense_bed() {
  std::mt19937 random(1);
  std::uniform_real_distribution<double> radius(2.45, 4.08), unit(0.0, 1.0);
  std::vector<SwingingBead> beads;
  double x = 0.0, y = 0.0, row_height = 0.0;
  for (int b = 0; b < 300; ++b) {
    const double r = radius(random);
    if (x + 2.0 * r > kNx) {
      x = 0.0;
      y += row_height;
      row_height = 0.0;
    }
    const double angle = 2.0 * M_PI * unit(random);
    beads.push_back({{x + r, y + r + 0.4, 0.0, 0.0, 0.0, r},
                     0.3 * std::cos(angle),
                     0.3 * std::sin(angle),
                     2.0 * M_PI * unit(random)});
    x += 2.0 * r;
    row_height = std::max(row_height, 2.0 * r);
  }
  return beads;
}

// The beads at step k, with the velocities of their swing (cells per step) and rolling.
void place(const std::vector<SwingingBead>& beads, long k, std::vector<SolidBody>& bodies) {
  constexpr double kOmega = 2.0 * M_PI / kSwingPeriodSteps;
  bodies.resize(beads.size());
  for (std::size_t b = 0; b < beads.size(); ++b) {
    const SwingingBead& s = beads[b];
    const double angle = kOmega * static_cast<double>(k) + s.phase;
    SolidBody& body = bodies[b];
    body = s.at_rest;
    body.x += s.amplitude_x * std::sin(angle);
    body.y += s.amplitude_y * std::sin(angle);
    body.vx = s.amplitude_x * kOmega * std::cos(angle);
    body.vy = s.amplitude_y * kOmega * std::cos(angle);
    body.omega = -body.vx / body.radius;
  }
}

void time_map_and_loads(benchmark::State& state, const std::vector<SwingingBead>& beads) {
  lbm::FluidSolver fluid = channel();
  ImbCoupling coupling(kNx, kNy, {}, lbm::BoundaryY::kWalls);
  std::vector<SolidBody> bodies;
  std::vector<BodyLoad> loads;
  long k = 0;
  place(beads, k, bodies);
  coupling.map(bodies, fluid);
  for (auto _ : state) {
    place(beads, ++k, bodies);
    coupling.map(bodies, fluid);
    coupling.collide(fluid, bodies, loads);
    benchmark::DoNotOptimize(loads.data());
  }
  state.counters["covered_cells"] = static_cast<double>(coupling.covered_cells());
  state.counters["bodies"] = static_cast<double>(bodies.size());
}

void BM_MapSaltatingBeads(benchmark::State& state) { time_map_and_loads(state, saltating_beads()); }
BENCHMARK(BM_MapSaltatingBeads)->Unit(benchmark::kMicrosecond);

void BM_MapDenseBed(benchmark::State& state) { time_map_and_loads(state, dense_bed()); }
BENCHMARK(BM_MapDenseBed)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
