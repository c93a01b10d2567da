// TestPattern: a deterministic analytic frame (power-law pipe profile + a vortex + five particles)
// for snapshot tests, benchmarks and trying the renderer without the engine.
#pragma once

#include <vector>

#include "render/frame_data.hpp"

namespace pf::render {

struct TestPatternOptions {
  int nx = 500, ny = 100;
  double dx_m = 1e-3;              // 0.5 m x 0.1 m pipe section by default
  double flow_velocity_m_s = 1.0;  // mean velocity V of the profile
  double time_s = 0.0;             // the vortex and particles advance with time
  bool particles = true;
  // For the live plots: bead k (saltation order k in the still pattern) accelerates as
  // vx = V (0.3 + 0.1 k)(1 - exp(-t / 0.08 s)) and first saltates at t = 0.05 k s (order 0
  // before). Positions still advance at 0.6 V, so the still frames are unchanged.
  bool beads_in_time = false;
};

// Owns the field arrays that its FrameData's spans point to: movable, not copyable.
struct TestPattern {
  std::vector<double> ux, uy, density, solid_fraction;
  FrameData frame;

  explicit TestPattern(const TestPatternOptions& options = {});
  TestPattern(TestPattern&&) = default;
  TestPattern& operator=(TestPattern&&) = default;
  TestPattern(const TestPattern&) = delete;
  TestPattern& operator=(const TestPattern&) = delete;
};

}  // namespace pf::render
