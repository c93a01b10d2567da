// Engine state -> render::FrameData in SI units (see frame_adapter.hpp).
#include "app/frame_adapter.hpp"

#include "engine/lbm/pipe_mid_plane.hpp"

namespace pf::app {

void FrameAdapter::fill_fluid(const lbm::MacroscopicFields& m, const UnitConverter& u, int nx,
                              int ny, double time_s, double flow_velocity_m_s) {
  const std::size_t n = m.rho.size();
  ux_m_s_.resize(n);
  uy_m_s_.resize(n);
  density_kg_m3_.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    ux_m_s_[c] = u.velocity_to_si(m.ux[c]);
    uy_m_s_[c] = u.velocity_to_si(m.uy[c]);
    density_kg_m3_[c] = u.density_to_si(m.rho[c]);
  }
  frame_.scene_name = scene_name_;
  frame_.time_s = time_s;
  frame_.flow_velocity_m_s = flow_velocity_m_s;
  frame_.nx = nx;
  frame_.ny = ny;
  frame_.dx_m = u.dx_m();
  frame_.ux_m_s = ux_m_s_;
  frame_.uy_m_s = uy_m_s_;
  frame_.density_kg_m3 = density_kg_m3_;
}

const render::FrameData& FrameAdapter::frame(sim::PipeSimulation& simulation) {
  lbm::axial_mid_plane(simulation.fluid(), simulation.macroscopic(), plane_);
  fill_fluid(plane_, simulation.units(), simulation.fluid().nx(), simulation.fluid().n() - 2,
             simulation.time_s(), simulation.config().initial_flow.velocity_m_s);
  frame_.solid_fraction = {};
  frame_.particles.clear();
  return frame_;
}

const render::FrameData& FrameAdapter::frame(sim::Simulation& simulation) {
  fill_fluid(simulation.macroscopic(), simulation.units(), simulation.nx(), simulation.ny(),
             simulation.time_s(), simulation.config().initial_flow.velocity_m_s);
  frame_.solid_fraction = simulation.coupling().solid_fraction();
  frame_.particles.clear();
  if (const dem::DemSystem* dem = simulation.particles()) {
    const auto& salt = simulation.saltation().records();
    const auto disks = dem->disks();
    for (std::size_t k = 0; k < disks.size(); ++k) {
      const dem::Disk& d = disks[k];
      render::ParticleGlyph g;
      g.id = d.id;
      g.x_m = d.position_m.x();
      g.y_m = d.position_m.y();
      g.radius_m = d.radius_m;
      g.saltation_order = k < salt.size() ? salt[k].order : 0;
      g.vx_m_s = d.velocity_m_s.x();
      g.vy_m_s = d.velocity_m_s.y();
      frame_.particles.push_back(g);
    }
  }
  return frame_;
}

}  // namespace pf::app
