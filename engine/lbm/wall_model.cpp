// Mixing-length eddy viscosity with a Spalding wall function (see wall_model.hpp).
#include "engine/lbm/wall_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pf::lbm {

double nikuradse_mixing_length(double wall_distance, double radius) {
  const double s = 1.0 - std::min(wall_distance / radius, 1.0);
  const double s2 = s * s;
  return radius * (0.14 - 0.08 * s2 - 0.06 * s2 * s2);
}

double van_driest_damping(double y_plus, const WallModelParameters& p) {
  // Beyond y+/A+ = 38, exp(-y+/A+) < 2^-54 and 1 - exp rounds to 1 exactly (doubles below 1
  // are 2^-53 apart): the same value without the exponential, which most rows of the model's
  // per-step update would otherwise evaluate.
  const double x = y_plus / p.van_driest_a_plus;
  if (x > 38.0) return 1.0;
  return 1.0 - std::exp(-x);
}

double spalding_y_plus(double u_plus, const WallModelParameters& p) {
  const double k = p.karman * u_plus;
  return u_plus + std::exp(-p.karman * p.log_law_intercept) *
                      (std::exp(k) - 1.0 - k - 0.5 * k * k - k * k * k / 6.0);
}

double friction_velocity(double u, double y, double nu, const WallModelParameters& p) {
  if (!(u > 0.0)) return 0.0;
  // With y+ = y u_tau / nu and u+ = u / u_tau, u+ y+(u+) = u y / nu is
  // increasing in u+, and y+ >= u+ bounds the root by sqrt(u y / nu):
  // bisection converges for any input, to round-off in under 64 halvings.
  const double reynolds = u * y / nu;
  double lo = 0.0, hi = std::sqrt(reynolds);
  for (int k = 0; k < 64; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (mid * spalding_y_plus(mid, p) < reynolds) lo = mid; else hi = mid;
  }
  return u / (0.5 * (lo + hi));
}

namespace {
// The table spans ln(u y / nu) from -12 (deep in the viscous sublayer,
// u+ = sqrt(u y / nu) to 1e-7) to 24 (y+ ~ 1e9, beyond any lattice here).
constexpr double kLogReynoldsMin = -12.0;
constexpr double kLogReynoldsMax = 24.0;
constexpr int kTablePoints = 16384;
constexpr double kTableStep = (kLogReynoldsMax - kLogReynoldsMin) / (kTablePoints - 1);
}  // namespace

SpaldingInverse::SpaldingInverse(const WallModelParameters& p) : table_(kTablePoints), parameters_(p) {
  for (int k = 0; k < kTablePoints; ++k) {
    const double reynolds = std::exp(kLogReynoldsMin + k * kTableStep);
    table_[k] = reynolds / friction_velocity(reynolds, 1.0, 1.0, p);
  }
}

double SpaldingInverse::u_plus(double reynolds_y) const {
  if (!(reynolds_y > 0.0)) return 0.0;
  const double position = (std::log(reynolds_y) - kLogReynoldsMin) / kTableStep;
  if (position <= 0.0) return std::sqrt(reynolds_y);  // viscous sublayer: u+ = y+
  if (position >= kTablePoints - 1) return reynolds_y / friction_velocity(reynolds_y, 1.0, 1.0, parameters_);
  const int k = static_cast<int>(position);
  const double w = position - k;
  return (1.0 - w) * table_[k] + w * table_[k + 1];
}

MixingLengthWallModel::MixingLengthWallModel(int ny, double nu,
                                             const WallModelParameters& parameters)
    : ny_(ny),
      nu_(nu),
      parameters_(parameters),
      spalding_(parameters),
      row_tau0_(ny, 3.0 * nu + 0.5) {
  if (ny < 2) throw std::invalid_argument("MixingLengthWallModel: need at least two rows");
  if (!(nu > 0)) throw std::invalid_argument("MixingLengthWallModel: viscosity must be positive");
}

double MixingLengthWallModel::outer_mixing_length(int j) const {
  return nikuradse_mixing_length(std::min(j + 0.5, ny_ - j - 0.5), 0.5 * ny_);
}

double MixingLengthWallModel::damped_mixing_length(int j) const {
  const bool bottom_half = j + 0.5 <= 0.5 * ny_;
  const double wall_distance = bottom_half ? j + 0.5 : ny_ - j - 0.5;
  const double u_tau = bottom_half ? u_tau_bottom_ : u_tau_top_;
  const double y_plus = wall_distance * u_tau / nu_;
  return outer_mixing_length(j) * van_driest_damping(y_plus, parameters_);
}

double MixingLengthWallModel::wall_friction_velocity(double u) const {
  // The first cell's centre lies half a cell from the wall.
  const double speed = std::abs(u);
  const double u_plus = spalding_.u_plus(speed * 0.5 / nu_);
  return u_plus > 0.0 ? speed / u_plus : 0.0;
}

void MixingLengthWallModel::update(std::span<const double> u) {
  if (static_cast<int>(u.size()) != ny_)
    throw std::invalid_argument("MixingLengthWallModel::update: one velocity per row expected");
  u_tau_bottom_ = wall_friction_velocity(u.front());
  u_tau_top_ = wall_friction_velocity(u.back());
  // Central differences inside; one-sided next to the (slip) walls, where the
  // row's neighbour beyond the wall is its own mirror image.
  for (int j = 0; j < ny_; ++j) {
    const int below = std::max(j - 1, 0), above = std::min(j + 1, ny_ - 1);
    const double shear = std::abs(u[above] - u[below]) / (above - below);
    const double l = damped_mixing_length(j);
    row_tau0_[j] = 3.0 * (nu_ + l * l * shear) + 0.5;
  }
}

void MixingLengthWallModel::wall_accelerations(std::span<const double> u_bottom,
                                               std::span<const double> u_top,
                                               std::vector<double>& a_bottom,
                                               std::vector<double>& a_top) const {
  const auto stress = [this](std::span<const double> u, std::vector<double>& a) {
    a.resize(u.size());
    for (std::size_t x = 0; x < u.size(); ++x) {
      const double u_tau = wall_friction_velocity(u[x]);
      a[x] = u[x] > 0.0 ? -u_tau * u_tau : u_tau * u_tau;
    }
  };
  stress(u_bottom, a_bottom);
  stress(u_top, a_top);
}

void MixingLengthWallModel::restore(std::span<const double> row_tau0) {
  if (static_cast<int>(row_tau0.size()) != ny_)
    throw std::invalid_argument("MixingLengthWallModel::restore: one relaxation time per row expected");
  for (double t : row_tau0) {
    if (!(t > 0.5)) throw std::invalid_argument("MixingLengthWallModel::restore: tau must exceed 1/2");
  }
  row_tau0_.assign(row_tau0.begin(), row_tau0.end());
}

}  // namespace pf::lbm
