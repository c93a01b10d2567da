// Contact kinematics and the application of the contact laws to one contact.
#include "engine/dem/contact_force.hpp"

#include <algorithm>

namespace pf::dem {

ContactCoefficients make_contact_coefficients(const ContactParameters& parameters) {
  return ContactCoefficients{parameters, damping_ratio(parameters)};
}

namespace {

// Weight of the dashpot in the first force sample of a new contact. The contact began a time
// tau = delta / delta_dot before this sample; leapfrog applies the sample as one impulse
// F dt at t_{n+1}, while a dashpot switched on at t_{n+1} - tau moves the disk by
// (c v / m)(tau dt + dt^2 / 2) over the next step: matching the two gives w = tau/dt + 1/2,
// in (1/2, 3/2]. Without it the restitution error depends on the onset phase and is first
// order in dt (up to 6.6% for e = 0.3 at the default step; restitution_test).
double dashpot_onset_weight(double overlap_m, double overlap_rate_m_s, double dt_s,
                            bool new_contact) {
  if (!new_contact || !(overlap_rate_m_s > 0.0) || !(dt_s > 0.0)) return 1.0;
  return std::min(1.5, overlap_m / overlap_rate_m_s / dt_s + 0.5);
}

}  // namespace

double contact_damping_N_s_m(const ContactCoefficients& law, double effective_mass_kg) {
  return normal_damping_N_s_m(law.damping_ratio, effective_mass_kg,
                              law.parameters.normal_stiffness_N_m);
}

double contact_normal_force_N(const ContactCoefficients& law, double normal_damping_N_s_m,
                              double overlap_m, double overlap_rate_m_s, double dt_s,
                              bool new_contact) {
  return normal_force_N(
      law.parameters.normal_stiffness_N_m,
      normal_damping_N_s_m * dashpot_onset_weight(overlap_m, overlap_rate_m_s, dt_s, new_contact),
      overlap_m, overlap_rate_m_s);
}

ContactOutcome evaluate_contact(const ContactCoefficients& law, const ContactBody& first,
                                const ContactBody& second, const ContactGeometry& geometry,
                                const ContactSprings& previous, double dt_s, bool new_contact) {
  return evaluate_contact(law, contact_damping_N_s_m(law, geometry.effective_mass_kg), first,
                          second, geometry, previous, dt_s, new_contact);
}

ContactOutcome evaluate_contact(const ContactCoefficients& law, double normal_damping_N_s_m,
                                const ContactBody& first, const ContactBody& second,
                                const ContactGeometry& geometry, const ContactSprings& previous,
                                double dt_s, bool new_contact) {
  const ContactParameters& p = law.parameters;
  const Eigen::Vector2d& n = geometry.normal;
  const Eigen::Vector2d t(-n.y(), n.x());

  const Eigen::Vector2d relative_velocity =
      second.velocity_m_s - first.velocity_m_s -
      (first.omega_rad_s * first.radius_m + second.omega_rad_s * second.radius_m) * t;
  const double overlap_rate_m_s =
      -(second.dashpot_velocity_m_s - first.dashpot_velocity_m_s).dot(n);
  const double tangential_velocity_m_s = relative_velocity.dot(t);

  ContactOutcome outcome;
  outcome.normal_force_N = contact_normal_force_N(law, normal_damping_N_s_m, geometry.overlap_m,
                                                  overlap_rate_m_s, dt_s, new_contact);

  const TangentialSpring tangential = tangential_spring_force(
      p.tangential_stiffness_N_m, p.friction,
      previous.tangential_spring_m + tangential_velocity_m_s * dt_s, outcome.normal_force_N);
  outcome.tangential_force_N = tangential.force_N;
  outcome.springs.tangential_spring_m = tangential.spring_m;
  outcome.sliding = tangential.sliding;

  const RollingTorque rolling = rolling_resistance_torque(
      p, geometry.effective_radius_m, outcome.normal_force_N,
      first.omega_rad_s - second.omega_rad_s, previous.rolling_spring_torque_N_m, dt_s);
  outcome.springs.rolling_spring_torque_N_m = rolling.spring_torque_N_m;

  outcome.force_on_second_N = outcome.normal_force_N * n + tangential.force_N * t;
  outcome.torque_on_first_N_m = -first.radius_m * tangential.force_N + rolling.torque_N_m;
  outcome.torque_on_second_N_m = -second.radius_m * tangential.force_N - rolling.torque_N_m;
  return outcome;
}

}  // namespace pf::dem
