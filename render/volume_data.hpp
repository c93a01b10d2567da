// VolumeData: a 3D fluid field handed to the VTK data writer (filled by the app
// from the engine; the renderer knows nothing of the engine).
#pragma once

#include <span>
#include <string>

#include "render/frame_data.hpp"

namespace pf::render {

// nx x ny x nz cells of size dx, origin 0; arrays indexed (k * ny + j) * nx + i, SI units.
struct VolumeData {
  double time_s = 0;
  int nx = 0, ny = 0, nz = 0;
  double dx_m = 1e-3;
  std::span<const double> ux_m_s, uy_m_s, uz_m_s;
  std::span<const double> density_kg_m3;  // optional (may be empty)
  std::span<const double> solid;          // optional: 1 in solid cells, 0 in fluid
  // The particles in the volume's frame (x, y, z_m from its origin; the full radius); optional.
  std::span<const ParticleGlyph> particles;
};

}  // namespace pf::render
