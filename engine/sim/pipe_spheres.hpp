// The spheres of a pipe3d run: the DEM setup a SimulationConfig asks for, in the
// geometry of the 3D lattice (docs/method.md section 4 "Spheres"), and every
// problem with it. The 3D counterpart of initial_disks / dem_parameters /
// validate_particles in simulation.hpp.
#pragma once

#include <string>
#include <vector>

#include "engine/dem/sphere.hpp"
#include "engine/dem/sphere_system.hpp"
#include "engine/sim/simulation_config.hpp"

namespace pf::sim {

// The round pipe the fluid's lattice holds (round_pipe_wall.hpp): the axis at
// (n/2, n/2) dx with n = ceil(D / dx) + 2, radius D / 2, period nx dx along x.
dem::PipeDomain pipe_dem_domain(const SimulationConfig& config);
dem::SphereDemParameters sphere_dem_parameters(const SimulationConfig& config);
// The height (y) of the pipe's lowest point, where a sphere's y_m and the saltation height
// are measured from.
double pipe_bottom_y_m(const SimulationConfig& config);

// bed_row and feed: equal spheres resting on the pipe bottom on the vertical
// mid-plane (centre r above the lowest point), numbered 1..count from
// upstream as the 2D row (bed_row()); kExplicit: each DiskSpec, y from the pipe bottom, z
// from the mid-plane. Empty without particles.
std::vector<dem::Sphere> initial_spheres(const SimulationConfig& config);

// Every problem with the spheres and the contact parameters, one message each
// (empty when usable): the DEM's checks, a row too long for the pipe, and the
// 2D-only settings.
std::vector<std::string> validate_spheres(const SimulationConfig& config);

}  // namespace pf::sim
