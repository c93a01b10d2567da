// The same configuration without its particles: the fluid-only step a coupled step is
// compared with in `pipeflow bench` (the coupled row and the dense beds), so that the
// particles' own cost is measured against the scene's collision, wall model and pump, not
// against the bare kernel.
#pragma once

#include "engine/sim/simulation_config.hpp"

namespace pf::app {

// `config` with no particle under any layout; everything else (lattice, collision, wall
// model, drive, the closed box's end walls) unchanged.
sim::SimulationConfig without_particles(sim::SimulationConfig config);

}  // namespace pf::app
