// Velocity-Verlet integration of the disks with contact, wall, weight and hydrodynamic forces.
#include "engine/dem/dem_system.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "engine/dem/dem_validation.hpp"
#include "engine/dem/substep.hpp"

namespace pf::dem {

namespace {

double contact_period_s(const DemParameters& parameters, std::span<const Disk> disks) {
  if (disks.empty()) return std::numeric_limits<double>::infinity();
  const ContactParameters& c = parameters.contact;
  double stiffest_N_m = std::max(c.normal_stiffness_N_m, 3.0 * c.tangential_stiffness_N_m);
  if (c.rolling_model == RollingResistanceModel::elastic_plastic) {
    stiffest_N_m = std::max(stiffest_N_m,
                            4.5 * c.rolling_friction * c.rolling_friction * c.normal_stiffness_N_m);
  }
  return contact_half_period_s(lightest_effective_mass_kg(disks), stiffest_N_m);
}

// Contact, hydrodynamic and submerged weight (m - rho_f V) g, in the order the kicks sum them.
Eigen::Vector2d total_force_N(const Disk& disk, double submerged_mass_kg,
                              const Eigen::Vector2d& gravity_m_s2) {
  return disk.contact_force_N + disk.hydro_force_N + submerged_mass_kg * gravity_m_s2;
}

ContactBody body_of(const Disk& disk, const Eigen::Vector2d& dashpot_velocity_m_s) {
  return ContactBody{disk.velocity_m_s, disk.omega_rad_s, disk.radius_m, dashpot_velocity_m_s};
}

}  // namespace

DemSystem::DemSystem(DemParameters parameters, std::vector<Disk> disks)
    : DemSystem(std::move(parameters), std::move(disks), true) {}

DemSystem::DemSystem(DemParameters parameters, std::vector<Disk> disks, bool evaluate_forces)
    : parameters_(std::move(parameters)),
      law_(make_contact_coefficients(parameters_.contact)),
      disks_(std::move(disks)),
      wall_damping_N_s_m_(wall_damping_N_s_m<Disk>(disks_, law_)),
      contact_period_s_(contact_period_s(parameters_, disks_)) {
  for (const Disk& disk : disks_) {
    submerged_mass_kg_.push_back(disk.mass_kg - parameters_.fluid_density_kg_m3 * disk.volume_m3());
  }
  if (evaluate_forces) {
    for (const Disk& disk : disks_) predicted_velocity_m_s_.push_back(disk.velocity_m_s);
    evaluate_contact_forces(0.0);
  }
}

DemSystem DemSystem::restore(DemParameters parameters, std::vector<Disk> disks,
                             std::vector<ContactHistoryEntry> history, double time_s) {
  DemSystem system(std::move(parameters), std::move(disks), false);
  system.history_ = ContactHistory(std::move(history));
  system.time_s_ = time_s;
  return system;
}

std::vector<std::string> DemSystem::validate() const {
  return validate_dem_setup(parameters_, disks_);
}

double DemSystem::stable_time_step_s() const {
  return parameters_.time_step_fraction * contact_period_s_;
}

int DemSystem::advance(double dt_outer_s) {
  const int substeps = substep_count(dt_outer_s, stable_time_step_s());
  const double dt_s = dt_outer_s / substeps;
  for (int substep = 0; substep < substeps; ++substep) step(dt_s);
  return substeps;
}

void DemSystem::step(double dt_s) {
  const double half_dt_s = 0.5 * dt_s;
  kick(half_dt_s);
  const Domain& domain = parameters_.domain;
  const Eigen::Vector2d& gravity_m_s2 = parameters_.gravity_m_s2;
  predicted_velocity_m_s_.resize(disks_.size());
  // Drift, and the dashpot velocities. The spring increments use the half-step velocities
  // (v_half dt is exactly this step's displacement); the dashpot uses v_{n+1} predicted with
  // the old forces, v_half + dt/2 a_n: with v_half alone it lags by dt/2, a first-order error
  // in the restitution (-2.1% for e = 0.3 at the default step; -0.6% with the prediction,
  // and second order).
  for (std::size_t i = 0; i < disks_.size(); ++i) {
    Disk& disk = disks_[i];
    disk.position_m += dt_s * disk.velocity_m_s;
    disk.angle_rad += dt_s * disk.omega_rad_s;
    if (domain.periodic_x) disk.position_m.x() = wrap_x(disk.position_m.x(), domain.length_m);
    predicted_velocity_m_s_[i] =
        disk.velocity_m_s +
        velocity_gain_s_kg_[i] * total_force_N(disk, submerged_mass_kg_[i], gravity_m_s2);
  }
  // Forces at the new positions, then the second half kick.
  evaluate_contact_forces(dt_s);
  kick(half_dt_s);
  time_s_ += dt_s;
}

void DemSystem::set_kick_gains(double half_dt_s) {
  if (half_dt_s == gains_half_dt_s_ && velocity_gain_s_kg_.size() == disks_.size()) return;
  velocity_gain_s_kg_.clear();
  spin_gain_s_kg_m2_.clear();
  for (const Disk& disk : disks_) {
    velocity_gain_s_kg_.push_back(half_dt_s / disk.mass_kg);
    spin_gain_s_kg_m2_.push_back(half_dt_s / disk.inertia_kg_m2);
  }
  gains_half_dt_s_ = half_dt_s;
}

void DemSystem::kick(double half_dt_s) {
  set_kick_gains(half_dt_s);
  const Eigen::Vector2d& gravity_m_s2 = parameters_.gravity_m_s2;
  if (local_damping_ == 0.0) {
    for (std::size_t i = 0; i < disks_.size(); ++i) {
      Disk& disk = disks_[i];
      disk.velocity_m_s +=
          velocity_gain_s_kg_[i] * total_force_N(disk, submerged_mass_kg_[i], gravity_m_s2);
      disk.omega_rad_s += spin_gain_s_kg_m2_[i] * (disk.contact_torque_N_m + disk.hydro_torque_N_m);
    }
    return;
  }
  // F - alpha |F| sgn(v), per component; sgn(0) = 0 leaves a disk at rest its whole force.
  const auto damped = [alpha = local_damping_](double force, double velocity) {
    const double against = velocity > 0.0 ? 1.0 : (velocity < 0.0 ? -1.0 : 0.0);
    return force - alpha * std::abs(force) * against;
  };
  for (std::size_t i = 0; i < disks_.size(); ++i) {
    Disk& disk = disks_[i];
    const Eigen::Vector2d force = total_force_N(disk, submerged_mass_kg_[i], gravity_m_s2);
    const double torque = disk.contact_torque_N_m + disk.hydro_torque_N_m;
    disk.velocity_m_s.x() += velocity_gain_s_kg_[i] * damped(force.x(), disk.velocity_m_s.x());
    disk.velocity_m_s.y() += velocity_gain_s_kg_[i] * damped(force.y(), disk.velocity_m_s.y());
    disk.omega_rad_s += spin_gain_s_kg_m2_[i] * damped(torque, disk.omega_rad_s);
  }
}

void DemSystem::set_local_damping(double alpha) {
  if (!(alpha >= 0.0 && alpha < 1.0))
    throw std::invalid_argument("DemSystem: the local damping must lie in [0, 1)");
  local_damping_ = alpha;
}

Eigen::Vector2d DemSystem::submerged_weight_N(const Disk& disk) const {
  return (disk.mass_kg - parameters_.fluid_density_kg_m3 * disk.volume_m3()) *
         parameters_.gravity_m_s2;
}

void DemSystem::set_hydrodynamic_load(std::size_t index, const Eigen::Vector2d& force_N,
                                      double torque_N_m) {
  disks_.at(index).hydro_force_N = force_N;
  disks_[index].hydro_torque_N_m = torque_N_m;
}

void DemSystem::clear_hydrodynamic_loads() {
  for (Disk& disk : disks_) {
    disk.hydro_force_N.setZero();
    disk.hydro_torque_N_m = 0.0;
  }
}

namespace {

ContactSprings springs_of(const ContactHistoryEntry* entry) {
  return entry ? ContactSprings{entry->tangential_spring_m, entry->rolling_spring_torque_N_m}
               : ContactSprings{};
}

}  // namespace

void DemSystem::evaluate_contact_forces(double dt_s) {
  for (Disk& disk : disks_) {
    disk.contact_force_N.setZero();
    disk.contact_torque_N_m = 0.0;
  }
  contacts_.clear();
  next_history_.clear();
  wall_history_.clear();
  evaluate_disk_contacts(dt_s);
  evaluate_wall_contacts(dt_s);
  // Both lists are sorted when ids grow with the index (the placements' numbering): merged in
  // O(C); otherwise sorted. Either way the stored order depends only on the keys.
  merge_by_key(next_history_, wall_history_, merged_history_);
  history_.exchange(merged_history_);
}

// Disk-disk contacts, in sorted index order (deterministic accumulation). Both loops meet
// their keys in increasing order when ids grow with the index: each searches the history
// from where its last key was.
void DemSystem::evaluate_disk_contacts(double dt_s) {
  const Domain& domain = parameters_.domain;
  const std::vector<IndexPair>& pairs = neighbours_.pairs(disks_, domain);
  if (neighbours_.builds() != pair_constants_build_) {
    list_pair_constants<Disk>(disks_, pairs, law_, pair_constants_);
    pair_constants_build_ = neighbours_.builds();
  }
  std::size_t cursor = 0;
  for (const PairConstants& pair : pair_constants_) {
    Disk& first = disks_[pair.first_index];
    Disk& second = disks_[pair.second_index];
    const Eigen::Vector2d d =
        separation(first.position_m, second.position_m, domain.periodic_x, domain.length_m);
    // The list also holds pairs within its skin: those are left without a square root.
    const double contact_m = pair.contact_distance_m;
    if (!(d.squaredNorm() < contact_m * contact_m)) continue;
    const double distance_m = d.norm();
    ContactGeometry geometry;
    geometry.overlap_m = contact_m - distance_m;
    if (!(geometry.overlap_m > 0.0) || distance_m == 0.0) continue;
    geometry.normal = d / distance_m;
    geometry.effective_mass_kg = pair.effective_mass_kg;
    geometry.effective_radius_m = pair.effective_radius_m;
    const ContactHistoryEntry* entry = history_.find(pair.key, cursor);
    const ContactOutcome outcome = evaluate_contact(
        law_, pair.normal_damping_N_s_m, body_of(first, predicted_velocity_m_s_[pair.first_index]),
        body_of(second, predicted_velocity_m_s_[pair.second_index]), geometry, springs_of(entry),
        dt_s, entry == nullptr);
    first.contact_force_N -= outcome.force_on_second_N;
    second.contact_force_N += outcome.force_on_second_N;
    first.contact_torque_N_m += outcome.torque_on_first_N_m;
    second.contact_torque_N_m += outcome.torque_on_second_N_m;
    record_contact(pair.key, pair.first_index, pair.second_index, geometry, outcome, next_history_);
  }
}

// Disk-wall contacts: the wall is the second body, at rest, normal pointing into it. The end
// walls of a closed box use the same law as the pipe walls.
void DemSystem::evaluate_wall_contacts(double dt_s) {
  struct Wall {
    int id;
    double normal_x, normal_y;  // signed zeros as -UnitX() and -UnitY() have them
  };
  // In increasing wall id, so that the wall history stays sorted.
  static constexpr Wall kWalls[] = {{kRightWallId, 1.0, 0.0},
                                    {kLeftWallId, -1.0, -0.0},
                                    {kTopWallId, 0.0, 1.0},
                                    {kBottomWallId, -0.0, -1.0}};
  const Domain& domain = parameters_.domain;
  const bool closed = !domain.periodic_x;
  std::size_t cursor = 0;
  const int count = static_cast<int>(disks_.size());
  for (int i = 0; i < count; ++i) {
    Disk& disk = disks_[i];
    const Eigen::Vector2d& x = disk.position_m;
    const double overlaps_m[] = {closed ? disk.radius_m - (domain.length_m - x.x()) : 0.0,
                                 closed ? disk.radius_m - x.x() : 0.0,
                                 disk.radius_m - (domain.height_m - x.y()), disk.radius_m - x.y()};
    // Most disks touch no wall.
    if (!(overlaps_m[0] > 0.0 || overlaps_m[1] > 0.0 || overlaps_m[2] > 0.0 || overlaps_m[3] > 0.0))
      continue;
    for (int w = 0; w < 4; ++w) {
      if (!(overlaps_m[w] > 0.0)) continue;
      ContactGeometry geometry;
      geometry.normal = {kWalls[w].normal_x, kWalls[w].normal_y};
      geometry.overlap_m = overlaps_m[w];
      geometry.effective_mass_kg = disk.mass_kg;
      geometry.effective_radius_m = disk.radius_m;
      const ContactKey key{disk.id, kWalls[w].id};
      const ContactHistoryEntry* entry = history_.find(key, cursor);
      const ContactOutcome outcome =
          evaluate_contact(law_, wall_damping_N_s_m_[i], body_of(disk, predicted_velocity_m_s_[i]),
                           ContactBody{}, geometry, springs_of(entry), dt_s, entry == nullptr);
      disk.contact_force_N -= outcome.force_on_second_N;
      disk.contact_torque_N_m += outcome.torque_on_first_N_m;
      record_contact(key, i, -1, geometry, outcome, wall_history_);
    }
  }
}

void DemSystem::record_contact(const ContactKey& key, int first, int second,
                               const ContactGeometry& geometry, const ContactOutcome& outcome,
                               std::vector<ContactHistoryEntry>& history) {
  history.push_back(
      {key, outcome.springs.tangential_spring_m, outcome.springs.rolling_spring_torque_N_m});
  contacts_.push_back({key, first, second, geometry.normal, geometry.overlap_m,
                       outcome.normal_force_N, outcome.tangential_force_N, outcome.springs,
                       outcome.sliding});
}

}  // namespace pf::dem
