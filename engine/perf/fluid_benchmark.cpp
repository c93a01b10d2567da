// Fluid-kernel throughput (see fluid_benchmark.hpp).
#include "engine/perf/fluid_benchmark.hpp"

#include <omp.h>
#include <time.h>

#include <chrono>
#include <utility>

#include "engine/lbm/fluid_solver.hpp"
#include "engine/lbm/initial_profile.hpp"
#include "engine/lbm/pipe_profile.hpp"
#include "engine/perf/stream_limit.hpp"

namespace pf::perf {

namespace {

template <class Step>
Throughput time_steps(std::size_t nx, std::size_t ny, double min_seconds, Step&& step) {
  step();  // warm-up: first touch of every page
  Throughput t;
  const double cpu_start = process_cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  do {
    step();
    ++t.steps;
    t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  } while (t.seconds < min_seconds || t.steps < 3);
  const double updates = 1e-6 * static_cast<double>(nx) * ny * t.steps;
  t.mlups = updates / t.seconds;
  t.cpu_mlups = updates * omp_get_max_threads() / (process_cpu_seconds() - cpu_start);
  return t;
}

double cpu_seconds(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

double process_cpu_seconds() { return cpu_seconds(CLOCK_PROCESS_CPUTIME_ID); }
double thread_cpu_seconds() { return cpu_seconds(CLOCK_THREAD_CPUTIME_ID); }

Throughput measure_fluid(int nx, int ny, const lbm::CollisionParameters& collision,
                         lbm::StreamingScheme streaming, double min_seconds,
                         lbm::PopulationPrecision precision) {
  lbm::FluidSolver solver(nx, ny, collision, lbm::BoundaryY::kWalls, streaming, precision);
  lbm::PowerLawProfile profile;
  profile.centreline_velocity = 0.01;
  profile.perturbation = 1e-3;
  lbm::MacroscopicFields fields;
  lbm::power_law_fields(profile, nx, ny, fields);
  solver.initialize_equilibrium(fields.rho, fields.ux, fields.uy);
  return time_steps(nx, ny, min_seconds, [&] { solver.step(); });
}

Throughput measure_stream_limit(int nx, int ny, double min_seconds) {
  lbm::LbmField a(nx, ny), b(nx, ny);
  return time_steps(nx, ny, min_seconds, [&] {
    stream_copy(a, b);
    std::swap(a.raw(), b.raw());
  });
}

Throughput measure_in_place_limit(int nx, int ny, double min_seconds) {
  lbm::LbmField a(nx, ny);
  return time_steps(nx, ny, min_seconds, [&] { stream_in_place(a); });
}

namespace {
lbm::PipeLatticeParameters pipe_lattice(int nx, double diameter, lbm::PopulationPrecision precision,
                                        lbm::StreamingScheme streaming) {
  lbm::PipeLatticeParameters p;
  p.nx = nx;
  p.diameter = diameter;
  p.precision = precision;
  p.streaming = streaming;
  return p;
}
}  // namespace

Throughput measure_pipe_fluid(int nx, double diameter, const lbm::CollisionParameters& collision,
                              double min_seconds, lbm::PopulationPrecision precision,
                              lbm::StreamingScheme streaming) {
  lbm::PipeFluidSolver solver(pipe_lattice(nx, diameter, precision, streaming), collision);
  lbm::PowerLawProfile profile;
  profile.centreline_velocity = 0.01;
  profile.perturbation = 1e-3;
  lbm::PipeMacroscopic fields;
  lbm::pipe_power_law_fields(profile, solver, fields);
  solver.initialize_equilibrium(fields.rho, fields.ux, fields.uy, fields.uz);
  return time_steps(solver.fluid_cells(), 1, min_seconds, [&] { solver.step(); });
}

Throughput measure_pipe_stream_limit(int nx, double diameter, double min_seconds) {
  const int n = lbm::round_pipe_cross_section(diameter).n;
  lbm::PipeLattice a(nx, n), b(nx, n);
  return time_steps(a.cells(), 1, min_seconds, [&] {
    stream_copy(a, b);
    std::swap(a.raw(), b.raw());
  });
}

Throughput measure_pipe_in_place_limit(int nx, double diameter, double min_seconds) {
  lbm::PipeLattice a(nx, lbm::round_pipe_cross_section(diameter).n);
  return time_steps(a.cells(), 1, min_seconds, [&] { stream_in_place(a); });
}

}  // namespace pf::perf
