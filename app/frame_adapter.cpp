// Engine state -> render::FrameData in SI units (see frame_adapter.hpp).
#include "app/frame_adapter.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "engine/diag/saltation_tracker.hpp"
#include "engine/lbm/flow_diagnostics.hpp"
#include "engine/lbm/initial_profile.hpp"
#include "engine/lbm/pipe_mid_plane.hpp"

namespace pf::app {

namespace {
// Lattice velocities (or densities, with to_si = density_to_si) into SI, resizing `si`.
template <class ToSi>
void to_si(const std::vector<double>& lattice, std::vector<double>& si, ToSi&& convert) {
  si.resize(lattice.size());
  for (std::size_t c = 0; c < lattice.size(); ++c) si[c] = convert(lattice[c]);
}
}  // namespace

void FrameAdapter::fill_fluid(const lbm::MacroscopicFields& m, const UnitConverter& u, int nx,
                              int ny, double time_s, double flow_velocity_m_s) {
  const auto velocity = [&u](double v) { return u.velocity_to_si(v); };
  to_si(m.ux, ux_m_s_, velocity);
  to_si(m.uy, uy_m_s_, velocity);
  to_si(m.rho, density_kg_m3_, [&u](double rho) { return u.density_to_si(rho); });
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

const render::FrameData& FrameAdapter::frame(const sim::PipeSimulation& simulation,
                                             const lbm::PipeMacroscopic& whole) {
  lbm::axial_mid_plane(simulation.fluid(), whole, plane_);
  fill_fluid(plane_, simulation.units(), simulation.fluid().slab().global_planes,
             simulation.fluid().n() - 2,
             simulation.time_s(), simulation.config().initial_flow.velocity_m_s);
  frame_.solid_fraction = {};
  frame_.pipe_diameter_m = simulation.config().pipe.diameter_m;
  frame_.bulk_velocity_m_s = simulation.units().velocity_to_si(simulation.last_bulk_velocity());
  // The plane's rows start one cell above the lattice's (its solid layer), and its normal is z
  // through the axis: each sphere is drawn whole where it projects onto the plane (the view
  // through a clear pipe), z_m saying how far in front of or behind the plane it is.
  const double dx = simulation.units().dx_m();
  fill_spheres(simulation, {0, dx, 0.5 * simulation.fluid().n() * dx}, frame_.particles);
  if (cross_section_x_m_) {
    const int planes = simulation.fluid().slab().global_planes;
    const double length_m = planes * simulation.units().dx_m();
    const double x_m = *cross_section_x_m_ >= 0 ? *cross_section_x_m_ : 0.5 * length_m;
    const int x = std::clamp(static_cast<int>(x_m / simulation.units().dx_m()), 0, planes - 1);
    lbm::pipe_cross_section(simulation.fluid(), whole, x, frame_.cross_section_m_s);
    for (double& v : frame_.cross_section_m_s) v = simulation.units().velocity_to_si(v);
    frame_.cross_section_n = simulation.fluid().n() - 2;
    frame_.cross_section_x_m = (x + 0.5) * simulation.units().dx_m();
  }
  return frame_;
}

const render::VolumeData& FrameAdapter::volume(const sim::PipeSimulation& simulation,
                                               const lbm::PipeMacroscopic& whole) {
  const lbm::PipeMacroscopic& m = whole;
  const lbm::PipeFluidSolver& fluid = simulation.fluid();
  const int nx = fluid.slab().global_planes;
  const UnitConverter& u = simulation.units();
  const auto velocity = [&u](double v) { return u.velocity_to_si(v); };
  to_si(m.ux, ux_m_s_, velocity);
  to_si(m.uy, uy_m_s_, velocity);
  to_si(m.uz, uz_m_s_, velocity);
  to_si(m.rho, density_kg_m3_, [&u](double rho) { return u.density_to_si(rho); });
  const std::size_t n = m.rho.size();
  solid_.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    // PipeLattice::index: x fastest, then y, then z; a row is fluid or solid along its length.
    const std::size_t row = c / static_cast<std::size_t>(nx);
    solid_[c] = fluid.is_fluid(static_cast<int>(row % fluid.n()), static_cast<int>(row / fluid.n())) ? 0.0 : 1.0;
  }
  fill_spheres(simulation, {0, 0, 0}, volume_particles_);
  volume_ = {simulation.time_s(), nx, fluid.n(), fluid.n(), u.dx_m(),
             ux_m_s_, uy_m_s_, uz_m_s_, density_kg_m3_, solid_, volume_particles_};
  return volume_;
}

void FrameAdapter::fill_spheres(const sim::PipeSimulation& simulation,
                                const Eigen::Vector3d& origin_m,
                                std::vector<render::ParticleGlyph>& glyphs) {
  glyphs.clear();
  const dem::SphereSystem* dem = simulation.spheres();
  if (!dem) return;
  const diag::SaltationTracker& saltation = simulation.saltation();
  const auto& records = saltation.records();
  const auto spheres = dem->spheres();
  const double length_m = simulation.fluid().slab().global_planes * simulation.units().dx_m();
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const dem::Sphere& s = spheres[k];
    const Eigen::Vector3d p = s.position_m - origin_m;
    render::ParticleGlyph g;
    g.id = s.id;
    g.x_m = p.x() - length_m * std::floor(p.x() / length_m);
    g.y_m = p.y();
    g.z_m = p.z();
    g.radius_m = s.radius_m;
    g.saltation_order = k < records.size() ? records[k].order : 0;
    g.vx_m_s = s.velocity_m_s.x();
    g.vy_m_s = s.velocity_m_s.y();
    g.vz_m_s = s.velocity_m_s.z();
    g.lift_m = saltation.lift_m(s);
    g.first_saltation_time_s = k < records.size() ? records[k].first_saltation_time_s : -1;
    g.saltating_now = saltation.saltating_now(s);
    glyphs.push_back(g);
  }
}

const render::FrameData& FrameAdapter::frame(sim::Simulation& simulation) {
  fill_fluid(simulation.macroscopic(), simulation.units(), simulation.nx(), simulation.ny(),
             simulation.time_s(), simulation.config().initial_flow.velocity_m_s);
  frame_.solid_fraction = simulation.coupling().solid_fraction();
  frame_.bulk_velocity_m_s =
      simulation.units().velocity_to_si(lbm::flow_diagnostics(simulation.macroscopic()).bulk_velocity);
  if (frame_.reference_profile_m_s.size() != static_cast<std::size_t>(frame_.ny))
    fill_initial_profile(simulation);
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
      g.lift_m = diag::SaltationTracker::lift_m(d);
      g.first_saltation_time_s = k < salt.size() ? salt[k].first_saltation_time_s : -1;
      g.saltating_now = simulation.saltation().saltating_now(d);
      frame_.particles.push_back(g);
    }
  }
  return frame_;
}

// The power law the run started from (docs/method.md section 6), over a bed from its surface up,
// on the frame's rows in SI.
void FrameAdapter::fill_initial_profile(const sim::Simulation& simulation) {
  lbm::PowerLawProfile profile = simulation.initial_profile();
  profile.perturbation = 0;
  frame_.reference_profile_m_s.resize(static_cast<std::size_t>(frame_.ny));
  for (int j = 0; j < frame_.ny; ++j)
    frame_.reference_profile_m_s[static_cast<std::size_t>(j)] =
        simulation.units().velocity_to_si(lbm::power_law_velocity(profile, frame_.ny, j));
  frame_.reference_profile_name = fmt::format("initial power law, n = {:g}", profile.exponent);
}

}  // namespace pf::app
