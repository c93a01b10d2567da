// Particle velocity statistics (see particle_statistics.hpp).
#include "engine/diag/particle_statistics.hpp"

#include <cmath>

namespace pf::diag {

void ParticleStatistics::sample(std::span<const dem::Disk> disks, double time_s) {
  sample_particles(disks, time_s);
}

void ParticleStatistics::sample(std::span<const dem::Sphere> spheres, double time_s) {
  sample_particles(spheres, time_s);
}

template <class Particle>
void ParticleStatistics::sample_particles(std::span<const Particle> particles, double time_s) {
  if (sum_vx_.size() != particles.size()) {
    sum_vx_.assign(particles.size(), 0.0);
    last_vx_.assign(particles.size(), 0.0);
  }
  double swarm = 0;
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const double vx = particles[k].velocity_m_s.x();
    sum_vx_[k] += vx;
    last_vx_[k] = vx;
    swarm += vx;
  }
  times_s_.push_back(time_s);
  swarm_vx_.push_back(particles.empty() ? 0.0 : swarm / static_cast<double>(particles.size()));
}

std::vector<double> ParticleStatistics::per_particle_mean_vx_m_s() const {
  std::vector<double> mean(sum_vx_.size(), 0.0);
  if (times_s_.empty()) return mean;
  for (std::size_t k = 0; k < mean.size(); ++k) mean[k] = sum_vx_[k] / static_cast<double>(times_s_.size());
  return mean;
}

double ParticleStatistics::mean_vx_m_s_overall() const {
  if (swarm_vx_.empty()) return 0.0;
  double s = 0;
  for (double v : swarm_vx_) s += v;
  return s / static_cast<double>(swarm_vx_.size());
}

StableVelocity ParticleStatistics::stable_velocity(double window_fraction, double drift_bound) const {
  StableVelocity result;
  const std::size_t n = swarm_vx_.size();
  if (n < 2) return result;
  const std::size_t count = std::max<std::size_t>(2, static_cast<std::size_t>(window_fraction * n));
  const std::size_t begin = n - std::min(count, n);
  double mt = 0, mv = 0;
  for (std::size_t k = begin; k < n; ++k) {
    mt += times_s_[k];
    mv += swarm_vx_[k];
  }
  const double m = static_cast<double>(n - begin);
  mt /= m;
  mv /= m;
  double stt = 0, stv = 0;
  for (std::size_t k = begin; k < n; ++k) {
    stt += (times_s_[k] - mt) * (times_s_[k] - mt);
    stv += (times_s_[k] - mt) * (swarm_vx_[k] - mv);
  }
  const double slope = stt > 0 ? stv / stt : 0.0;
  result.value_m_s = mv;
  result.drift_fraction =
      std::abs(mv) > 0 ? std::abs(slope * (times_s_[n - 1] - times_s_[begin])) / std::abs(mv) : 0.0;
  result.steady = result.drift_fraction < drift_bound;
  return result;
}

void ParticleStatistics::restore(std::vector<double> sum_vx, std::vector<double> last_vx,
                                 std::vector<double> times, std::vector<double> swarm) {
  sum_vx_ = std::move(sum_vx);
  last_vx_ = std::move(last_vx);
  times_s_ = std::move(times);
  swarm_vx_ = std::move(swarm);
}

}  // namespace pf::diag
