// Static force network of a deposit (see support_network.hpp).
#include "engine/dem/support_network.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace pf::dem {

namespace {

Eigen::Vector2d tangent(const Eigen::Vector2d& n) { return {-n.y(), n.x()}; }
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

std::optional<CradleForces> cradle_forces(const Eigen::Vector2d& first_normal,
                                          const Eigen::Vector2d& second_normal,
                                          const Eigen::Vector2d& support_force,
                                          double moment_over_radius, double friction) {
  const Eigen::Vector2d& n1 = first_normal;
  const Eigen::Vector2d& n2 = second_normal;
  const double det = cross(n1, n2);
  if (det == 0.0) return std::nullopt;
  // With T_1 = T and T_2 = m - T: N_1 n1 + N_2 n2 = S - m t2 - T (t1 - t2), so N = a - T b.
  const auto solve = [&](const Eigen::Vector2d& rhs) {
    return Eigen::Vector2d(cross(rhs, n2) / det, cross(n1, rhs) / det);
  };
  // Frictionless contacts pass no moment; what the loads' round-off leaves of one is dropped.
  const double m = friction > 0.0 ? moment_over_radius : 0.0;
  const Eigen::Vector2d a = solve(support_force - m * tangent(n2));
  const Eigen::Vector2d b = solve(tangent(n1) - tangent(n2));
  // Each Coulomb bound is c + d T >= 0: N_1 >= +-T / mu, N_2 >= +-(m - T) / mu.
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  const auto bound = [&](double c, double d) {
    if (d > 0.0) {
      low = std::max(low, -c / d);
    } else if (d < 0.0) {
      high = std::min(high, -c / d);
    } else if (c < 0.0) {
      high = -std::numeric_limits<double>::infinity();
    }
  };
  if (friction > 0.0) {
    const double inverse_mu = 1.0 / friction;
    bound(a.x(), -b.x() - inverse_mu);
    bound(a.x(), -b.x() + inverse_mu);
    bound(a.y() - m * inverse_mu, -b.y() + inverse_mu);
    bound(a.y() + m * inverse_mu, -b.y() - inverse_mu);
  } else {
    low = high = 0.0;  // frictionless: T_1 = T_2 = 0
    if (a.minCoeff() < 0.0) return std::nullopt;
  }
  if (!(low <= high)) return std::nullopt;
  const double t = std::clamp(0.5 * m, low, high);
  const Eigen::Vector2d normal_forces = a - t * b;
  CradleForces forces;
  forces.first = normal_forces.x() * n1 + t * tangent(n1);
  forces.second = normal_forces.y() * n2 + (m - t) * tangent(n2);
  return forces;
}

SupportNetwork::Cradle SupportNetwork::new_cradle(int first, const Eigen::Vector2d& first_normal,
                                                  int second, const Eigen::Vector2d& second_normal,
                                                  double weight) {
  Cradle cradle;
  cradle.support[0] = first;
  cradle.support[1] = second;
  cradle.normal[0] = first_normal;
  cradle.normal[1] = second_normal;
  cradle.load = {0.0, weight};
  return cradle;
}

void SupportNetwork::add_fixed() {
  cradles_.emplace_back();
  pending_force_.emplace_back(Eigen::Vector2d::Zero());
  pending_moment_.push_back(0.0);
  queued_.push_back(0);
}

bool SupportNetwork::fits(int first, const Eigen::Vector2d& first_normal, int second,
                          const Eigen::Vector2d& second_normal, double weight) {
  Cradle added = new_cradle(first, first_normal, second, second_normal, weight);
  return propagate(added, /*stop_when_unstable=*/true);
}

void SupportNetwork::add_cradled(int first, const Eigen::Vector2d& first_normal, int second,
                                 const Eigen::Vector2d& second_normal, double weight) {
  Cradle added = new_cradle(first, first_normal, second, second_normal, weight);
  if (!cradle_forces(added.normal[0], added.normal[1], added.load, 0.0, friction_)) {
    add_fixed();  // not a cradle after all (degenerate normals): carries its load away
    return;
  }
  propagate(added, /*stop_when_unstable=*/false);
  for (const Change& change : changes_) {
    Cradle& c = cradles_[change.disk];
    c.load = change.load;
    c.moment = change.moment;
    c.forces = change.forces;
  }
  cradles_.push_back(added);
  pending_force_.emplace_back(Eigen::Vector2d::Zero());
  pending_moment_.push_back(0.0);
  queued_.push_back(0);
}

bool SupportNetwork::propagate(Cradle& added, bool stop_when_unstable) {
  changes_.clear();
  const auto own = cradle_forces(added.normal[0], added.normal[1], added.load, 0.0, friction_);
  if (!own) return false;
  added.forces = *own;
  // Supports are always disks added earlier, so taking the highest index first reaches every
  // disk after all the loads on it have arrived: each is handled once.
  std::priority_queue<int> queue;
  // A disk pushed with force g at its contact with a disk above (unit u from it to that disk)
  // takes g and the moment r u x g.
  const auto push = [&](int disk, const Eigen::Vector2d& u, const Eigen::Vector2d& g) {
    if (cradles_[disk].support[0] < 0) return;  // floor, wall or wedge: carried away
    if (!queued_[disk]) {
      queued_[disk] = 1;
      touched_.push_back(disk);
      queue.push(disk);
    }
    pending_force_[disk] += g;
    pending_moment_[disk] += cross(u, g);
  };
  push(added.support[0], added.normal[0], -own->first);
  push(added.support[1], added.normal[1], -own->second);
  bool stable = true;
  while (!queue.empty()) {
    const int disk = queue.top();
    queue.pop();
    const Cradle& c = cradles_[disk];
    const Eigen::Vector2d load = c.load - pending_force_[disk];
    const double moment = c.moment + pending_moment_[disk];
    const auto forces = cradle_forces(c.normal[0], c.normal[1], load, moment, friction_);
    if (!forces) {
      stable = false;
      if (stop_when_unstable) break;
      continue;  // kept as it was: what it cannot hold goes no further down
    }
    push(c.support[0], c.normal[0], -(forces->first - c.forces.first));
    push(c.support[1], c.normal[1], -(forces->second - c.forces.second));
    changes_.push_back({disk, load, moment, *forces});
  }
  for (const int disk : touched_) {
    pending_force_[disk].setZero();
    pending_moment_[disk] = 0.0;
    queued_[disk] = 0;
  }
  touched_.clear();
  return stable;
}

}  // namespace pf::dem
