// `pipeflow run` of a 3D pipe scene (geometry: pipe3d): the same outputs as a
// 2D run (flow.csv, particles.csv with spheres, summary.json, mid-plane frames
// and the MP4), checkpoints and `pipeflow resume` included, on one process or
// over mpirun ranks.
#pragma once

#include <string>

#include "app/run_command.hpp"
#include "app/scene.hpp"

namespace pf::app {

// The process exit code, as run_command's.
int run_pipe3d(const Scene& scene, const std::string& out_dir, const RunRequest& request);

}  // namespace pf::app
