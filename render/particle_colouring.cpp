// Particle colours (see particle_colouring.hpp).
#include "render/particle_colouring.hpp"

#include <algorithm>
#include <cmath>

namespace pf::render {

Rgb saltation_state_colour(const ParticleGlyph& particle) {
  if (particle.saltating_now) return {1.0, 0.0, 1.0};
  if (particle.saltation_order > 0) return {1.0, 1.0, 1.0};
  return {0.0, 0.0, 0.0};
}

ParticleColours::ParticleColours(ParticleColouring colouring, std::string colour_map)
    : colouring_(colouring), colour_map_(std::move(colour_map)) {
  sample_colour_map(colour_map_, 0);  // throws on an unknown name
}

void ParticleColours::prepare(const FrameData& frame, double velocity_max_m_s) {
  if (colouring_ == ParticleColouring::kSize && !frame.particles.empty()) {
    lo_ = INFINITY;
    hi_ = -INFINITY;
    for (const ParticleGlyph& p : frame.particles) {
      lo_ = std::min(lo_, 2 * p.radius_m);
      hi_ = std::max(hi_, 2 * p.radius_m);
    }
  } else if (colouring_ == ParticleColouring::kVelocity) {
    lo_ = 0;
    hi_ = velocity_max_m_s > 0 ? velocity_max_m_s : 1.0;
  }
}

Rgb ParticleColours::colour(const ParticleGlyph& particle) const {
  const auto scaled = [this](double value) {
    // One size: the middle of the map, not its end.
    return hi_ > lo_ ? (value - lo_) / (hi_ - lo_) : 0.5;
  };
  switch (colouring_) {
    case ParticleColouring::kSaltationOrder:
      return saltation_colour(particle.saltation_order);
    case ParticleColouring::kSaltationState:
      return saltation_state_colour(particle);
    case ParticleColouring::kSize:
      return sample_colour_map(colour_map_, scaled(2 * particle.radius_m));
    case ParticleColouring::kVelocity:
      return sample_colour_map(colour_map_, scaled(particle.vx_m_s));
  }
  return saltation_colour(particle.saltation_order);
}

std::optional<ParticleColourKey> ParticleColours::key() const {
  if (colouring_ == ParticleColouring::kSize) return ParticleColourKey{"bead d (mm)", 1e3 * lo_, 1e3 * hi_};
  if (colouring_ == ParticleColouring::kVelocity) return ParticleColourKey{"bead vx (m/s)", lo_, hi_};
  return std::nullopt;
}

}  // namespace pf::render
