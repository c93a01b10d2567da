// Contact kinematics of two spheres (or a sphere and a wall) and the contact laws applied.
#include "engine/dem/sphere_contact.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace pf::dem {

Eigen::Vector3d rotate_into_tangent_plane(const Eigen::Vector3d& spring,
                                          const Eigen::Vector3d& normal) {
  const double length2 = spring.squaredNorm();
  if (length2 == 0.0) return spring;
  Eigen::Vector3d in_plane = spring - spring.dot(normal) * normal;
  const double in_plane2 = in_plane.squaredNorm();
  if (in_plane2 == 0.0) return in_plane;
  in_plane *= std::sqrt(length2 / in_plane2);
  return in_plane;
}

namespace {

Eigen::Vector3d tangential_part(const Eigen::Vector3d& v, const Eigen::Vector3d& n) {
  return v - v.dot(n) * n;
}

}  // namespace

SphereContactOutcome evaluate_sphere_contact(const ContactCoefficients& law,
                                             const SphereContactBody& first,
                                             const SphereContactBody& second,
                                             const SphereContactGeometry& geometry,
                                             const SphereContactSprings& previous, double dt_s,
                                             bool new_contact) {
  return evaluate_sphere_contact(law, contact_damping_N_s_m(law, geometry.effective_mass_kg), first,
                                 second, geometry, previous, dt_s, new_contact);
}

SphereContactOutcome evaluate_sphere_contact(
    const ContactCoefficients& law, double normal_damping_N_s_m, const SphereContactBody& first,
    const SphereContactBody& second, const SphereContactGeometry& geometry,
    const SphereContactSprings& previous, double dt_s, bool new_contact) {
  const ContactParameters& p = law.parameters;
  const Eigen::Vector3d& n = geometry.normal;

  const Eigen::Vector3d relative_velocity =
      second.velocity_m_s - first.velocity_m_s -
      (first.radius_m * first.omega_rad_s + second.radius_m * second.omega_rad_s).cross(n);
  const double overlap_rate_m_s =
      -(second.dashpot_velocity_m_s - first.dashpot_velocity_m_s).dot(n);

  SphereContactOutcome outcome;
  outcome.normal_force_N = contact_normal_force_N(law, normal_damping_N_s_m, geometry.overlap_m,
                                                  overlap_rate_m_s, dt_s, new_contact);

  const Eigen::Vector3d spring_m = rotate_into_tangent_plane(previous.tangential_spring_m, n) +
                                   dt_s * tangential_part(relative_velocity, n);
  const TangentialSpringVector tangential = tangential_spring_force(
      p.tangential_stiffness_N_m, p.friction, spring_m, outcome.normal_force_N);
  outcome.tangential_force_N = tangential.force_N;
  outcome.springs.tangential_spring_m = tangential.spring_m;
  outcome.sliding = tangential.sliding;

  const RollingTorqueVector rolling = rolling_resistance_torque(
      p, geometry.effective_radius_m, outcome.normal_force_N,
      tangential_part(first.omega_rad_s - second.omega_rad_s, n),
      rotate_into_tangent_plane(previous.rolling_spring_torque_N_m, n), dt_s);
  outcome.springs.rolling_spring_torque_N_m = rolling.spring_torque_N_m;

  outcome.force_on_second_N = outcome.normal_force_N * n + tangential.force_N;
  const Eigen::Vector3d n_cross_t = n.cross(tangential.force_N);
  outcome.torque_on_first_N_m = -first.radius_m * n_cross_t + rolling.torque_N_m;
  outcome.torque_on_second_N_m = -second.radius_m * n_cross_t - rolling.torque_N_m;
  return outcome;
}

}  // namespace pf::dem
