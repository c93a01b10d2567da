// ParticleColouring: what a particle's colour says (the scene's output.particle_colour).
#pragma once

#include <optional>
#include <string>

#include "render/colour_map.hpp"
#include "render/frame_data.hpp"
#include "render/render_options.hpp"

namespace pf::render {

// Saltation-state colours, which no colour map's bands use: in the bed (never saltated) black,
// saltating now magenta, saltated before and back in or on the bed white.
Rgb saltation_state_colour(const ParticleGlyph& particle);

// A continuous colouring's key: what the colour bar beside the velocity bar shows.
struct ParticleColourKey {
  std::string title;  // e.g. "bead d (mm)"
  double lo = 0, hi = 1;  // in the title's unit
};

class ParticleColours {
 public:
  // colour_map names the continuous map of size and velocity (colour_map.hpp).
  ParticleColours(ParticleColouring colouring, std::string colour_map);

  // Sets the continuous range for this frame: the diameters' [min, max] (fixed for a run, so the
  // colours mean the same in every frame), or vx in [0, velocity_max_m_s], the velocity bands'
  // top, so that a bead's colour and the fluid's band read on the same scale.
  void prepare(const FrameData& frame, double velocity_max_m_s);
  Rgb colour(const ParticleGlyph& particle) const;
  // Empty for the saltation colourings (their meaning is in docs/method.md section 7).
  std::optional<ParticleColourKey> key() const;
  const std::string& colour_map() const { return colour_map_; }

 private:
  ParticleColouring colouring_;
  std::string colour_map_;
  double lo_ = 0, hi_ = 1;  // SI: m for size, m/s for velocity
};

}  // namespace pf::render
