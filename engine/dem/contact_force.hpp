// One contact evaluated: geometry and relative motion at the contact point into forces, torques
// and the updated springs (the same code for disk-disk and disk-wall contacts).
#pragma once

#include <Eigen/Core>

#include "engine/dem/contact_law.hpp"

namespace pf::dem {

// Law constants computed once from ContactParameters (the dashpot calibration is a root find).
struct ContactCoefficients {
  ContactParameters parameters;
  double damping_ratio = 0.0;  // zeta
};
ContactCoefficients make_contact_coefficients(const ContactParameters& parameters);

// c_n = 2 zeta sqrt(m_eff k_n) of a contact from the calibrated zeta: fixed for a pair, so the
// force loop computes it once per neighbour-list build (PairConstants).
double contact_damping_N_s_m(const ContactCoefficients& law, double effective_mass_kg);

// The spring-dashpot normal force of one contact (disk or sphere) with that c_n; a new
// contact's dashpot weighted for the part of the substep it was in contact (contact_force.cpp).
double contact_normal_force_N(const ContactCoefficients& law, double normal_damping_N_s_m,
                              double overlap_m, double overlap_rate_m_s, double dt_s,
                              bool new_contact);

// The rigid-body motion of one side of a contact. A wall is {0, 0, 0}.
struct ContactBody {
  Eigen::Vector2d velocity_m_s = Eigen::Vector2d::Zero();
  double omega_rad_s = 0.0;
  double radius_m = 0.0;  // centre to contact point
  // Velocity at the force's time level, for the dashpot only: velocity Verlet evaluates forces
  // at x_{n+1} while velocity_m_s is v_{n+1/2} (DemSystem::step predicts v_{n+1}).
  Eigen::Vector2d dashpot_velocity_m_s = Eigen::Vector2d::Zero();
};

struct ContactGeometry {
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();  // unit, from the first body to the second
  double overlap_m = 0.0;                             // delta > 0
  double effective_mass_kg = 0.0;                     // m1 m2 / (m1 + m2); m of the disk for a wall
  double effective_radius_m = 0.0;                    // r1 r2 / (r1 + r2); r of the disk for a wall
};

struct ContactSprings {
  double tangential_spring_m = 0.0;
  double rolling_spring_torque_N_m = 0.0;
};

struct ContactOutcome {
  Eigen::Vector2d force_on_second_N = Eigen::Vector2d::Zero();  // the first gets the opposite
  double torque_on_first_N_m = 0.0;
  double torque_on_second_N_m = 0.0;
  double normal_force_N = 0.0;
  double tangential_force_N = 0.0;  // along t = (-n_y, n_x), on the second body
  ContactSprings springs;
  bool sliding = false;
};

// Tangent t = n rotated by +90 degrees. The second body's contact point moves relative to the
// first's at v_rel = v2 - v1 - (omega1 r1 + omega2 r2) t; the tangential spring grows by
// (v_rel . t) dt (incremental spring including rotation) and the overlap rate is -v_rel . n.
// Torques: r x F about each centre, both equal to -r F_t for the tangential force.
// new_contact (no stored springs): weights the dashpot for the part of the step in contact.
ContactOutcome evaluate_contact(const ContactCoefficients& law, const ContactBody& first,
                                const ContactBody& second, const ContactGeometry& geometry,
                                const ContactSprings& previous, double dt_s,
                                bool new_contact = false);
// The same with c_n given (contact_damping_N_s_m of geometry.effective_mass_kg).
ContactOutcome evaluate_contact(const ContactCoefficients& law, double normal_damping_N_s_m,
                                const ContactBody& first, const ContactBody& second,
                                const ContactGeometry& geometry, const ContactSprings& previous,
                                double dt_s, bool new_contact);

}  // namespace pf::dem
