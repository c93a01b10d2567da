// ParticleStatistics: time-averaged particle velocities and the stable
// (steady) mean velocity of the swarm (docs/method.md section 7).
#pragma once

#include <span>
#include <vector>

#include "engine/dem/disk.hpp"
#include "engine/dem/sphere.hpp"

namespace pf::diag {

// The stable velocity rule: the mean of the swarm's mean horizontal velocity
// over the last `window_fraction` of the samples (default 20% of the run);
// it counts as steady when the linear drift across that window is below
// `drift_bound` (default 5%) of the mean.
struct StableVelocity {
  double value_m_s = 0;
  double drift_fraction = 0;  // |slope * window length| / |mean|
  bool steady = false;
};

class ParticleStatistics {
 public:
  void sample(std::span<const dem::Disk> disks, double time_s);
  void sample(std::span<const dem::Sphere> spheres, double time_s);

  // Per particle: mean of v_x over all samples, and its last value.
  std::vector<double> per_particle_mean_vx_m_s() const;
  std::vector<double> final_vx_m_s() const { return last_vx_; }
  // The swarm's mean v_x over all samples.
  double mean_vx_m_s_overall() const;
  StableVelocity stable_velocity(double window_fraction = 0.2, double drift_bound = 0.05) const;
  const std::vector<double>& times_s() const { return times_s_; }
  const std::vector<double>& swarm_vx_m_s() const { return swarm_vx_; }
  // Checkpoint support: the raw accumulators.
  const std::vector<double>& sum_vx_m_s() const { return sum_vx_; }
  void restore(std::vector<double> sum_vx, std::vector<double> last_vx, std::vector<double> times,
               std::vector<double> swarm);
  std::size_t samples() const { return times_s_.size(); }

 private:
  template <class Particle>
  void sample_particles(std::span<const Particle> particles, double time_s);

  std::vector<double> sum_vx_;
  std::vector<double> last_vx_;
  std::vector<double> times_s_;
  std::vector<double> swarm_vx_;  // mean v_x of all particles at each sample
};

}  // namespace pf::diag
