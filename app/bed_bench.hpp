// The cost of a dense bed's coupled step against the same lattice without beads, for beds of
// several sizes (`pipeflow bench --bed-beads N...`, issue 16).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace pf::app {

// The bed scene (a `bed` layout with a bead count) is scaled to `beads` beads, the pipe's length
// with it, so that the bed's height and the lattice's height stay those of the scene: a cost
// linear in N is then a constant cost per bead and a constant ratio to the fluid-only step.
// Times are CPU seconds of one thread (steadier under load than wall time), the best of
// alternating rounds of the bed and the bead-free lattice.
nlohmann::json bench_bed(const std::string& scene_path, int beads, long steps);

}  // namespace pf::app
