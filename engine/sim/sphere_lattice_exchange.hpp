// What the DEM spheres (SI) and the 3D IMB coupling (lattice units) hand each
// other once per LBM step, shared by every 3D time loop (PipeSimulation,
// SettlingBox): the spheres as solid bodies on the lattice, and the
// coupling's loads back to the DEM.
#pragma once

#include <span>
#include <vector>

#include "engine/core/units.hpp"
#include "engine/dem/sphere.hpp"
#include "engine/dem/sphere_system.hpp"
#include "engine/imb/sphere_coupling.hpp"

namespace pf::sim {

// Each sphere in lattice units: centre in cells, velocity in cells/step, spin
// in rad/step. A sphere is its own hydrodynamic body (no 2D disk-to-sphere
// radius ratio).
void solid_spheres(std::span<const dem::Sphere> spheres, const UnitConverter& units,
                   std::vector<imb::SolidSphere>& out);

// Each sphere's hydrodynamic force and torque of the last step, in SI, into the DEM.
void hand_loads_to_dem(std::span<const imb::SphereLoad> loads, const UnitConverter& units,
                       dem::SphereSystem& spheres);

}  // namespace pf::sim
