// `pipeflow sweep`: runs the cases of a sweep in parallel on local cores, or
// spread over MPI ranks under mpirun, then writes sweep.csv and a stacked picture.
#pragma once

#include <string>
#include <vector>

namespace pf::app {

struct SweepRequest {
  std::string scene_path;
  std::vector<std::string> axes;       // KEY=V1,V2,... from --vary
  std::vector<std::string> overrides;  // KEY=VALUE from --set, applied to every case
  std::string out_dir;
  int jobs = 0;              // local parallel cases; 0: number of cores
  int threads_per_case = 0;  // OpenMP threads of each case; 0: cores / jobs (results do not depend on it)
  bool quiet = false;
  bool film = false;  // also DIR/film.mp4: the cases' frames stacked (`pipeflow film`)
  std::string executable;  // this program, to start local cases with
};

int sweep_command(const SweepRequest& request);

}  // namespace pf::app
