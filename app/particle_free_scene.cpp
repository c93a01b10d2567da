// The configuration without particles (see particle_free_scene.hpp).
#include "app/particle_free_scene.hpp"


namespace pf::app {

sim::SimulationConfig without_particles(sim::SimulationConfig config) {
  sim::ParticlesConfig& p = config.particles;
  // A feed always has beads: the bed row of none stands for it.
  if (p.layout == sim::ParticleLayout::kFeed) p.layout = sim::ParticleLayout::kBedRow;
  p.count = 0;
  p.disks.clear();
  p.bed.bed_height_m.reset();
  p.bed.solid_fraction.reset();
  return config;
}

}  // namespace pf::app
