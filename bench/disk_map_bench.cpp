// Google Benchmark: the 2D IMB's per-step particle work outside the fluid kernel
// (engine/imb/imb_coupling.hpp): the map of the moved disks for the next step
// (traces, the covered list, fractions and solid velocities handed to the
// fluid) and the loads after it. Two scenes on the 500 x 100 lattice of the
// validation and dense-bed scenes (dx = 1 mm):
// - the validation's five 20 mm beads (hydrodynamic radius 8.16 cells),
//   translating at 3e-3 cells a step and rolling, as saltating beads do;
// - a dense bed of 300 beads of 6-10 mm (radius 2.45-4.08 cells) packed in
//   rows along the bottom, each creeping by 1e-3 cells a step in a direction
//   of its own, so that a few cross into new cells every step.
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

std::vector<SolidBody> saltating_beads() {
  std::vector<SolidBody> beads;
  for (int b = 0; b < 5; ++b)
    beads.push_back({100.0 + 20.0 * b + 0.3, 10.5, 3e-3, 1e-4, -3e-3 / 8.16, 8.16});
  return beads;
}

std::vector<SolidBody> dense_bed() {
  std::mt19937 random(1);
  std::uniform_real_distribution<double> radius(2.45, 4.08), direction(0.0, 2.0 * M_PI);
  std::vector<SolidBody> beads;
  double x = 0.0, y = 0.0, row_height = 0.0;
  for (int b = 0; b < 300; ++b) {
    const double r = radius(random);
    if (x + 2.0 * r > kNx) {
      x = 0.0;
      y += row_height;
      row_height = 0.0;
    }
    const double angle = direction(random);
    beads.push_back({x + r, y + r + 0.1, 1e-3 * std::cos(angle), 1e-3 * std::sin(angle), 0.0, r});
    x += 2.0 * r;
    row_height = std::max(row_height, 2.0 * r);
  }
  return beads;
}

void advance(std::vector<SolidBody>& bodies) {
  for (SolidBody& b : bodies) {
    b.x += b.vx;
    if (b.x >= kNx) b.x -= kNx;
    b.y += b.vy;
  }
}

void time_map_and_loads(benchmark::State& state, std::vector<SolidBody> bodies) {
  lbm::FluidSolver fluid = channel();
  ImbCoupling coupling(kNx, kNy, {}, lbm::BoundaryY::kWalls);
  std::vector<BodyLoad> loads;
  coupling.map(bodies, fluid);
  for (auto _ : state) {
    advance(bodies);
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
