// PipeSimulation: the engine state of one 3D pipe run (geometry: pipe3d) and
// its time step: the D3Q19 fluid in the round pipe with the 2D run's pump,
// initial profile and flow diagnostics (docs/method.md section 9), and the DEM
// spheres of SimulationConfig::particles (pipe_spheres.hpp) coupled to it by
// the 3D immersed moving boundary (sphere_coupling.hpp), as the 2D Simulation
// couples its disks.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "engine/core/units.hpp"
#include "engine/dem/sphere_system.hpp"
#include "engine/diag/particle_statistics.hpp"
#include "engine/diag/saltation_tracker.hpp"
#include "engine/imb/sphere_coupling.hpp"
#include "engine/lbm/body_force_drive.hpp"
#include "engine/lbm/pipe_fluid_solver.hpp"
#include "engine/lbm/pipe_wall_model.hpp"
#include "engine/sim/particle_run_state.hpp"
#include "engine/sim/phase_timers.hpp"
#include "engine/sim/simulation.hpp"
#include "engine/sim/simulation_config.hpp"

namespace pf::sim {

// The lattice a pipe3d configuration asks for and the memory it takes.
struct PipeLatticeSize {
  int nx = 0;              // cells along the axis
  int n = 0;               // cells along y and z (the circle plus one solid layer each side)
  double diameter = 0;     // D / dx
  std::size_t cells = 0;   // nx n^2
  // Two population lattices of 19 values per cell (one under fluid.streaming:
  // aa; doubles, or floats under fluid.precision: float32) plus the output
  // pass's four macroscopic fields (PipeMacroscopic, doubles).
  double bytes = 0;
};
// Sizes beyond 1e15 cells leave nx, n and cells at 0 (bytes and diameter still say how large).
PipeLatticeSize pipe_lattice_size(const SimulationConfig& config);

// The 3D lattice has no slab: a lattice cell is dx^3, so the converter's
// thickness (lattice.thickness_m, 2D only) is dx.
UnitConverter pipe_units(const SimulationConfig& config);

// What a 3D checkpoint restores (pipe_checkpoint.hpp): with it, stepping on is
// bit-identical to the uninterrupted run.
struct PipeSimulationState {
  long step_count = 0;
  // This rank's slab, direction by direction (19 x cells), as stored
  // (PipeFluidSolver::stored_populations: f_i - w_i under float32).
  std::vector<double> populations;
  std::array<double, 3> body_acceleration{};
  double drive_integral = 0;
  double drive_acceleration = 0;
  double last_bulk_velocity = 0;
  // The near-wall model's state (its radial bins' mean velocities); empty without one.
  std::vector<double> wall_model_velocity;
  // Spheres only when the run has them (has_particles()). The coupling's cover map is a
  // function of their positions and is rebuilt from them.
  SphereRunState particles;
};

// Over several ranks each holds one slab of x-planes (engine/core/axis_slabs.hpp)
// and every call below that reduces or gathers is collective.
class PipeSimulation {
 public:
  // `comm` must outlive the simulation. Throws std::invalid_argument with
  // every problem of the spheres (validate_spheres) when there are any.
  explicit PipeSimulation(const SimulationConfig& config, SlabCommunicator& comm = single_rank());
  // The coupling keeps the fluid's address.
  PipeSimulation(const PipeSimulation&) = delete;
  PipeSimulation& operator=(const PipeSimulation&) = delete;

  // One step: the pump's acceleration from the last bulk velocity; with
  // spheres, their map; the fused stream-collide (with the spheres' solid term
  // and loads); the near-wall model's update from its sums; then the spheres'
  // DEM over the step under the loads just summed, subcycled.
  void step();

  long step_count() const { return step_count_; }
  double time_s() const { return units_.time_to_si(static_cast<double>(step_count_)); }
  const SimulationConfig& config() const { return config_; }
  const UnitConverter& units() const { return units_; }
  const lbm::PipeFluidSolver& fluid() const { return fluid_; }
  const lbm::BodyForceDrive& drive() const { return drive_; }
  const PhaseTimers& timers() const { return timers_; }
  double last_bulk_velocity() const { return last_bulk_velocity_; }
  // The largest fluid speed of the last step (lattice units), as the blow-up check saw it.
  double last_max_speed() const { return last_max_speed_; }
  // fluid.wall_model: mixing_length (pipe_wall_model.hpp); null with none.
  const lbm::PipeMixingLengthModel* wall_model() const { return wall_model_.get(); }

  // The spheres (SI, positions in the lattice's frame: pipe_dem_domain()); null without.
  bool has_spheres() const { return spheres_.has_value(); }
  const dem::SphereSystem* spheres() const { return spheres_ ? &*spheres_ : nullptr; }
  // Hydrodynamic force and torque on each sphere over the last step, lattice
  // units (units().force_to_si, torque_to_si convert them); the same on every rank.
  std::span<const imb::SphereLoad> last_loads() const { return loads_; }
  // DEM substeps of the last step (0 before the first, or with particles.fixed).
  int dem_substeps() const { return dem_substeps_; }
  // Which spheres saltated: lowest point more than h_s above the pipe's lowest point.
  const diag::SaltationTracker& saltation() const { return saltation_; }
  // The spheres' velocity statistics, sampled by sample_particles() each output interval.
  void sample_particles();
  const diag::ParticleStatistics& particle_statistics() const { return statistics_; }

  // Collective (the ghost planes are refilled); throws std::invalid_argument,
  // changing nothing, for populations that do not fill this rank's slab or
  // another number of spheres than this run's.
  void restore_state(PipeSimulationState state);

  // This rank's macroscopic fields in lattice units, computed once per step on demand.
  const lbm::PipeMacroscopic& macroscopic();
  // The whole pipe's fields on rank 0 (empty on the others); collective.
  const lbm::PipeMacroscopic& whole_macroscopic();
  // Bulk velocity is the mean u_x over the fluid cells (the area mean of the
  // cross-section); the drive's wall shear is rho a D / 4 by the force balance
  // on the pipe's fluid; with spheres, the fluid at the largest sphere's top
  // as in 2D: the mean u_x along the pipe at height d above its lowest point on
  // the vertical mid-plane, over the cells no sphere covers. The same on every
  // rank; collective.
  FlowSample sample();

 private:
  void check_fluid(const lbm::PipeStepTotals& totals) const;
  void update_wall_model(std::span<const double> bin_mean_velocity);
  void map_spheres();
  void advance_spheres();
  void check_spheres() const;
  double fluid_velocity_at_bead_top(const lbm::PipeMacroscopic& m);

  SimulationConfig config_;
  UnitConverter units_;
  lbm::PipeFluidSolver fluid_;
  lbm::BodyForceDrive drive_;
  // Held by pointer: the fluid keeps the address of its wall function.
  std::unique_ptr<lbm::PipeMixingLengthModel> wall_model_;
  std::vector<double> bin_velocity_;
  lbm::PipeMacroscopic macroscopic_, whole_;
  long macroscopic_step_ = -1, whole_step_ = -1;
  double last_bulk_velocity_ = 0;
  double last_max_speed_ = 0;
  long step_count_ = 0;
  PhaseTimers timers_;
  std::optional<dem::SphereSystem> spheres_;
  std::optional<imb::SphereCoupling> coupling_;
  std::vector<imb::SolidSphere> solids_;  // the spheres as the coupling sees them
  std::vector<imb::SphereLoad> loads_;
  int dem_substeps_ = 0;
  diag::SaltationTracker saltation_;
  diag::ParticleStatistics statistics_;
};

}  // namespace pf::sim
