// The SI scene settings as lattice parameters, shared by the 2D channel and
// the 3D pipe (docs/method.md section 2).
#pragma once

#include "engine/core/units.hpp"
#include "engine/lbm/body_force_drive.hpp"
#include "engine/lbm/collision.hpp"
#include "engine/sim/simulation_config.hpp"

namespace pf::sim {

// tau0 = 3 nu + 1/2 in lattice units, the operator and the Smagorinsky constant.
lbm::CollisionParameters collision_parameters(const SimulationConfig& config, const UnitConverter& units);

lbm::DriveParameters drive_parameters(const DriveConfig& drive, const UnitConverter& units);

// U_max in lattice units of the initial profile, from V given as centreline or
// bulk velocity, with the bulk ratio of the geometry's power law.
double initial_centreline_velocity(const InitialFlowConfig& flow, const UnitConverter& units,
                                   double bulk_ratio);

}  // namespace pf::sim
