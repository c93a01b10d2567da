// Simulation: the engine state of one run and its time step (docs/method.md section 6).
#pragma once

#include <memory>
#include <optional>

#include "engine/core/units.hpp"
#include "engine/dem/dem_system.hpp"
#include "engine/dem/placement.hpp"
#include "engine/diag/particle_statistics.hpp"
#include "engine/diag/saltation_tracker.hpp"
#include "engine/imb/imb_coupling.hpp"
#include "engine/lbm/body_force_drive.hpp"
#include "engine/lbm/flow_diagnostics.hpp"
#include "engine/lbm/fluid_solver.hpp"
#include "engine/lbm/initial_profile.hpp"
#include "engine/sim/particle_run_state.hpp"
#include "engine/sim/phase_timers.hpp"
#include "engine/sim/simulation_config.hpp"

namespace pf::sim {

// How the deposited bed of a `bed` layout settled before the flow started.
struct BedSettlingReport {
  double settling_time_s = 0;
  double max_speed_m_s = 0;  // the fastest disk when the flow started
  bool at_rest = false;
};

// Everything that determines the future of a run beyond its configuration: what a checkpoint
// stores (engine/sim/checkpoint.hpp) and Simulation::restore_state() puts back. The rest of a
// Simulation (IMB cover map, solid bodies, macroscopic cache, the fluid's next field, DEM
// scratch, timers) is recomputed from this each step before it is read.
struct SimulationState {
  long step_count = 0;
  std::vector<double> populations;  // fluid().stored_populations(): 9 nx ny values
  lbm::PopulationPrecision precision = lbm::PopulationPrecision::kFloat64;  // how they are stored
  double body_acceleration_x = 0;   // lattice units, as last set by the drive
  double body_acceleration_y = 0;
  double drive_integral = 0;  // BodyForceDrive controller memory
  double drive_acceleration = 0;
  double last_bulk_velocity = 0;  // lattice units
  std::vector<double> row_relaxation;  // the fluid's per-row base tau (wall model), ny values
  DiskRunState particles;  // disks only when the run has them (has_particles())
  // A `bed` layout's: the settling happened once, before step 0, and is not repeated on resume.
  std::optional<BedSettlingReport> bed_settling;
  // Where the IMB last traced each disk (lattice units; ImbCoupling::traced_positions): with
  // coupling.remap_distance_cells the map lags the disks. Required then, one per disk.
  std::vector<imb::TracedPosition> traced_positions;
};

// How the constructor starts a `bed` layout's particles.
enum class InitialBed {
  kSettled,     // deposited and settled in still fluid: a new run
  kForRestore,  // deposited only (the lattice's bed floor and the saltation base need it), for
                // restore_state() to replace with a checkpoint's settled bed: a resumed run does
                // not settle its bed again (seconds for 10^4 beads, up to settle_max_s)
};

// Flow diagnostics in SI units at one instant.
struct FlowSample {
  double time_s = 0;
  double bulk_velocity_m_s = 0;
  double max_velocity_m_s = 0;
  double kinetic_energy_J = 0;  // of the slab, (1/2) sum rho |u|^2 dV
  double mass_kg = 0;
  // The pump's body force per unit mass, and what it means for the channel
  // at steady state: a pressure gradient -rho a and, by the force balance on
  // the fluid between the two walls, a mean wall shear stress rho a D / 2.
  double drive_acceleration_m_s2 = 0;
  double pressure_gradient_Pa_m = 0;
  double drive_wall_shear_Pa = 0;
  // The wall model's instantaneous wall shear stress rho u_tau^2, the mean of
  // both walls (0 without a wall model).
  double model_wall_shear_Pa = 0;
  // The same on the top wall alone (bed.csv: the bed's share of the pressure gradient).
  double top_wall_shear_Pa = 0;
  // Mean streamwise fluid velocity at the height of the largest bead's top,
  // over the cells there that no particle covers (0 without particles): the
  // velocity bed-load beads are compared with (Julien & Bounvilay 2013).
  double fluid_vx_at_bead_top_m_s = 0;
};

class Simulation {
 public:
  // With InitialBed::kForRestore, restore_state() must follow before the first step() (which
  // throws std::logic_error otherwise); other layouts start alike either way.
  explicit Simulation(const SimulationConfig& config, InitialBed bed = InitialBed::kSettled);

  // One LBM step: the ordered phases of docs/method.md section 6. A step that throws (a
  // numerical blow-up, lbm::NumericalBlowup) may leave the run state part-way through it: report
  // the failure and do not step the simulation again.
  void step();
  // Diagnostics that are sampled each output interval (particle statistics).
  void sample_particles();

  long step_count() const { return step_count_; }
  double time_s() const { return units_.time_to_si(static_cast<double>(step_count_)); }
  const SimulationConfig& config() const { return config_; }
  const UnitConverter& units() const { return units_; }
  const lbm::FluidSolver& fluid() const { return fluid_; }
  bool has_particles() const { return dem_.has_value(); }
  const dem::DemSystem* particles() const { return dem_ ? &*dem_ : nullptr; }
  const imb::ImbCoupling& coupling() const { return imb_; }
  const diag::SaltationTracker& saltation() const { return saltation_; }
  const diag::ParticleStatistics& particle_statistics() const { return statistics_; }
  // Hydrodynamic load on each particle over the last step, lattice units
  // (convert through units()).
  const std::vector<imb::BodyLoad>& last_loads() const { return loads_; }
  int dem_substeps() const { return dem_substeps_; }
  const PhaseTimers& timers() const { return timers_; }
  int nx() const { return fluid_.nx(); }
  int ny() const { return fluid_.ny(); }
  const lbm::BodyForceDrive& drive() const { return drive_; }
  double last_bulk_velocity() const { return last_bulk_velocity_; }
  // Set for a `bed` layout only.
  const std::optional<BedSettlingReport>& bed_settling() const { return bed_settling_; }
  // The power law the flow started from, lattice units (over a bed: from its surface up).
  const lbm::PowerLawProfile& initial_profile() const { return initial_profile_; }
  const lbm::MixingLengthWallModel* wall_model() const {
    return wall_model_ ? &*wall_model_ : nullptr;
  }

  // A restart: replaces the run state by one taken from a Simulation built from the same
  // configuration (checkpoint.hpp reads it from a file), so that stepping on is bit-identical
  // to the uninterrupted run. Throws std::invalid_argument, changing nothing, when the lattice
  // size or the particle count differs from this run's, or when a `bed` layout's state lacks
  // its settling report.
  void restore_state(SimulationState state);

  // Macroscopic fields in lattice units, computed once per step on demand.
  const lbm::MacroscopicFields& macroscopic();
  FlowSample sample();

 private:
  void drive_fluid();
  // The two orders of a step's work (step()).
  void step_fluid_then_particles();
  void step_particles_beside_free_rows();
  void run_wall_model();  // update_wall_model() and apply_wall_stress(), if there is a model
  void advance_and_check_particles();
  void update_wall_model();
  void apply_wall_stress();
  double fluid_velocity_at_bead_top();
  void map_particles();
  void update_bodies();  // bodies_ from the DEM's disks, lattice units
  void advance_particles();
  void check_fluid(const lbm::FluidStepTotals& totals);
  void check_particles();
  bool closed_box() const { return config_.pipe.ends == PipeEnds::kWalls; }

  SimulationConfig config_;
  UnitConverter units_;
  lbm::FluidSolver fluid_;
  lbm::BodyForceDrive drive_;
  std::optional<lbm::MixingLengthWallModel> wall_model_;
  std::vector<double> row_mean_velocity_;
  std::vector<double> wall_velocity_bottom_, wall_velocity_top_;
  std::vector<double> wall_acceleration_bottom_, wall_acceleration_top_;
  std::optional<dem::DemSystem> dem_;
  std::optional<BedSettlingReport> bed_settling_;
  bool awaiting_restore_ = false;         // a kForRestore bed, not yet restored
  lbm::PowerLawProfile initial_profile_;  // lattice units
  imb::ImbCoupling imb_;
  std::vector<imb::SolidBody> bodies_;
  std::vector<imb::BodyLoad> loads_;
  diag::SaltationTracker saltation_;
  diag::ParticleStatistics statistics_;
  int dem_substeps_ = 0;
  lbm::MacroscopicFields macroscopic_;
  long macroscopic_step_ = -1;  // the step macroscopic_ was computed at (-1: not since a change)
  double last_bulk_velocity_ = 0;  // lattice units, from the previous step's totals
  long step_count_ = 0;
  PhaseTimers timers_;
};

// Lattice size of the pipe section, rounded to whole cells.
int lattice_cells(double length_m, double dx_m);

// Cells of the fluid lattice along x. A closed box (pipe.ends: walls) has
// kEndWallColumns more than the pipe: the columns [L, L + 2 dx] are the IMB's
// static solid, and the periodic streaming puts them next to both x = 0 and
// x = L, so the fluid's end walls lie at the block's faces, x = 0 and x = L,
// where the DEM's end walls are (docs/validation.md, settling benchmarks).
int fluid_cells_x(const SimulationConfig& config);
// Two, not one: a single solid cell passes mass between its neighbours (its
// density, which sets its post-collision populations, mixes both sides'), 9%
// of the open channel's flux under a uniform push; two columns leak nothing
// measurable (closed_box_test).
inline constexpr int kEndWallColumns = 2;

// The initial disks a configuration asks for (SI), and every problem with
// them and the contact parameters, one message each (empty when usable).
std::vector<dem::Disk> initial_disks(const SimulationConfig& config);
dem::DemParameters dem_parameters(const SimulationConfig& config);
std::vector<std::string> validate_particles(const SimulationConfig& config);
// Whether the configuration asks for any particle (a count, a list or a bed's amount).
bool has_particles(const SimulationConfig& config);
bool has_bed_amount(const ParticlesConfig& particles);
// The bed_row or feed layout's row (disks, or in pipe3d the spheres' axial positions), and the
// one problem of a row longer than the pipe (or, fed, closer than a diameter), before any
// particle is placed.
dem::BedRow bed_row(const SimulationConfig& config);
// The feed layout's count: the period over particles.feed_spacing_m, rounded, at least 1.
int feed_count(const SimulationConfig& config);
std::optional<std::string> row_too_long(const SimulationConfig& config);

}  // namespace pf::sim
