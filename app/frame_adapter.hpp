// FrameAdapter: hands the renderer a SI view of the engine state each frame
// interval (the Catalyst-adaptor role: the engine never sees the renderer).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/sim/pipe_simulation.hpp"
#include "engine/sim/simulation.hpp"
#include "render/frame_data.hpp"
#include "render/volume_data.hpp"

namespace pf::app {

class FrameAdapter {
 public:
  explicit FrameAdapter(std::string scene_name) : scene_name_(std::move(scene_name)) {}
  // The returned frame refers to this adapter's buffers until the next call.
  const render::FrameData& frame(sim::Simulation& simulation);
  // A 3D pipe run: the vertical mid-plane through the axis (pipe_mid_plane.hpp)
  // of `whole`, the whole pipe's fields (PipeSimulation::whole_macroscopic()).
  const render::FrameData& frame(const sim::PipeSimulation& simulation,
                                 const lbm::PipeMacroscopic& whole);
  // Pipe frames then carry the cross-section at x_m along the pipe (negative: mid-length), for
  // the renderer's inset (output.cross_section_inset).
  void add_cross_section(double x_m) { cross_section_x_m_ = x_m; }
  // The whole 3D field of a pipe run, for the .vti files (x along the axis).
  const render::VolumeData& volume(const sim::PipeSimulation& simulation,
                                   const lbm::PipeMacroscopic& whole);

 private:
  // The fluid of an nx x ny plane in SI units, with the frame's title fields.
  void fill_fluid(const lbm::MacroscopicFields& m, const UnitConverter& u, int nx, int ny,
                  double time_s, double flow_velocity_m_s);
  void fill_initial_profile(const sim::Simulation& simulation);
  // The pipe's spheres as glyphs, positions relative to origin_m in the lattice's frame and x
  // wrapped into the pipe's period; empty without spheres.
  static void fill_spheres(const sim::PipeSimulation& simulation, const Eigen::Vector3d& origin_m,
                           std::vector<render::ParticleGlyph>& glyphs);

  std::string scene_name_;
  std::optional<double> cross_section_x_m_;
  std::vector<double> ux_m_s_, uy_m_s_, density_kg_m3_;
  lbm::MacroscopicFields plane_;
  std::vector<double> uz_m_s_, solid_;
  std::vector<render::ParticleGlyph> volume_particles_;
  render::VolumeData volume_;
  render::FrameData frame_;
};

}  // namespace pf::app
