// Fluid-kernel throughput measurements for `pipeflow bench` (MLUPS, and the
// bandwidth limit of a pure streaming copy over the same bytes).
#pragma once

#include "engine/lbm/collision.hpp"
#include "engine/lbm/lbm_field.hpp"
#include "engine/lbm/streaming.hpp"

namespace pf::perf {

struct Throughput {
  double mlups = 0;  // million lattice-cell updates per second
  long steps = 0;
  double seconds = 0;
  // The same per second of CPU time of the process per thread: on a shared machine the
  // wall clock also counts the time the threads waited for a core, this does not (but it
  // counts OpenMP threads spinning at a barrier).
  double cpu_mlups = 0;
};

// CPU seconds of this process and of the calling thread.
double process_cpu_seconds();
double thread_cpu_seconds();

// Bytes one cell update moves with two float64 lattices: 9 reads + 9 writes.
inline constexpr double kBytesPerCellUpdate = 2 * 9 * 8;

// Runs the fused kernel on an nx x ny perturbed channel for at least
// `min_seconds` (after one warm-up step) with the current OpenMP thread count.
Throughput measure_fluid(int nx, int ny, const lbm::CollisionParameters& collision,
                         lbm::StreamingScheme streaming, double min_seconds,
                         lbm::PopulationPrecision precision = lbm::PopulationPrecision::kFloat64);
// The same for stream_copy (the limit the fluid kernel's memory traffic sets).
Throughput measure_stream_limit(int nx, int ny, double min_seconds);
// The same for stream_in_place (the limit of an in-place scheme on one lattice).
Throughput measure_in_place_limit(int nx, int ny, double min_seconds);

// The 3D pipe (D3Q19): the fused kernel on an nx-long round pipe of the given
// diameter (lattice units), MLUPS over its fluid cells, and the same copy limit
// for its 19 arrays (2 * 19 * 8 bytes per cell update) over the whole lattice.
inline constexpr double kPipeBytesPerCellUpdate = 2 * 19 * 8;
Throughput measure_pipe_fluid(int nx, double diameter, const lbm::CollisionParameters& collision,
                              double min_seconds,
                              lbm::PopulationPrecision precision = lbm::PopulationPrecision::kFloat64,
                              lbm::StreamingScheme streaming = lbm::StreamingScheme::kPull);
Throughput measure_pipe_stream_limit(int nx, double diameter, double min_seconds);
// The same for the in-place limit of its 19 arrays (stream_in_place).
Throughput measure_pipe_in_place_limit(int nx, double diameter, double min_seconds);

}  // namespace pf::perf
