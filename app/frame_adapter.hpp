// FrameAdapter: hands the renderer a SI view of the engine state each output
// interval (the Catalyst-adaptor role: the engine never sees the renderer).
#pragma once

#include <vector>

#include "engine/sim/simulation.hpp"
#include "render/frame_data.hpp"

namespace pf::app {

class FrameAdapter {
 public:
  explicit FrameAdapter(std::string scene_name) : scene_name_(std::move(scene_name)) {}
  // The returned frame refers to this adapter's buffers until the next call.
  const render::FrameData& frame(sim::Simulation& simulation);

 private:
  void fill_initial_profile(const sim::Simulation& simulation);

  std::string scene_name_;
  std::vector<double> ux_m_s_, uy_m_s_, density_kg_m3_;
  render::FrameData frame_;
};

}  // namespace pf::app
