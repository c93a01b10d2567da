// SimulationConfig: everything the engine needs to build a run, in SI units.
#pragma once

#include <cstdint>

#include <array>
#include <vector>

#include "engine/dem/bed_deposition.hpp"
#include "engine/dem/bed_settling.hpp"
#include "engine/dem/contact_law.hpp"
#include "engine/imb/imb_coupling.hpp"
#include "engine/lbm/body_force_drive.hpp"
#include "engine/lbm/collision.hpp"
#include "engine/lbm/numerical_blowup.hpp"
#include "engine/lbm/streaming.hpp"
#include "engine/lbm/wall_model.hpp"

namespace pf::sim {

// What closes the pipe at x = 0 and x = L: nothing (the periodic section of a
// long pipe) or no-slip end walls (a closed box, e.g. a settling tank).
enum class PipeEnds { kPeriodic, kWalls };

struct PipeConfig {
  double length_m = 0.5;
  double diameter_m = 0.1;
  PipeEnds ends = PipeEnds::kPeriodic;
};

struct LatticeConfig {
  double dx_m = 1e-3;
  double dt_s = 1e-5;
  double thickness_m = 1e-3;  // 2D slab thickness (docs/method.md section 1: one spacing)
};

struct FluidConfig {
  double density_kg_m3 = 1000;
  double viscosity_m2_s = 1e-6;
  lbm::CollisionOperator collision = lbm::CollisionOperator::kRegularized;
  double smagorinsky_constant = 0.14;
  // Near-wall treatment (docs/method.md section 3): the mixing-length eddy
  // viscosity with a wall function, or none (the resolved 2D LES alone).
  lbm::WallModel wall_model = lbm::WallModel::kMixingLength;
  // How the kernel streams (same numbers either way): AA in one lattice, or
  // pull between two (bench/README.md has the measurement behind the default).
  lbm::StreamingScheme streaming = lbm::StreamingScheme::kAa;
  // How the populations are stored (docs/method.md section 3): float64, or
  // float32 shifted by the weights with float64 arithmetic.
  lbm::PopulationPrecision precision = lbm::PopulationPrecision::kFloat64;
};

// What the fluid under a particle starts with. The profile alone (the study's
// literal f = f_eq everywhere) puts moving fluid inside particles at rest, and
// the IMB hands its momentum to them in the first steps: a kick of about 0.4 V
// at t = 0 that has nothing to do with the flow around them.
enum class FluidInsideParticles { kParticleVelocity, kProfile };

struct InitialFlowConfig {
  double velocity_m_s = 1.0;     // the study's "pipeline flow velocity" V
  // false: V is the centreline velocity U_max (docs/method.md section 6)
  bool velocity_is_bulk = false;
  double exponent = 4.6;          // power-law n
  double perturbation = 1e-3;     // seeded noise on u and v, fraction of U_max
  std::uint64_t seed = 1;
  FluidInsideParticles fluid_inside_particles = FluidInsideParticles::kParticleVelocity;
};

struct DriveConfig {
  lbm::DriveMode mode = lbm::DriveMode::kNone;
  double acceleration_m_s2 = 0;
  double target_bulk_velocity_m_s = 0;
  double response_time_s = 0.02;
};

// One disk given explicitly (verification scenes and tests); in pipe3d a sphere, y measured
// from the pipe's lowest point as in 2D.
struct DiskSpec {
  double x_m = 0, y_m = 0;
  double diameter_m = 0.02;
  double vx_m_s = 0, vy_m_s = 0;
  double z_m = 0;  // pipe3d only: across the pipe from its vertical mid-plane (0: on the axis)
  double vz_m_s = 0;  // pipe3d only
};

// kFeed: equal beads on the bottom spaced as a feed puts them into the pipe, a bed_row whose
// count and gap follow from the spacing and the pipe's period (docs/method.md section 6).
enum class ParticleLayout { kBedRow, kExplicit, kBed, kFeed };

struct ParticlesConfig {
  int count = 0;                   // kBedRow: number of equal disks on the bottom wall
  double diameter_m = 0.02;
  double density_kg_m3 = 2650;
  ParticleLayout layout = ParticleLayout::kBedRow;
  double gap_radii = 1.0;  // surface gap between neighbours, in radii (docs/method.md section 6)
  double first_x_m = 0.1;          // centre of particle 1
  // kFeed: centre-to-centre spacing of the beads as fed (the lab's 25 beads over 4 m).
  double feed_spacing_m = 0.16;
  std::vector<DiskSpec> disks;     // kExplicit
  // kBed: count above (0: bed_height_m or solid_fraction), sizes and seed here; density and
  // thickness come from this config.
  dem::BedDeposit bed;
  dem::SettlingOptions settling;
  bool fixed = false;              // obstacles: held in place, zero velocity
  dem::ContactParameters contact;
  double time_step_fraction = 1.0 / 20.0;  // dt_D / smallest contact period
  double saltation_threshold_diameters = 0.1;  // h_s / d (docs/method.md section 7)
};

// The 2D channel (D2Q9, the study's slab between two plates) or the 3D round
// pipe (D3Q19, docs/method.md section 9).
enum class Geometry { kChannel2d, kPipe3d };

struct SimulationConfig {
  Geometry geometry = Geometry::kChannel2d;
  PipeConfig pipe;
  LatticeConfig lattice;
  FluidConfig fluid;
  InitialFlowConfig initial_flow;
  DriveConfig drive;
  ParticlesConfig particles;
  imb::ImbParameters coupling;
  std::array<double, 2> gravity_m_s2 = {0.0, -9.81};
  // Walls at y = 0 and y = D (the pipe) or periodic in y (verification boxes).
  lbm::BoundaryY boundary_y = lbm::BoundaryY::kWalls;
  lbm::SaneRange sane_range;
  double max_particle_speed_m_s = 50;  // a particle faster than this has blown up
};

}  // namespace pf::sim
