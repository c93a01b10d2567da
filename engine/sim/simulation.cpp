// The time loop of one run (see simulation.hpp).
#include "engine/sim/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "engine/core/side_by_side.hpp"
#include "engine/dem/dem_validation.hpp"
#include "engine/dem/placement.hpp"
#include "engine/diag/bed_structure.hpp"
#include "engine/lbm/initial_profile.hpp"
#include "engine/lbm/numerical_blowup.hpp"
#include "engine/sim/lattice_parameters.hpp"

namespace pf::sim {

namespace {

// The wall model replaces the no-slip walls by slip walls that take its stress.
lbm::BoundaryY fluid_boundary(const SimulationConfig& c) {
  const bool modelled = c.fluid.wall_model == lbm::WallModel::kMixingLength;
  return modelled && c.boundary_y == lbm::BoundaryY::kWalls ? lbm::BoundaryY::kSlipWalls
                                                             : c.boundary_y;
}

}  // namespace

int lattice_cells(double length_m, double dx_m) {
  return static_cast<int>(std::lround(length_m / dx_m));
}

int fluid_cells_x(const SimulationConfig& config) {
  const int pipe = lattice_cells(config.pipe.length_m, config.lattice.dx_m);
  return config.pipe.ends == PipeEnds::kWalls ? pipe + kEndWallColumns : pipe;
}

int feed_count(const SimulationConfig& config) {
  const double period_m = dem_parameters(config).domain.length_m;
  // Clamped before the conversion: a spacing of 1e-300 m must give a refusal (closer than a
  // diameter), not an int overflow.
  constexpr double kMaxFed = 100000;  // particles.count's own limit
  return static_cast<int>(
      std::clamp(std::round(period_m / config.particles.feed_spacing_m), 1.0, kMaxFed));
}

dem::BedRow bed_row(const SimulationConfig& config) {
  const ParticlesConfig& p = config.particles;
  dem::BedRow row;
  row.count = p.count;
  row.radius_m = 0.5 * p.diameter_m;
  row.density_kg_m3 = p.density_kg_m3;
  row.thickness_m = config.lattice.thickness_m;
  row.first_centre_x_m = p.first_x_m;
  row.surface_gap_m = p.gap_radii * row.radius_m;
  if (p.layout == ParticleLayout::kFeed) {
    // Evenly over the period, so that the gap across the periodic seam is the same as the others.
    row.count = feed_count(config);
    row.surface_gap_m = dem_parameters(config).domain.length_m / row.count - p.diameter_m;
  }
  return row;
}

dem::BedDeposit bed_deposit(const SimulationConfig& config) {
  dem::BedDeposit bed = config.particles.bed;
  bed.count = config.particles.count;
  bed.density_kg_m3 = config.particles.density_kg_m3;
  bed.thickness_m = config.lattice.thickness_m;
  bed.cradle_friction = config.particles.contact.friction;
  return bed;
}

bool has_bed_amount(const ParticlesConfig& p) {
  return p.count > 0 || p.bed.bed_height_m || p.bed.solid_fraction;
}

bool has_particles(const SimulationConfig& config) {
  const ParticlesConfig& p = config.particles;
  switch (p.layout) {
    case ParticleLayout::kBedRow: return p.count > 0;
    case ParticleLayout::kExplicit: return !p.disks.empty();
    case ParticleLayout::kBed: return has_bed_amount(p);
    case ParticleLayout::kFeed: return true;
  }
  return false;
}

std::vector<dem::Disk> initial_disks(const SimulationConfig& config) {
  const ParticlesConfig& p = config.particles;
  if (p.layout == ParticleLayout::kBedRow || p.layout == ParticleLayout::kFeed) {
    if (!has_particles(config)) return {};
    return dem::place_row_on_bottom(bed_row(config));
  }
  if (p.layout == ParticleLayout::kBed) {
    if (!has_bed_amount(p)) return {};
    return dem::deposit_bed(bed_deposit(config), dem_parameters(config).domain);
  }
  const double thickness = config.lattice.thickness_m;
  std::vector<dem::Disk> disks;
  disks.reserve(p.disks.size());
  int id = 1;
  for (const DiskSpec& spec : p.disks) {
    dem::Disk d = dem::make_disk(id++, 0.5 * spec.diameter_m, p.density_kg_m3, thickness);
    d.position_m = {spec.x_m, spec.y_m};
    d.velocity_m_s = {spec.vx_m_s, spec.vy_m_s};
    disks.push_back(d);
  }
  return disks;
}

dem::DemParameters dem_parameters(const SimulationConfig& config) {
  dem::DemParameters p;
  p.contact = config.particles.contact;
  p.domain.length_m = lattice_cells(config.pipe.length_m, config.lattice.dx_m) * config.lattice.dx_m;
  p.domain.height_m = lattice_cells(config.pipe.diameter_m, config.lattice.dx_m) * config.lattice.dx_m;
  p.domain.periodic_x = config.pipe.ends == PipeEnds::kPeriodic;
  p.gravity_m_s2 = {config.gravity_m_s2[0], config.gravity_m_s2[1]};
  p.fluid_density_kg_m3 = config.fluid.density_kg_m3;
  p.time_step_fraction = config.particles.time_step_fraction;
  return p;
}

// Before placing: a row longer than the pipe is one problem, not one per disk beyond its end.
std::optional<std::string> row_too_long(const SimulationConfig& config) {
  const ParticlesConfig& p = config.particles;
  const bool feed = p.layout == ParticleLayout::kFeed;
  if (!feed && (p.layout != ParticleLayout::kBedRow || p.count <= 0)) return std::nullopt;
  const dem::BedRow row = bed_row(config);
  const double length_m = dem_parameters(config).domain.length_m;
  std::ostringstream message;
  if (feed && *row.surface_gap_m < 0.0) {
    message << "feed_spacing_m = " << p.feed_spacing_m << " puts " << row.count << " beads of "
            << p.diameter_m << " m into the " << length_m << " m period, " << length_m / row.count
            << " m apart: closer than their diameter; raise particles.feed_spacing_m";
    return message.str();
  }
  const double needed_m = dem::row_length_m(row);
  if (needed_m <= length_m) return std::nullopt;
  message << "the row needs " << needed_m << " m, the pipe has " << length_m << " m (" << row.count
          << " disks of " << p.diameter_m << " m, ";
  if (feed) {
    message << (length_m / row.count) << " m apart as fed, first_x_m = " << p.first_x_m
            << "): lower first_x_m to at most " << length_m / row.count - row.radius_m << " m";
  } else {
    message << "gap_radii = " << p.gap_radii << ", first_x_m = " << p.first_x_m
            << "): lower particles.count, gap_radii or first_x_m";
  }
  return message.str();
}

std::vector<std::string> validate_particles(const SimulationConfig& config) {
  if (const auto message = row_too_long(config)) return {*message};
  std::vector<dem::Disk> disks;
  try {
    disks = initial_disks(config);
  } catch (const std::exception& e) {
    return {e.what()};
  }
  if (disks.empty()) return {};
  return dem::validate_dem_setup(dem_parameters(config), disks);
}

Simulation::Simulation(const SimulationConfig& config, InitialBed bed_start)
    : config_(config),
      units_(config.lattice.dx_m, config.lattice.dt_s, config.fluid.density_kg_m3,
             config.lattice.thickness_m),
      fluid_(fluid_cells_x(config), lattice_cells(config.pipe.diameter_m, config.lattice.dx_m),
             collision_parameters(config, units_), fluid_boundary(config), config.fluid.streaming,
             config.fluid.precision),
      drive_(drive_parameters(config.drive, units_)),
      imb_(fluid_.nx(), fluid_.ny(), config.coupling, config.boundary_y),
      saltation_(config.particles.saltation_threshold_diameters) {
  if (fluid_.boundary() == lbm::BoundaryY::kSlipWalls)
    wall_model_.emplace(fluid_.ny(), units_.viscosity_to_lattice(config.fluid.viscosity_m2_s));
  const InitialFlowConfig& init = config.initial_flow;
  lbm::PowerLawProfile profile;
  profile.exponent = init.exponent;
  profile.perturbation = init.perturbation;
  profile.seed = init.seed;
  std::vector<dem::Disk> disks = initial_disks(config);
  if (config.particles.layout == ParticleLayout::kBed && !disks.empty()) {
    // The flow starts over the bed, with the water in its pores at rest: a bed is not a
    // swarm that the power law flows through.
    const double layer_m = 0.25 * config.particles.bed.sizes.min_diameter_m;
    const diag::BedStructure bed = diag::bed_structure(
        disks, dem_parameters(config).domain.length_m, units_.length_to_si(fluid_.ny()), layer_m);
    profile.floor_rows = std::min(fluid_.ny() - 4, lattice_cells(bed.surface_height_m,
                                                                 config.lattice.dx_m));
    saltation_.set_base_height(bed.surface_height_m);
  }
  // A bulk velocity is the mean over the whole pipe, pores included (what a flowmeter and the
  // pump's controller see), so the free section above a bed carries all of it.
  const double free_share =
      static_cast<double>(fluid_.ny() - profile.floor_rows) / static_cast<double>(fluid_.ny());
  profile.centreline_velocity = initial_centreline_velocity(
      init, units_, lbm::power_law_bulk_ratio(init.exponent) * free_share);
  lbm::power_law_fields(profile, fluid_.nx(), fluid_.ny(), macroscopic_);
  initial_profile_ = profile;

  if (closed_box()) {
    std::vector<std::uint32_t> end_wall;
    for (int y = 0; y < fluid_.ny(); ++y) {
      for (int x = fluid_.nx() - kEndWallColumns; x < fluid_.nx(); ++x)
        end_wall.push_back(static_cast<std::uint32_t>(y) * fluid_.nx() + x);
    }
    imb_.set_static_solid(end_wall);
    imb_.map(bodies_, fluid_);  // the walls alone; a run with particles maps them each step
  }
  if (!disks.empty()) {
    // The disks placed above, checked as validate_particles() checks them (a bed is deposited
    // once, not once more for the check).
    if (const auto message = row_too_long(config)) throw std::invalid_argument(*message);
    if (const auto problems = dem::validate_dem_setup(dem_parameters(config), disks); !problems.empty())
      throw std::invalid_argument(problems.front());
    if (config.particles.layout == ParticleLayout::kBed && bed_start == InitialBed::kForRestore) {
      dem_.emplace(dem_parameters(config), std::move(disks));
      awaiting_restore_ = true;
    } else if (config.particles.layout == ParticleLayout::kBed) {
      // Deposited, then settled under buoyant weight before the flow starts; the run starts
      // from the settled contacts and springs exactly.
      dem::SettledBed settled =
          dem::settle_bed(dem_parameters(config), std::move(disks), config.particles.settling);
      bed_settling_ = BedSettlingReport{settled.settling_time_s, settled.max_speed_m_s,
                                        settled.at_rest};
      dem_.emplace(dem::DemSystem::restore(dem_parameters(config), std::move(settled.disks),
                                           std::move(settled.history), 0.0));
    } else {
      dem_.emplace(dem_parameters(config), std::move(disks));
    }
    saltation_.update(dem_->disks(), 0.0);
    map_particles();
    if (init.fluid_inside_particles == FluidInsideParticles::kParticleVelocity)
      imb_.blend_solid_velocity(bodies_, macroscopic_.ux, macroscopic_.uy);
  }
  fluid_.initialize_equilibrium(macroscopic_.rho, macroscopic_.ux, macroscopic_.uy);
  if (wall_model_) {
    // The first step already sees the eddy viscosity of the initial profile.
    const int nx = fluid_.nx();
    row_mean_velocity_.assign(fluid_.ny(), 0.0);
    for (int j = 0; j < fluid_.ny(); ++j) {
      for (int i = 0; i < nx; ++i) row_mean_velocity_[j] += macroscopic_.ux[j * nx + i] / nx;
    }
    wall_model_->update(row_mean_velocity_);
    fluid_.set_row_relaxation(wall_model_->row_relaxation());
    apply_wall_stress();
  }
  last_bulk_velocity_ = lbm::flow_diagnostics(macroscopic_).bulk_velocity;
}

void Simulation::restore_state(SimulationState state) {
  const std::size_t populations = fluid_.population_count();
  if (state.populations.size() != populations) {
    std::ostringstream msg;
    msg << "restore_state: " << state.populations.size() << " fluid populations for a "
        << fluid_.nx() << " x " << fluid_.ny() << " lattice that holds " << populations;
    throw std::invalid_argument(msg.str());
  }
  if (state.precision != fluid_.precision())
    throw std::invalid_argument("restore_state: the populations were stored in another precision "
                                "than this run's fluid.precision");
  if (const std::string problem =
          state.particles.count_problem(dem_ ? dem_->disks().size() : 0, "disks");
      !problem.empty())
    throw std::invalid_argument("restore_state: " + problem);
  if (state.row_relaxation.size() != static_cast<std::size_t>(fluid_.ny())) {
    std::ostringstream msg;
    msg << "restore_state: " << state.row_relaxation.size()
        << " per-row relaxation times for a lattice of " << fluid_.ny() << " rows";
    throw std::invalid_argument(msg.str());
  }
  const bool bed = config_.particles.layout == ParticleLayout::kBed && dem_;
  if (bed && !state.bed_settling)
    throw std::invalid_argument(
        "restore_state: the state of a bed layout lacks its settling report");
  const bool lagged_map = dem_ && config_.coupling.remap_distance > 0.0;
  if (lagged_map && state.traced_positions.size() != state.particles.bodies.size()) {
    std::ostringstream msg;
    msg << "restore_state: " << state.traced_positions.size() << " traced positions for "
        << state.particles.bodies.size() << " disks (coupling.remap_distance_cells needs one each)";
    throw std::invalid_argument(msg.str());
  }
  // Built first: a bad contact history (repeated keys) throws before anything changes.
  std::optional<dem::DemSystem> restored;
  if (dem_) {
    restored.emplace(dem::DemSystem::restore(dem_parameters(config_),
                                             std::move(state.particles.bodies),
                                             std::move(state.particles.contact_history),
                                             state.particles.dem_time_s));
  }
  fluid_.restore_stored_populations(std::move(state.populations));
  if (wall_model_) wall_model_->restore(state.row_relaxation);
  fluid_.set_row_relaxation(state.row_relaxation);
  fluid_.set_body_acceleration(state.body_acceleration_x, state.body_acceleration_y);
  if (wall_model_) apply_wall_stress();  // a function of the populations just restored
  drive_.restore(state.drive_integral, state.drive_acceleration);
  last_bulk_velocity_ = state.last_bulk_velocity;
  step_count_ = state.step_count;
  macroscopic_step_ = -1;
  saltation_.restore(std::move(state.particles.saltation));
  statistics_ = std::move(state.particles.statistics);
  if (bed) bed_settling_ = state.bed_settling;
  awaiting_restore_ = false;
  if (dem_) {
    dem_ = std::move(restored);
    loads_ = std::move(state.particles.loads);
    dem_substeps_ = state.particles.dem_substeps;
    if (lagged_map) {
      // Traced where the uninterrupted run last traced them, then mapped as it would be now.
      update_bodies();
      std::vector<imb::SolidBody> at_traces = bodies_;
      for (std::size_t k = 0; k < at_traces.size(); ++k) {
        at_traces[k].x = state.traced_positions[k].x;
        at_traces[k].y = state.traced_positions[k].y;
      }
      imb_.restore_traces(at_traces, fluid_);
    }
    map_particles();  // between steps the map is that of the current bodies
  }
}

void Simulation::map_particles() {
  ScopedPhase timed(timers_, Phase::kMapParticles);
  update_bodies();
  imb_.map(bodies_, fluid_);
}

void Simulation::update_bodies() {
  const auto disks = dem_->disks();
  bodies_.resize(disks.size());
  for (std::size_t k = 0; k < disks.size(); ++k) {
    const dem::Disk& d = disks[k];
    imb::SolidBody& b = bodies_[k];
    b.x = units_.length_to_lattice(d.position_m.x());
    b.y = units_.length_to_lattice(d.position_m.y());
    b.vx = units_.velocity_to_lattice(d.velocity_m_s.x());
    b.vy = units_.velocity_to_lattice(d.velocity_m_s.y());
    b.omega = d.omega_rad_s * units_.dt_s();  // rad per step
    b.radius = config_.coupling.hydrodynamic_radius_ratio * units_.length_to_lattice(d.radius_m);
  }
}

void Simulation::advance_particles() {
  ScopedPhase timed(timers_, Phase::kDem);
  for (std::size_t k = 0; k < loads_.size(); ++k) {
    const imb::BodyLoad& l = loads_[k];
    dem_->set_hydrodynamic_load(
        k, {units_.force_to_si(l.fx), units_.force_to_si(l.fy)}, units_.torque_to_si(l.torque));
  }
  if (!config_.particles.fixed) dem_substeps_ = dem_->advance(units_.dt_s());
}

void Simulation::step() {
  if (awaiting_restore_)
    throw std::logic_error(
        "Simulation::step: a bed built for a restore steps only after restore_state()");
  drive_fluid();
  if (dem_ && imb::ImbCoupling::traces_in_parallel(bodies_.size()) && omp_get_max_threads() > 1)
    step_particles_beside_free_rows();
  else
    step_fluid_then_particles();
  ++step_count_;
}

void Simulation::step_fluid_then_particles() {
  lbm::FluidStepTotals totals;
  {
    ScopedPhase timed(timers_, Phase::kFluid);
    totals = fluid_.stream_collide();
  }
  if (dem_ || closed_box()) {
    ScopedPhase timed(timers_, Phase::kCoupling);
    imb_.collide(fluid_, bodies_, loads_);
  }
  fluid_.finish_step();
  check_fluid(totals);
  last_bulk_velocity_ = totals.momentum_x / totals.mass;
  // The wall model reads the fluid's two wall rows and sets its wall stress and row relaxation;
  // the particles' chain reads the loads and hands the fluid its next covered cells: they share
  // nothing, and on two threads run at once. The chain ends with the map of the moved bodies for
  // the next step, so that between steps the map is that of the bodies observers see. The whole
  // chain goes to the first thread, whose block of rows holds the beads on the bottom wall: with
  // it on the second, the covered cells' data crossed between the cores every step and the
  // validation scene ran about 10% slower on two threads than with no overlap at all
  // (2026-12-17).
  const bool two_threads = wall_model_ && dem_ && omp_get_max_threads() > 1;
  const auto chain = [this] {
    if (!dem_) return;
    advance_and_check_particles();
    map_particles();
  };
  run_side_by_side(two_threads, chain, [this] { run_wall_model(); });
}

// A bed traced on the threads (bench/README.md): its DEM alone takes about as long as the
// fluid's rows without covered cells, which it does not need, so those rows and the wall model
// run beside it instead of before it. The map, on both threads, ends the step.
void Simulation::step_particles_beside_free_rows() {
  lbm::FluidStepTotals covered_rows;
  {
    ScopedPhase timed(timers_, Phase::kFluid);
    covered_rows = fluid_.collide_covered_rows();
  }
  // The particles read only the covered rows' momentum. Rows that show trouble make the whole
  // step's check below fail too, and it reports the fluid's blow-up, not what the particles
  // would have made of its loads.
  const bool loads_sane = lbm::partial_totals_are_sane(covered_rows, config_.sane_range);
  const auto particles = [&] {
    if (!loads_sane) return;
    {
      ScopedPhase timed(timers_, Phase::kCoupling);
      imb_.collide(fluid_, bodies_, loads_);
    }
    advance_and_check_particles();
  };
  const auto free_rows_and_wall = [this] {
    {
      ScopedPhase timed(timers_, Phase::kFluid);
      fluid_.collide_free_rows();
    }
    fluid_.finish_step();
    run_wall_model();
  };
  std::exception_ptr failure;
  try {
    run_side_by_side(true, particles, free_rows_and_wall);
  } catch (...) {
    failure = std::current_exception();
  }
  const lbm::FluidStepTotals totals = fluid_.row_pass_totals();
  check_fluid(totals);
  if (!loads_sane)
    throw std::logic_error(
        "Simulation::step: the covered rows' totals failed their check but the whole pass's did "
        "not (lbm::partial_totals_are_sane must imply totals_are_sane)");
  if (failure) std::rethrow_exception(failure);
  last_bulk_velocity_ = totals.momentum_x / totals.mass;
  map_particles();
}

void Simulation::run_wall_model() {
  if (!wall_model_) return;
  ScopedPhase timed(timers_, Phase::kFluid);
  update_wall_model();
  apply_wall_stress();
}

void Simulation::advance_and_check_particles() {
  advance_particles();
  check_particles();
  saltation_.update(dem_->disks(), time_s() + units_.dt_s());
}

void Simulation::sample_particles() {
  if (dem_) statistics_.sample(dem_->disks(), time_s());
}

void Simulation::check_particles() {
  const double height = dem_->parameters().domain.height_m;
  const double length = dem_->parameters().domain.length_m;
  for (const dem::Disk& d : dem_->disks()) {
    const double speed = d.velocity_m_s.norm();
    const bool finite = std::isfinite(speed) && d.position_m.allFinite();
    const bool inside = d.position_m.y() > -d.radius_m && d.position_m.y() < height + d.radius_m &&
                        (!closed_box() || (d.position_m.x() > -d.radius_m &&
                                           d.position_m.x() < length + d.radius_m));
    if (finite && inside && speed < config_.max_particle_speed_m_s) continue;
    std::ostringstream msg;
    msg << "particle blow-up at step " << step_count_ + 1 << " (t = " << time_s() + units_.dt_s()
        << " s): particle " << d.id << " at (" << d.position_m.x() << ", " << d.position_m.y()
        << ") m moves at " << speed << " m/s"
        << (inside ? "" : " and has left the pipe") << " (sane: below "
        << config_.max_particle_speed_m_s
        << " m/s, inside the walls). Likely causes: the DEM step is too large for the contact "
           "stiffness (lower particles.time_step_fraction), or the fluid force is unstable (tau "
           "too close to 1/2 in covered cells: try coupling.weighting: solid_fraction)";
    const int cx = static_cast<int>(units_.length_to_lattice(d.position_m.x()));
    const int cy = static_cast<int>(units_.length_to_lattice(d.position_m.y()));
    throw lbm::NumericalBlowup(msg.str(), step_count_ + 1, cx, cy);
  }
}

void Simulation::apply_wall_stress() {
  fluid_.streamed_row_velocity_x(0, wall_velocity_bottom_);
  fluid_.streamed_row_velocity_x(fluid_.ny() - 1, wall_velocity_top_);
  wall_model_->wall_accelerations(wall_velocity_bottom_, wall_velocity_top_,
                                  wall_acceleration_bottom_, wall_acceleration_top_);
  fluid_.set_wall_acceleration(wall_acceleration_bottom_, wall_acceleration_top_);
}

void Simulation::update_wall_model() {
  const auto rows = fluid_.row_totals();
  row_mean_velocity_.resize(rows.size());
  for (std::size_t j = 0; j < rows.size(); ++j)
    row_mean_velocity_[j] = rows[j].momentum_x / rows[j].mass;
  wall_model_->update(row_mean_velocity_);
  fluid_.set_row_relaxation(wall_model_->row_relaxation());
}

void Simulation::drive_fluid() {
  fluid_.set_body_acceleration(drive_.update(last_bulk_velocity_), 0.0);
}

void Simulation::check_fluid(const lbm::FluidStepTotals& totals) {
  const double cells = static_cast<double>(fluid_.nx()) * fluid_.ny();
  if (lbm::totals_are_sane(totals, cells, config_.sane_range)) return;
  int x = -1, y = -1;
  double rho = NAN, speed = NAN;
  lbm::find_insane_cell(fluid_, config_.sane_range, x, y, rho, speed);
  const double tau0 = fluid_.collision().tau0;
  std::ostringstream msg;
  msg << "numerical blow-up at step " << step_count_ + 1 << " (t = " << time_s() << " s): cell ("
      << x << ", " << y << ") at x = " << units_.length_to_si(x + 0.5)
      << " m, y = " << units_.length_to_si(y + 0.5) << " m has density " << rho
      << " and speed " << speed << " = " << units_.velocity_to_si(speed) << " m/s, Mach "
      << speed * std::sqrt(3.0) << " (lattice units; sane: density "
      << config_.sane_range.min_density << ".." << config_.sane_range.max_density << ", speed < "
      << config_.sane_range.max_speed << "). Likely causes: lattice Mach number too high (raise "
      << "the resolution or lower dt), tau0 = " << tau0
      << " too close to 1/2 without enough LES (raise the Smagorinsky constant or use the "
         "regularized operator)";
  throw lbm::NumericalBlowup(msg.str(), step_count_ + 1, x, y);
}

const lbm::MacroscopicFields& Simulation::macroscopic() {
  // The flow sample and the frame of one output interval share one pass.
  if (macroscopic_step_ == step_count_) return macroscopic_;
  ScopedPhase timed(timers_, Phase::kDiagnostics);
  fluid_.compute_macroscopic(macroscopic_);
  macroscopic_step_ = step_count_;
  return macroscopic_;
}

double Simulation::fluid_velocity_at_bead_top() {
  if (!dem_ || dem_->disks().empty()) return 0.0;
  double diameter = 0;
  for (const dem::Disk& disk : dem_->disks()) diameter = std::max(diameter, 2.0 * disk.radius_m);
  const int row = std::min(fluid_.ny() - 1, static_cast<int>(units_.length_to_lattice(diameter)));
  const lbm::MacroscopicFields& m = macroscopic();
  const auto eps = imb_.solid_fraction();
  double sum = 0;
  int cells = 0;
  for (int x = 0; x < fluid_.nx(); ++x) {
    const std::size_t c = static_cast<std::size_t>(row) * fluid_.nx() + x;
    if (eps[c] > 0.0) continue;
    sum += m.ux[c];
    ++cells;
  }
  return cells > 0 ? units_.velocity_to_si(sum / cells) : 0.0;
}

FlowSample Simulation::sample() {
  const lbm::FlowDiagnostics d = lbm::flow_diagnostics(macroscopic());
  FlowSample s;
  s.time_s = time_s();
  s.bulk_velocity_m_s = units_.velocity_to_si(d.bulk_velocity);
  s.max_velocity_m_s = units_.velocity_to_si(d.max_velocity);
  s.kinetic_energy_J = units_.energy_to_si(d.kinetic_energy);
  s.mass_kg = units_.mass_to_si(d.mass);
  const double rho = config_.fluid.density_kg_m3;
  const double height_m = units_.length_to_si(fluid_.ny());
  s.fluid_vx_at_bead_top_m_s = fluid_velocity_at_bead_top();
  s.drive_acceleration_m_s2 = units_.acceleration_to_si(fluid_.body_acceleration_x());
  s.pressure_gradient_Pa_m = -rho * s.drive_acceleration_m_s2;
  s.drive_wall_shear_Pa = 0.5 * rho * s.drive_acceleration_m_s2 * height_m;
  if (wall_model_) {
    // rho u_tau^2 averaged over both walls: the wall accelerations are -u_tau^2 sgn u per cell.
    double sum = 0;
    for (double a : wall_acceleration_bottom_) sum += std::abs(a);
    for (double a : wall_acceleration_top_) sum += std::abs(a);
    const double mean = sum / static_cast<double>(2 * fluid_.nx());
    const double stress_scale = rho * units_.velocity_to_si(1.0) * units_.velocity_to_si(1.0);
    s.model_wall_shear_Pa = stress_scale * mean;
    double top = 0;
    for (double a : wall_acceleration_top_) top += std::abs(a);
    s.top_wall_shear_Pa = stress_scale * top / static_cast<double>(fluid_.nx());
  }
  return s;
}

}  // namespace pf::sim
