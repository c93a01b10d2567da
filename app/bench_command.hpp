// `pipeflow bench`: fluid-kernel MLUPS against the streaming limit, per size and thread count.
#pragma once

#include <string>
#include <vector>

namespace pf::app {

struct BenchRequest {
  std::vector<std::string> sizes;  // "WxH"; empty: 500x100, 2000x400, 8000x1600
  std::vector<int> threads;        // empty: 1 and 2
  // The 3D pipe (D3Q19): cells across the round pipe, each on a lattice of
  // D + 2 cells along the axis and across (D = 62: the 64^3 class).
  std::vector<int> pipe_diameters = {62};
  bool json = false;
  double min_seconds = 1.0;
  int repeats = 1;  // interleaved rounds of the fluid measurements; each keeps its best
  // Population storage of the 2D kernels: "float64", "float32"; empty: float64.
  std::vector<std::string> precisions;
  // The coupled case (fluid + IMB + DEM) and the per-frame render cost on this
  // scene; empty: skip them.
  std::string coupled_scene = "scenes/validation.yaml";
  long coupled_steps = 2000;
  // Settled beds whose DEM substep is timed (serial); empty: skip.
  std::vector<int> dem_disks = {5, 50, 500, 5000};
  // Dense beds of these bead counts, scaled from bed_scene (bed_bench.hpp); empty: skip.
  std::vector<int> bed_beads;
  std::string bed_scene = "scenes/dense-bed.yaml";
  long bed_steps = 50;
};

int bench_command(const BenchRequest& request);

}  // namespace pf::app
