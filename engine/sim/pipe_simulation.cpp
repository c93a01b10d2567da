// The 3D pipe's time loop (see pipe_simulation.hpp).
#include "engine/sim/pipe_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/lbm/numerical_blowup.hpp"
#include "engine/lbm/pipe_profile.hpp"
#include "engine/sim/lattice_parameters.hpp"
#include "engine/sim/pipe_spheres.hpp"
#include "engine/sim/sphere_lattice_exchange.hpp"

namespace pf::sim {

namespace {

// Each radial bin's mean axial velocity (rho u_x over rho) of the initial
// fields, summed plane by plane in global plane order like the solver's sums.
std::vector<double> initial_bin_velocity(const lbm::PipeMixingLengthModel& model,
                                         const lbm::PipeMacroscopic& m, SlabCommunicator& comm,
                                         const AxisSlab& slab) {
  const int bins = model.bins();
  const std::span<const int> bin_of_cell = model.bin_of_cell();
  const std::size_t nx = static_cast<std::size_t>(slab.planes);
  const int width = 2 * bins;
  std::vector<double> planes(nx * width, 0.0);
  for (std::size_t c = 0; c < m.rho.size(); ++c) {
    const int b = bin_of_cell[c / nx];
    if (b < 0) continue;
    double* plane = planes.data() + (c % nx) * width + 2 * b;
    plane[0] += m.rho[c];
    plane[1] += m.rho[c] * m.ux[c];
  }
  const auto maximum = std::make_unique<bool[]>(width);
  const std::vector<double> t =
      axis_totals(comm, slab, planes, width, {maximum.get(), std::size_t(width)});
  std::vector<double> u(bins);
  for (int b = 0; b < bins; ++b) u[b] = t[2 * b + 1] / t[2 * b];
  return u;
}

lbm::PipeLatticeParameters pipe_lattice(const SimulationConfig& c) {
  lbm::PipeLatticeParameters p;
  p.nx = lattice_cells(c.pipe.length_m, c.lattice.dx_m);
  p.boundary = lbm::CrossSectionBoundary::kRoundPipe;
  p.diameter = c.pipe.diameter_m / c.lattice.dx_m;
  p.precision = c.fluid.precision;
  p.streaming = c.fluid.streaming;
  return p;
}

}  // namespace

UnitConverter pipe_units(const SimulationConfig& c) {
  return UnitConverter(c.lattice.dx_m, c.lattice.dt_s, c.fluid.density_kg_m3, c.lattice.dx_m);
}

PipeLatticeSize pipe_lattice_size(const SimulationConfig& config) {
  // In double first: a hostile dx must give a refusal with the bytes, not an int overflow.
  const double along = std::round(config.pipe.length_m / config.lattice.dx_m);
  const double diameter = config.pipe.diameter_m / config.lattice.dx_m;
  const double across = std::ceil(diameter) + 2;
  PipeLatticeSize s;
  s.diameter = diameter;
  const double population_bytes =
      config.fluid.precision == lbm::PopulationPrecision::kFloat32 ? sizeof(float) : sizeof(double);
  // Pull: two lattices; AA: one.
  const double lattices = config.fluid.streaming == lbm::StreamingScheme::kAa ? 1 : 2;
  const double bytes_per_cell = lattices * lbm::D3Q19::kQ * population_bytes + 4 * sizeof(double);
  s.bytes = along * across * across * bytes_per_cell;
  constexpr double kMaxCells = 1e15;
  if (!(along * across * across < kMaxCells)) return s;  // nx, n and cells stay 0
  s.nx = static_cast<int>(along);
  s.n = static_cast<int>(across);
  s.cells = static_cast<std::size_t>(along * across * across);
  return s;
}

PipeSimulation::PipeSimulation(const SimulationConfig& config, SlabCommunicator& comm)
    : config_(config),
      units_(pipe_units(config)),
      fluid_(pipe_lattice(config), collision_parameters(config, units_), comm),
      drive_(drive_parameters(config.drive, units_)),
      saltation_(config.particles.saltation_threshold_diameters) {
  const InitialFlowConfig& init = config.initial_flow;
  lbm::PowerLawProfile profile;
  profile.exponent = init.exponent;
  profile.perturbation = init.perturbation;
  profile.seed = init.seed;
  profile.centreline_velocity =
      initial_centreline_velocity(init, units_, lbm::pipe_power_law_bulk_ratio(init.exponent));
  lbm::pipe_power_law_fields(profile, fluid_, macroscopic_);
  if (has_particles(config)) {
    if (const auto problems = validate_spheres(config); !problems.empty()) {
      std::string message = problems.front();
      for (std::size_t k = 1; k < problems.size(); ++k) message += "; " + problems[k];
      throw std::invalid_argument(message);
    }
    spheres_.emplace(sphere_dem_parameters(config), initial_spheres(config));
    coupling_.emplace(fluid_, imb::SphereImbParameters{config.coupling.weighting,
                                                       config.coupling.solid_velocity});
    map_spheres();
    saltation_.set_floor_height(pipe_bottom_y_m(config));
    saltation_.update(spheres_->spheres(), 0.0);
    // As in 2D (FluidInsideParticles): the fluid under a sphere starts with the sphere.
    if (init.fluid_inside_particles == FluidInsideParticles::kParticleVelocity)
      coupling_->blend_solid_velocity(solids_, macroscopic_.ux, macroscopic_.uy, macroscopic_.uz);
  }
  fluid_.initialize_equilibrium(macroscopic_.rho, macroscopic_.ux, macroscopic_.uy, macroscopic_.uz);
  std::vector<double> planes(fluid_.nx(), 0.0);
  const std::size_t nx = static_cast<std::size_t>(fluid_.nx());
  for (std::size_t c = 0; c < macroscopic_.ux.size(); ++c) planes[c % nx] += macroscopic_.ux[c];
  constexpr bool kSum[1] = {false};
  const double sum_ux = axis_totals(comm, fluid_.slab(), planes, 1, kSum)[0];
  last_bulk_velocity_ = sum_ux / static_cast<double>(fluid_.global_fluid_cells());
  if (config.fluid.wall_model == lbm::WallModel::kMixingLength) {
    wall_model_ = std::make_unique<lbm::PipeMixingLengthModel>(
        fluid_.cross_section(), units_.viscosity_to_lattice(config.fluid.viscosity_m2_s));
    fluid_.set_radial_bins(wall_model_->bin_of_cell(), wall_model_->bins());
    fluid_.set_wall_function(&wall_model_->wall_function());
    // The first step already sees the eddy viscosity of the initial profile.
    update_wall_model(initial_bin_velocity(*wall_model_, macroscopic_, comm, fluid_.slab()));
  }
}

void PipeSimulation::sample_particles() {
  if (spheres_) statistics_.sample(spheres_->spheres(), time_s());
}

void PipeSimulation::map_spheres() {
  ScopedPhase timed(timers_, Phase::kMapParticles);
  solid_spheres(spheres_->spheres(), units_, solids_);
  coupling_->map(solids_);
}

void PipeSimulation::advance_spheres() {
  ScopedPhase timed(timers_, Phase::kDem);
  hand_loads_to_dem(loads_, units_, *spheres_);
  if (!config_.particles.fixed) dem_substeps_ = spheres_->advance(units_.dt_s());
}

void PipeSimulation::check_spheres() const {
  const dem::PipeDomain& domain = spheres_->parameters().domain;
  for (const dem::Sphere& s : spheres_->spheres()) {
    const double speed = s.velocity_m_s.norm();
    const Eigen::Vector2d off_axis(s.position_m.y() - domain.axis_yz_m.x(),
                                   s.position_m.z() - domain.axis_yz_m.y());
    const bool finite = std::isfinite(speed) && s.position_m.allFinite();
    const bool inside = off_axis.norm() < domain.radius_m;
    if (finite && inside && speed < config_.max_particle_speed_m_s) continue;
    std::ostringstream msg;
    msg << "particle blow-up at step " << step_count_ + 1 << " (t = " << time_s() + units_.dt_s()
        << " s) in the 3D pipe: sphere " << s.id << " at (" << s.position_m.x() << ", "
        << s.position_m.y() << ", " << s.position_m.z() << ") m moves at " << speed << " m/s"
        << (inside ? "" : " and has left the pipe") << " (sane: below "
        << config_.max_particle_speed_m_s
        << " m/s, centre inside the wall). Likely causes: the DEM step is too large for the "
           "contact stiffness (lower particles.time_step_fraction), or the fluid force is "
           "unstable (tau too close to 1/2 in covered cells: try coupling.weighting: "
           "solid_fraction)";
    const int cx = static_cast<int>(units_.length_to_lattice(s.position_m.x()));
    const int cy = static_cast<int>(units_.length_to_lattice(s.position_m.y()));
    throw lbm::NumericalBlowup(msg.str(), step_count_ + 1, cx, cy);
  }
}

void PipeSimulation::update_wall_model(std::span<const double> bin_mean_velocity) {
  wall_model_->update(bin_mean_velocity);
  fluid_.set_cell_relaxation(wall_model_->cell_relaxation());
}

void PipeSimulation::step() {
  fluid_.set_body_acceleration({drive_.update(last_bulk_velocity_), 0.0, 0.0});
  if (spheres_) map_spheres();
  lbm::PipeStepTotals totals;
  // With spheres, SphereCoupling::step() in its three parts, timed apart as in 2D.
  if (spheres_) {
    ScopedPhase timed(timers_, Phase::kCoupling);
    coupling_->capture_streamed(fluid_);
  }
  {
    ScopedPhase timed(timers_, Phase::kFluid);
    totals = fluid_.step();
  }
  if (spheres_) {
    ScopedPhase timed(timers_, Phase::kCoupling);
    coupling_->collide(fluid_, solids_, loads_);
  }
  check_fluid(totals);
  last_bulk_velocity_ = totals.momentum[0] / totals.mass;
  last_max_speed_ = std::sqrt(totals.max_speed2);
  if (wall_model_) {
    ScopedPhase timed(timers_, Phase::kFluid);
    const auto mass = fluid_.bin_mass();
    const auto momentum = fluid_.bin_momentum_x();
    bin_velocity_.resize(mass.size());
    for (std::size_t b = 0; b < mass.size(); ++b) bin_velocity_[b] = momentum[b] / mass[b];
    update_wall_model(bin_velocity_);
  }
  if (spheres_) {
    advance_spheres();
    check_spheres();
    saltation_.update(spheres_->spheres(), time_s() + units_.dt_s());
  }
  ++step_count_;
}

void PipeSimulation::check_fluid(const lbm::PipeStepTotals& totals) const {
  const lbm::FluidStepTotals as_2d{totals.mass, totals.momentum[0],
                                   totals.momentum[1] + totals.momentum[2], totals.max_speed2};
  const double cells = static_cast<double>(fluid_.global_fluid_cells());
  if (lbm::totals_are_sane(as_2d, cells, config_.sane_range)) return;
  std::ostringstream msg;
  msg << "numerical blow-up at step " << step_count_ + 1 << " (t = " << time_s()
      << " s) in the 3D pipe: mean density " << totals.mass / cells << ", largest speed "
      << std::sqrt(totals.max_speed2) << " (lattice units; sane: density "
      << config_.sane_range.min_density << ".." << config_.sane_range.max_density << ", speed < "
      << config_.sane_range.max_speed << "), tau0 = " << fluid_.collision().tau0
      << ". Likely causes: lattice Mach number too high (raise the resolution or lower dt), tau0 "
         "too close to 1/2 without enough LES (raise the Smagorinsky constant or use the "
         "regularized operator)";
  throw lbm::NumericalBlowup(msg.str(), step_count_ + 1, -1, -1);
}

void PipeSimulation::restore_state(PipeSimulationState state) {
  if (const std::string problem =
          state.particles.count_problem(spheres_ ? spheres_->spheres().size() : 0, "spheres");
      !problem.empty())
    throw std::invalid_argument("restore_state: " + problem);
  const std::size_t cells = fluid_.cells();
  if (state.populations.size() != lbm::D3Q19::kQ * cells)
    throw std::invalid_argument("restore_state: " + std::to_string(state.populations.size()) +
                                " populations for a slab that holds " +
                                std::to_string(lbm::D3Q19::kQ * cells));
  const std::size_t model_bins = wall_model_ ? std::size_t(wall_model_->bins()) : 0;
  if (state.wall_model_velocity.size() != model_bins)
    throw std::invalid_argument("restore_state: " + std::to_string(state.wall_model_velocity.size()) +
                                " near-wall model velocities for a run whose model has " +
                                std::to_string(model_bins) + " radial bins");
  // Built first: a bad contact history (repeated keys) throws before anything changes.
  std::optional<dem::SphereSystem> restored;
  if (spheres_)
    restored.emplace(dem::SphereSystem::restore(sphere_dem_parameters(config_),
                                                std::move(state.particles.bodies),
                                                std::move(state.particles.contact_history),
                                                state.particles.dem_time_s));
  if (wall_model_) update_wall_model(state.wall_model_velocity);
  fluid_.restore_stored_populations(state.populations);
  fluid_.set_body_acceleration(state.body_acceleration);
  drive_.restore(state.drive_integral, state.drive_acceleration);
  last_bulk_velocity_ = state.last_bulk_velocity;
  step_count_ = state.step_count;
  macroscopic_step_ = -1;
  whole_step_ = -1;
  saltation_.restore(std::move(state.particles.saltation));
  statistics_ = std::move(state.particles.statistics);
  if (spheres_) {
    spheres_ = std::move(restored);
    loads_ = std::move(state.particles.loads);
    dem_substeps_ = state.particles.dem_substeps;
    map_spheres();  // the cover map observers read between steps; step() redoes it
  }
}

const lbm::PipeMacroscopic& PipeSimulation::macroscopic() {
  if (macroscopic_step_ == step_count_) return macroscopic_;
  ScopedPhase timed(timers_, Phase::kDiagnostics);
  fluid_.compute_macroscopic(macroscopic_);
  macroscopic_step_ = step_count_;
  return macroscopic_;
}

const lbm::PipeMacroscopic& PipeSimulation::whole_macroscopic() {
  const lbm::PipeMacroscopic& local = macroscopic();
  SlabCommunicator& comm = fluid_.communicator();
  if (comm.ranks() == 1) return local;
  if (whole_step_ == step_count_) return whole_;
  const std::size_t rows = std::size_t(fluid_.n()) * fluid_.n();
  gather_rows_to_first(comm, fluid_.slab(), rows, local.rho, whole_.rho);
  gather_rows_to_first(comm, fluid_.slab(), rows, local.ux, whole_.ux);
  gather_rows_to_first(comm, fluid_.slab(), rows, local.uy, whole_.uy);
  gather_rows_to_first(comm, fluid_.slab(), rows, local.uz, whole_.uz);
  whole_step_ = step_count_;
  return whole_;
}

double PipeSimulation::fluid_velocity_at_bead_top(const lbm::PipeMacroscopic& m) {
  if (!spheres_ || spheres_->spheres().empty()) return 0.0;
  double diameter_m = 0;
  for (const dem::Sphere& s : spheres_->spheres()) diameter_m = std::max(diameter_m, 2.0 * s.radius_m);
  const int n = fluid_.n();
  const int j = std::min(n - 1, static_cast<int>(units_.length_to_lattice(pipe_bottom_y_m(config_) +
                                                                          diameter_m)));
  // The mid-plane: the one cell column on it, or the two either side when it runs between.
  const double axis_z = fluid_.cross_section().centre;
  const int k0 = static_cast<int>(std::floor(axis_z - 0.5));
  const int k1 = axis_z - 0.5 == k0 ? k0 : k0 + 1;
  const std::span<const std::size_t> covered = coupling_->covered_cells();
  const std::size_t nx = static_cast<std::size_t>(fluid_.nx());
  constexpr bool kSum[2] = {false, false};
  std::vector<double> planes(2 * nx, 0.0);  // per plane: sum u_x, cells
  for (std::size_t x = 0; x < nx; ++x)
    for (int k = k0; k <= k1; ++k) {
      if (!fluid_.is_fluid(j, k)) continue;
      const std::size_t c = fluid_.index(static_cast<int>(x), j, k);
      if (std::binary_search(covered.begin(), covered.end(), c)) continue;
      planes[2 * x] += m.ux[c];
      planes[2 * x + 1] += 1.0;
    }
  const std::vector<double> t = axis_totals(fluid_.communicator(), fluid_.slab(), planes, 2, kSum);
  return t[1] > 0 ? units_.velocity_to_si(t[0] / t[1]) : 0.0;
}

FlowSample PipeSimulation::sample() {
  const lbm::PipeMacroscopic& m = macroscopic();
  // Per plane over the cells in order, then the planes in global order
  // (axis_totals): the same bits for any number of ranks. Solid cells hold 0.
  constexpr int kWidth = 4;  // sum u_x, kinetic energy, mass, largest u^2
  constexpr bool kMaximum[kWidth] = {false, false, false, true};
  const std::size_t nx = static_cast<std::size_t>(fluid_.nx());
  std::vector<double> planes(nx * kWidth, 0.0);
  for (std::size_t c = 0; c < m.rho.size(); ++c) {
    const double u2 = m.ux[c] * m.ux[c] + m.uy[c] * m.uy[c] + m.uz[c] * m.uz[c];
    double* plane = planes.data() + (c % nx) * kWidth;
    plane[0] += m.ux[c];
    plane[1] += 0.5 * m.rho[c] * u2;
    plane[2] += m.rho[c];
    plane[3] = std::max(plane[3], u2);
  }
  const std::vector<double> t =
      axis_totals(fluid_.communicator(), fluid_.slab(), planes, kWidth, kMaximum);
  const double sum_ux = t[0], energy = t[1], mass = t[2], max_u2 = t[3];
  FlowSample s;
  s.time_s = time_s();
  s.bulk_velocity_m_s =
      units_.velocity_to_si(sum_ux / static_cast<double>(fluid_.global_fluid_cells()));
  s.max_velocity_m_s = units_.velocity_to_si(std::sqrt(max_u2));
  s.kinetic_energy_J = units_.energy_to_si(energy);
  s.mass_kg = units_.mass_to_si(mass);
  const double rho = config_.fluid.density_kg_m3;
  s.drive_acceleration_m_s2 = units_.acceleration_to_si(fluid_.body_acceleration()[0]);
  s.pressure_gradient_Pa_m = -rho * s.drive_acceleration_m_s2;
  s.drive_wall_shear_Pa = 0.25 * rho * s.drive_acceleration_m_s2 * config_.pipe.diameter_m;
  s.fluid_vx_at_bead_top_m_s = fluid_velocity_at_bead_top(m);
  return s;
}

}  // namespace pf::sim
