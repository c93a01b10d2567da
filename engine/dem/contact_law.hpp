// Contact laws of the DEM as small pure functions over a parameter struct (SI units).
//
// Normal: linear spring-dashpot F_n = k_n delta + c_n d(delta)/dt, clamped at zero (no
// attraction). Tangential: incremental spring on the relative tangential displacement at the
// contact point, capped by Coulomb friction. Rolling resistance: optional constant or
// elastic-plastic (EPSD) torque. After LAMMPS GRANULAR (gran_normal_hooke_force, ...).
// The scalar (disk) laws are defined here, inline: the force loop calls them for every
// contact of every substep.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace pf::dem {

// How the normal dashpot is derived from the restitution coefficient e.
enum class DashpotCalibration {
  // zeta solves e = restitution of the *clamped* spring-dashpot (Schwager & Poeschel 2007,
  // PRE 75 051304): with the no-attraction clamp the contact ends when F_n = 0, before
  // delta = 0, so the log-decrement formula over-predicts the rebound (0.397 for e = 0.3,
  // 0.632 for e = 0.6). This is the default: the set e is what a collision gives.
  no_attraction_exact,
  // zeta = -ln e / sqrt(pi^2 + ln^2 e) (docs/method.md section 4, the study's "damping 0.51");
  // exact only if the force may turn attractive. Kept for comparison with the study.
  log_decrement,
};

enum class RollingResistanceModel {
  none,
  // Constant torque mu_r R_eff F_n opposing the relative rolling (Zhou et al. 1999, type A of
  // Ai et al. 2011, Powder Technol. 206:269). Chatters when the rolling speed crosses zero.
  constant_torque,
  // Elastic-plastic spring torque (EPSD, Iwashita & Oda 1998; Ai et al. 2011 type C, the
  // LIGGGHTS epsd2 model): k_r = 2.25 k_n mu_r^2 R_eff^2, capped at mu_r R_eff F_n.
  elastic_plastic,
};

struct ContactParameters {
  double normal_stiffness_N_m = 2.0e7;      // k_n (docs/method.md section 1)
  double tangential_stiffness_N_m = 2.0e7;  // k_t
  double friction = 0.8;                    // Coulomb mu
  double restitution = 0.6;                 // e in (0, 1]; 1 means no dashpot
  DashpotCalibration dashpot = DashpotCalibration::no_attraction_exact;
  RollingResistanceModel rolling_model = RollingResistanceModel::none;
  double rolling_friction = 0.0;  // mu_r (dimensionless), used by the rolling models

  // Every problem, one clear message each; empty when the parameters are usable.
  std::vector<std::string> validate() const;
};

// zeta = -ln e / sqrt(pi^2 + ln^2 e): damping ratio whose free oscillation decays by e over
// one half-period.
double log_decrement_damping_ratio(double restitution);

// Restitution of a clamped (no-attraction) linear spring-dashpot with damping ratio zeta in
// [0, 1): e = exp(-(beta/omega) (pi - atan2(2 beta omega, omega^2 - beta^2))), beta = zeta w0,
// omega = w0 sqrt(1 - zeta^2) (Schwager & Poeschel 2007, eqs. for the linear dashpot).
double clamped_restitution(double damping_ratio);

// Smallest restitution the clamped dashpot reaches while underdamped: the zeta -> 1 limit,
// e = exp(-2).
double min_clamped_restitution();

// Inverse of clamped_restitution by bisection; restitution in [min_clamped_restitution(), 1].
double no_attraction_damping_ratio(double restitution);

// The damping ratio that the parameters ask for (their calibration applied to their e).
double damping_ratio(const ContactParameters& parameters);

// c_n = 2 zeta sqrt(m_eff k_n), N s/m.
inline double normal_damping_N_s_m(double damping_ratio, double effective_mass_kg,
                                   double normal_stiffness_N_m) {
  return 2.0 * damping_ratio * std::sqrt(effective_mass_kg * normal_stiffness_N_m);
}

// F_n = k_n delta + c_n delta_dot clamped at zero (N, positive = repulsive).
// delta: overlap (m, > 0 in contact); delta_dot: its rate (m/s, > 0 approaching).
inline double normal_force_N(double normal_stiffness_N_m, double normal_damping_N_s_m,
                             double overlap_m, double overlap_rate_m_s) {
  return std::max(0.0, normal_stiffness_N_m * overlap_m + normal_damping_N_s_m * overlap_rate_m_s);
}

struct TangentialSpring {
  double force_N = 0.0;   // along the contact tangent, on the body whose displacement is xi
  double spring_m = 0.0;  // stored displacement after the Coulomb cap
  bool sliding = false;
};

// F_t = -k_t xi, capped at |F_t| <= mu F_n. When capped the stored spring is rescaled so that
// |k_t xi| = mu F_n (sliding), the usual history-spring treatment (Cundall & Strack 1979).
inline TangentialSpring tangential_spring_force(double tangential_stiffness_N_m, double friction,
                                                double spring_m, double normal_force_N) {
  TangentialSpring result;
  const double trial_N = -tangential_stiffness_N_m * spring_m;
  const double limit_N = friction * std::abs(normal_force_N);
  if (std::abs(trial_N) <= limit_N) {
    result.force_N = trial_N;
    result.spring_m = spring_m;
    return result;
  }
  result.sliding = true;
  result.force_N = std::copysign(limit_N, trial_N);
  result.spring_m = -result.force_N / tangential_stiffness_N_m;
  return result;
}

struct RollingTorque {
  double torque_N_m = 0.0;         // on the first body (the second gets the opposite)
  double spring_torque_N_m = 0.0;  // elastic-plastic spring state after the cap
};

// EPSD rolling stiffness k_r = 2.25 k_n mu_r^2 R_eff^2 (N m / rad).
inline double rolling_stiffness_N_m_rad(const ContactParameters& parameters,
                                        double effective_radius_m) {
  const double lever_m = parameters.rolling_friction * effective_radius_m;
  return 2.25 * parameters.normal_stiffness_N_m * lever_m * lever_m;
}

// Rolling-resistance torque for a relative rolling rate omega_rel = omega_first - omega_second
// (rad/s) over a step dt (s); previous_spring_torque_N_m is the stored EPSD state.
inline RollingTorque rolling_resistance_torque(const ContactParameters& parameters,
                                               double effective_radius_m, double normal_force_N,
                                               double relative_omega_rad_s,
                                               double previous_spring_torque_N_m, double dt_s) {
  RollingTorque result;
  const double limit_N_m = parameters.rolling_friction * effective_radius_m * normal_force_N;
  switch (parameters.rolling_model) {
    case RollingResistanceModel::none:
      return result;
    case RollingResistanceModel::constant_torque:
      if (relative_omega_rad_s != 0.0) {
        result.torque_N_m = -std::copysign(limit_N_m, relative_omega_rad_s);
      }
      return result;
    case RollingResistanceModel::elastic_plastic: {
      const double k_r = rolling_stiffness_N_m_rad(parameters, effective_radius_m);
      const double trial_N_m = previous_spring_torque_N_m - k_r * relative_omega_rad_s * dt_s;
      result.spring_torque_N_m = std::clamp(trial_N_m, -limit_N_m, limit_N_m);
      result.torque_N_m = result.spring_torque_N_m;
      return result;
    }
  }
  return result;
}

// The same laws for spheres, whose springs are vectors in the contact's tangent plane: the
// Coulomb cap |F_t| <= mu F_n and the EPSD cap |M_r| <= mu_r R_eff F_n act on the lengths,
// leaving the directions (Luding 2008, Granular Matter 10:235, eqs. 14-18).
struct TangentialSpringVector {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();  // on the body whose displacement is xi
  Eigen::Vector3d spring_m = Eigen::Vector3d::Zero();
  bool sliding = false;
};
TangentialSpringVector tangential_spring_force(double tangential_stiffness_N_m, double friction,
                                               const Eigen::Vector3d& spring_m,
                                               double normal_force_N);

struct RollingTorqueVector {
  Eigen::Vector3d torque_N_m = Eigen::Vector3d::Zero();  // on the first body
  Eigen::Vector3d spring_torque_N_m = Eigen::Vector3d::Zero();
};
// relative_omega: the rolling part (normal component removed) of omega_first - omega_second;
// previous_spring_torque_N_m already turned into the current tangent plane.
RollingTorqueVector rolling_resistance_torque(const ContactParameters& parameters,
                                              double effective_radius_m, double normal_force_N,
                                              const Eigen::Vector3d& relative_omega_rad_s,
                                              const Eigen::Vector3d& previous_spring_torque_N_m,
                                              double dt_s);

}  // namespace pf::dem
