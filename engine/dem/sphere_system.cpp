// Velocity-Verlet integration of the spheres with contact, wall, weight and hydrodynamic loads.
#include "engine/dem/sphere_system.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "engine/dem/sphere_validation.hpp"
#include "engine/dem/substep.hpp"

namespace pf::dem {

namespace {

double contact_period_s(const SphereDemParameters& parameters, std::span<const Sphere> spheres) {
  if (spheres.empty()) return std::numeric_limits<double>::infinity();
  const ContactParameters& c = parameters.contact;
  double stiffest_N_m = std::max(c.normal_stiffness_N_m, 3.5 * c.tangential_stiffness_N_m);
  if (c.rolling_model == RollingResistanceModel::elastic_plastic) {
    stiffest_N_m = std::max(
        stiffest_N_m, 5.625 * c.rolling_friction * c.rolling_friction * c.normal_stiffness_N_m);
  }
  return contact_half_period_s(lightest_effective_mass_kg(spheres), stiffest_N_m);
}

SphereContactBody body_of(const Sphere& sphere, const Eigen::Vector3d& dashpot_velocity_m_s) {
  return SphereContactBody{sphere.velocity_m_s, sphere.omega_rad_s, sphere.radius_m,
                           dashpot_velocity_m_s};
}

SphereContactSprings springs_of(const SphereContactHistoryEntry* entry) {
  return entry ? SphereContactSprings{entry->tangential_spring_m, entry->rolling_spring_torque_N_m}
               : SphereContactSprings{};
}

// The rotation by omega dt, applied in the world frame: exact for a constant omega over the
// substep (a sphere's omega changes only through the kicks).
Eigen::Quaterniond rotated(const Eigen::Quaterniond& orientation, const Eigen::Vector3d& omega,
                           double dt_s) {
  const double angle = omega.norm() * dt_s;
  if (angle == 0.0) return orientation;
  return (Eigen::Quaterniond(Eigen::AngleAxisd(angle, omega.normalized())) * orientation)
      .normalized();
}

}  // namespace

SphereSystem::SphereSystem(SphereDemParameters parameters, std::vector<Sphere> spheres)
    : SphereSystem(std::move(parameters), std::move(spheres), true) {}

SphereSystem::SphereSystem(SphereDemParameters parameters, std::vector<Sphere> spheres,
                           bool evaluate_forces)
    : parameters_(std::move(parameters)),
      law_(make_contact_coefficients(parameters_.contact)),
      spheres_(std::move(spheres)),
      wall_damping_N_s_m_(wall_damping_N_s_m<Sphere>(spheres_, law_)),
      contact_period_s_(contact_period_s(parameters_, spheres_)) {
  if (evaluate_forces) {
    for (const Sphere& sphere : spheres_) predicted_velocity_m_s_.push_back(sphere.velocity_m_s);
    evaluate_contact_forces(0.0);
  }
}

SphereSystem SphereSystem::restore(SphereDemParameters parameters, std::vector<Sphere> spheres,
                                   std::vector<SphereContactHistoryEntry> history, double time_s) {
  SphereSystem system(std::move(parameters), std::move(spheres), false);
  system.history_ = SphereContactHistory(std::move(history));
  system.time_s_ = time_s;
  return system;
}

std::vector<std::string> SphereSystem::validate() const {
  return validate_sphere_setup(parameters_, spheres_);
}

double SphereSystem::stable_time_step_s() const {
  return parameters_.time_step_fraction * contact_period_s_;
}

int SphereSystem::advance(double dt_outer_s) {
  const int substeps = substep_count(dt_outer_s, stable_time_step_s());
  const double dt_s = dt_outer_s / substeps;
  for (int substep = 0; substep < substeps; ++substep) step(dt_s);
  return substeps;
}

void SphereSystem::step(double dt_s) {
  const double half_dt_s = 0.5 * dt_s;
  kick(half_dt_s);
  const PipeDomain& domain = parameters_.domain;
  for (Sphere& sphere : spheres_) {
    sphere.position_m += dt_s * sphere.velocity_m_s;
    sphere.orientation = rotated(sphere.orientation, sphere.omega_rad_s, dt_s);
    if (domain.periodic_x) sphere.position_m.x() = wrap_x(sphere.position_m.x(), domain.length_m);
  }
  // Forces at the new positions; the dashpot sees v_{n+1} predicted with the old forces, as
  // in 2D (DemSystem::step gives the reason: second order in the restitution).
  predicted_velocity_m_s_.resize(spheres_.size());
  for (std::size_t i = 0; i < spheres_.size(); ++i) {
    const Sphere& sphere = spheres_[i];
    predicted_velocity_m_s_[i] =
        sphere.velocity_m_s +
        (half_dt_s / sphere.mass_kg) *
            (sphere.contact_force_N + sphere.hydro_force_N + submerged_weight_N(sphere));
  }
  evaluate_contact_forces(dt_s);
  kick(half_dt_s);
  time_s_ += dt_s;
}

void SphereSystem::kick(double half_dt_s) {
  for (Sphere& sphere : spheres_) {
    const Eigen::Vector3d force_N =
        sphere.contact_force_N + sphere.hydro_force_N + submerged_weight_N(sphere);
    sphere.velocity_m_s += (half_dt_s / sphere.mass_kg) * force_N;
    // Isotropic inertia: no gyroscopic term, d(omega)/dt = T / I in any frame.
    sphere.omega_rad_s +=
        (half_dt_s / sphere.inertia_kg_m2) * (sphere.contact_torque_N_m + sphere.hydro_torque_N_m);
  }
}

Eigen::Vector3d SphereSystem::submerged_weight_N(const Sphere& sphere) const {
  return (sphere.mass_kg - parameters_.fluid_density_kg_m3 * sphere.volume_m3()) *
         parameters_.gravity_m_s2;
}

void SphereSystem::set_hydrodynamic_load(std::size_t index, const Eigen::Vector3d& force_N,
                                         const Eigen::Vector3d& torque_N_m) {
  spheres_.at(index).hydro_force_N = force_N;
  spheres_[index].hydro_torque_N_m = torque_N_m;
}

void SphereSystem::clear_hydrodynamic_loads() {
  for (Sphere& sphere : spheres_) {
    sphere.hydro_force_N.setZero();
    sphere.hydro_torque_N_m.setZero();
  }
}

void SphereSystem::find_sphere_contacts(double dt_s) {
  pair_records_.clear();
  std::size_t cursor = 0;
  const PipeDomain& domain = parameters_.domain;
  const std::vector<IndexPair>& pairs = neighbours_.pairs(spheres_, domain);
  if (neighbours_.builds() != pair_constants_build_) {
    list_pair_constants<Sphere>(spheres_, pairs, law_, pair_constants_);
    pair_constants_build_ = neighbours_.builds();
  }
  for (const PairConstants& pair : pair_constants_) {
    const int first_index = pair.first_index;
    const int second_index = pair.second_index;
    const Sphere& first = spheres_[first_index];
    const Sphere& second = spheres_[second_index];
    const Eigen::Vector3d d =
        separation(first.position_m, second.position_m, domain.periodic_x, domain.length_m);
    // The list also holds pairs within its skin: those are left without a square root.
    const double contact_m = pair.contact_distance_m;
    if (!(d.squaredNorm() < contact_m * contact_m)) continue;
    const double distance_m = d.norm();
    SphereContactGeometry geometry;
    geometry.overlap_m = contact_m - distance_m;
    if (!(geometry.overlap_m > 0.0) || distance_m == 0.0) continue;
    geometry.normal = d / distance_m;
    geometry.effective_mass_kg = pair.effective_mass_kg;
    geometry.effective_radius_m = pair.effective_radius_m;
    const ContactKey& key = pair.key;
    const SphereContactHistoryEntry* entry = history_.find(key, cursor);
    const SphereContactOutcome outcome = evaluate_sphere_contact(
        law_, pair.normal_damping_N_s_m, body_of(first, predicted_velocity_m_s_[first_index]),
        body_of(second, predicted_velocity_m_s_[second_index]), geometry, springs_of(entry), dt_s,
        entry == nullptr);
    pair_records_.push_back({key, first_index, second_index, geometry, outcome});
  }
}

void SphereSystem::find_wall_contacts(double dt_s) {
  wall_records_.clear();
  std::size_t cursor = 0;
  const PipeDomain& domain = parameters_.domain;
  const int plane_count = static_cast<int>(domain.planes.size());
  const int count = static_cast<int>(spheres_.size());
  for (int i = 0; i < count; ++i) {
    const Sphere& sphere = spheres_[i];
    const Eigen::Vector3d& x = sphere.position_m;
    // The wall is the second body, at rest, its normal pointing from the sphere into it.
    const auto touch = [&](int wall_id, double overlap_m, const Eigen::Vector3d& normal) {
      if (!(overlap_m > 0.0)) return;
      SphereContactGeometry geometry;
      geometry.normal = normal;
      geometry.overlap_m = overlap_m;
      geometry.effective_mass_kg = sphere.mass_kg;
      geometry.effective_radius_m = sphere.radius_m;
      const ContactKey key{sphere.id, wall_id};
      const SphereContactHistoryEntry* entry = history_.find(key, cursor);
      const SphereContactOutcome outcome = evaluate_sphere_contact(
          law_, wall_damping_N_s_m_[i], body_of(sphere, predicted_velocity_m_s_[i]),
          SphereContactBody{}, geometry, springs_of(entry), dt_s, entry == nullptr);
      wall_records_.push_back({key, i, -1, geometry, outcome});
    };
    // In increasing wall id, so that the records stay sorted: planes, ends, the pipe.
    for (int k = plane_count - 1; k >= 0; --k) {
      const PlaneWall& plane = domain.planes[k];
      touch(kFirstPlaneWallId - k, sphere.radius_m - (x - plane.point_m).dot(plane.inward_normal),
            -plane.inward_normal);
    }
    if (!domain.periodic_x) {
      touch(kRightWallId, sphere.radius_m - (domain.length_m - x.x()), Eigen::Vector3d::UnitX());
      touch(kLeftWallId, sphere.radius_m - x.x(), -Eigen::Vector3d::UnitX());
    }
    if (domain.round_wall) {
      // The cylinder r = R: touched where the centre's distance from the axis plus the
      // radius exceeds R, along the outward radial direction.
      const Eigen::Vector2d radial(x.y() - domain.axis_yz_m.x(), x.z() - domain.axis_yz_m.y());
      const double distance_m = radial.norm();
      if (distance_m > 0.0) {
        touch(kPipeWallId, distance_m + sphere.radius_m - domain.radius_m,
              Eigen::Vector3d(0.0, radial.x() / distance_m, radial.y() / distance_m));
      }
    }
  }
}

void SphereSystem::evaluate_contact_forces(double dt_s) {
  find_sphere_contacts(dt_s);
  find_wall_contacts(dt_s);
  // Summed in key order: every body's forces add up in an order set by the ids alone, so
  // the result is the same bits whatever order the contacts were found in (ordering test).
  merge_by_key(pair_records_, wall_records_, contacts_);
  for (Sphere& sphere : spheres_) {
    sphere.contact_force_N.setZero();
    sphere.contact_torque_N_m.setZero();
  }
  next_history_.clear();
  for (const SphereContactRecord& contact : contacts_) {
    const SphereContactOutcome& outcome = contact.outcome;
    Sphere& first = spheres_[contact.first_index];
    first.contact_force_N -= outcome.force_on_second_N;
    first.contact_torque_N_m += outcome.torque_on_first_N_m;
    if (contact.second_index >= 0) {
      Sphere& second = spheres_[contact.second_index];
      second.contact_force_N += outcome.force_on_second_N;
      second.contact_torque_N_m += outcome.torque_on_second_N_m;
    }
    next_history_.push_back({contact.key, outcome.springs.tangential_spring_m,
                             outcome.springs.rolling_spring_torque_N_m});
  }
  history_.exchange(next_history_);
}

}  // namespace pf::dem
