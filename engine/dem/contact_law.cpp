// Contact laws: dashpot calibration, normal, tangential and rolling-resistance forces.
#include "engine/dem/contact_law.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pf::dem {

std::vector<std::string> ContactParameters::validate() const {
  std::vector<std::string> problems;
  if (!(normal_stiffness_N_m > 0.0) || !std::isfinite(normal_stiffness_N_m)) {
    problems.push_back("contact.normal_stiffness_N_m must be positive and finite (got " +
                       std::to_string(normal_stiffness_N_m) + "); the study uses 2.0e7 N/m");
  }
  if (!(tangential_stiffness_N_m > 0.0) || !std::isfinite(tangential_stiffness_N_m)) {
    problems.push_back("contact.tangential_stiffness_N_m must be positive and finite (got " +
                       std::to_string(tangential_stiffness_N_m) + "); the study uses 2.0e7 N/m");
  }
  if (!(friction >= 0.0) || !std::isfinite(friction)) {
    problems.push_back("contact.friction must be >= 0 (got " + std::to_string(friction) +
                       "); use 0 for frictionless contacts, the study uses 0.8");
  }
  if (!(restitution > 0.0 && restitution <= 1.0)) {
    problems.push_back("contact.restitution must lie in (0, 1] (got " +
                       std::to_string(restitution) + "); 1 means no dashpot, the study uses 0.6");
  } else if (dashpot == DashpotCalibration::no_attraction_exact &&
             restitution < min_clamped_restitution()) {
    problems.push_back("contact.restitution " + std::to_string(restitution) + " is below " +
                       std::to_string(min_clamped_restitution()) +
                       ", the least an underdamped no-attraction dashpot reaches; raise it");
  }
  if (!(rolling_friction >= 0.0) || !std::isfinite(rolling_friction)) {
    problems.push_back("contact.rolling_friction must be >= 0 (got " +
                       std::to_string(rolling_friction) + ")");
  }
  if (rolling_model != RollingResistanceModel::none && rolling_friction == 0.0) {
    problems.push_back(
        "contact.rolling_model is set but contact.rolling_friction is 0: give a coefficient "
        "(e.g. 0.01-0.1) or set the model to none");
  }
  return problems;
}

double log_decrement_damping_ratio(double restitution) {
  const double log_e = std::log(restitution);
  return -log_e / std::sqrt(std::numbers::pi * std::numbers::pi + log_e * log_e);
}

double clamped_restitution(double damping_ratio) {
  if (damping_ratio <= 0.0) return 1.0;
  // In units of the undamped frequency w0 = 1.
  const double beta = damping_ratio;
  const double omega = std::sqrt(1.0 - damping_ratio * damping_ratio);
  const double end_phase =
      std::numbers::pi - std::atan2(2.0 * beta * omega, omega * omega - beta * beta);
  return std::exp(-beta / omega * end_phase);
}

double min_clamped_restitution() { return std::exp(-2.0); }

double no_attraction_damping_ratio(double restitution) {
  if (restitution >= 1.0) return 0.0;
  // clamped_restitution falls monotonically from 1 (zeta = 0) to exp(-2) (zeta -> 1).
  double low = 0.0;
  double high = 1.0 - 1e-12;
  for (int iteration = 0; iteration < 200 && high - low > 1e-15; ++iteration) {
    const double mid = 0.5 * (low + high);
    (clamped_restitution(mid) > restitution ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

double damping_ratio(const ContactParameters& parameters) {
  if (parameters.restitution >= 1.0) return 0.0;
  switch (parameters.dashpot) {
    case DashpotCalibration::log_decrement:
      return log_decrement_damping_ratio(parameters.restitution);
    case DashpotCalibration::no_attraction_exact:
      break;
  }
  return no_attraction_damping_ratio(parameters.restitution);
}

namespace {

// v scaled down to length `limit` when longer; the flag says whether it was.
bool cap_length(Eigen::Vector3d& v, double limit) {
  const double length = v.norm();
  if (length <= limit) return false;
  v *= limit / length;
  return true;
}

}  // namespace

TangentialSpringVector tangential_spring_force(double tangential_stiffness_N_m, double friction,
                                               const Eigen::Vector3d& spring_m,
                                               double normal_force_N) {
  TangentialSpringVector result;
  result.force_N = -tangential_stiffness_N_m * spring_m;
  result.sliding = cap_length(result.force_N, friction * std::abs(normal_force_N));
  result.spring_m =
      result.sliding ? Eigen::Vector3d(-result.force_N / tangential_stiffness_N_m) : spring_m;
  return result;
}

RollingTorqueVector rolling_resistance_torque(const ContactParameters& parameters,
                                              double effective_radius_m, double normal_force_N,
                                              const Eigen::Vector3d& relative_omega_rad_s,
                                              const Eigen::Vector3d& previous_spring_torque_N_m,
                                              double dt_s) {
  RollingTorqueVector result;
  const double limit_N_m = parameters.rolling_friction * effective_radius_m * normal_force_N;
  switch (parameters.rolling_model) {
    case RollingResistanceModel::none:
      return result;
    case RollingResistanceModel::constant_torque: {
      const double rate = relative_omega_rad_s.norm();
      if (rate > 0.0) result.torque_N_m = -(limit_N_m / rate) * relative_omega_rad_s;
      return result;
    }
    case RollingResistanceModel::elastic_plastic: {
      const double k_r = rolling_stiffness_N_m_rad(parameters, effective_radius_m);
      result.spring_torque_N_m = previous_spring_torque_N_m - k_r * dt_s * relative_omega_rad_s;
      cap_length(result.spring_torque_N_m, limit_N_m);
      result.torque_N_m = result.spring_torque_N_m;
      return result;
    }
  }
  return result;
}

}  // namespace pf::dem
