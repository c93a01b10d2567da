// Scene -> JSON with the same keys as the YAML schema (scenes/SCHEMA.md).
#include "app/scene_json.hpp"

namespace pf::app {

namespace {
const char* collision_name(lbm::CollisionOperator op) {
  return op == lbm::CollisionOperator::kBgk ? "bgk" : "regularized";
}
const char* drive_name(lbm::DriveMode m) {
  switch (m) {
    case lbm::DriveMode::kConstant: return "constant";
    case lbm::DriveMode::kBulkVelocity: return "bulk_velocity";
    default: return "none";
  }
}
const char* layout_name(sim::ParticleLayout layout) {
  switch (layout) {
    case sim::ParticleLayout::kBedRow: return "bed_row";
    case sim::ParticleLayout::kExplicit: return "list";
    case sim::ParticleLayout::kBed: return "bed";
    case sim::ParticleLayout::kFeed: return "feed";
  }
  return "bed_row";
}
// Only the keys that were set: an unset height or fraction stays unset when read back.
nlohmann::json bed_json(const sim::ParticlesConfig& p) {
  const dem::BedDeposit& b = p.bed;
  nlohmann::json j = {
      {"size_distribution",
       b.sizes.distribution == dem::SizeDistribution::kUniform ? "uniform" : "log_normal"},
      {"min_diameter_m", b.sizes.min_diameter_m},
      {"max_diameter_m", b.sizes.max_diameter_m},
      {"median_diameter_m", b.sizes.median_diameter_m},
      {"geometric_std", b.sizes.geometric_std},
      {"seed", b.seed},
      {"rest_speed_m_s", p.settling.rest_speed_m_s},
      {"settle_max_s", p.settling.max_time_s},
      {"settle_damping", p.settling.local_damping}};
  if (b.bed_height_m) j["bed_height_m"] = *b.bed_height_m;
  if (b.solid_fraction) j["solid_fraction"] = *b.solid_fraction;
  return j;
}
}  // namespace

nlohmann::json scene_to_json(const Scene& s) {
  const sim::SimulationConfig& c = s.simulation;
  nlohmann::json j;
  j["name"] = s.name;
  j["geometry"] = c.geometry == sim::Geometry::kPipe3d ? "pipe3d" : "channel2d";
  j["pipe"] = {{"length_m", c.pipe.length_m},
               {"diameter_m", c.pipe.diameter_m},
               {"ends", c.pipe.ends == sim::PipeEnds::kWalls ? "walls" : "periodic"}};
  j["lattice"] = {{"dx_m", c.lattice.dx_m},
                  {"dt_s", c.lattice.dt_s},
                  {"thickness_m", c.lattice.thickness_m}};
  j["fluid"] = {{"density_kg_m3", c.fluid.density_kg_m3},
                {"viscosity_m2_s", c.fluid.viscosity_m2_s},
                {"collision", collision_name(c.fluid.collision)},
                {"smagorinsky_constant", c.fluid.smagorinsky_constant},
                {"wall_model", c.fluid.wall_model == lbm::WallModel::kNone ? "none" : "mixing_length"},
                {"streaming", c.fluid.streaming == lbm::StreamingScheme::kPull ? "pull" : "aa"},
                {"precision",
                 c.fluid.precision == lbm::PopulationPrecision::kFloat32 ? "float32" : "float64"}};
  j["initial_flow"] = {{"velocity_m_s", c.initial_flow.velocity_m_s},
                       {"velocity_is", c.initial_flow.velocity_is_bulk ? "bulk" : "centreline"},
                       {"power_law_exponent", c.initial_flow.exponent},
                       {"perturbation", c.initial_flow.perturbation},
                       {"seed", c.initial_flow.seed},
                       {"inside_particles", c.initial_flow.fluid_inside_particles ==
                                                    sim::FluidInsideParticles::kParticleVelocity
                                                ? "particle_velocity"
                                                : "profile"}};
  j["drive"] = {{"mode", drive_name(c.drive.mode)},
                {"acceleration_m_s2", c.drive.acceleration_m_s2},
                {"target_bulk_velocity_m_s", c.drive.target_bulk_velocity_m_s},
                {"response_time_s", c.drive.response_time_s}};
  const sim::ParticlesConfig& p = c.particles;
  nlohmann::json disks = nlohmann::json::array();
  const bool pipe3d = c.geometry == sim::Geometry::kPipe3d;
  for (const sim::DiskSpec& d : p.disks) {
    nlohmann::json disk = {{"x_m", d.x_m}, {"y_m", d.y_m}, {"diameter_m", d.diameter_m},
                           {"vx_m_s", d.vx_m_s}, {"vy_m_s", d.vy_m_s}};
    // A 2D scene refuses z: its echo must read back.
    if (pipe3d) {
      disk["z_m"] = d.z_m;
      disk["vz_m_s"] = d.vz_m_s;
    }
    disks.push_back(disk);
  }
  j["particles"] = {{"count", p.count},
                    {"diameter_m", p.diameter_m},
                    {"density_kg_m3", p.density_kg_m3},
                    {"layout", layout_name(p.layout)},
                    {"bed", bed_json(p)},
                    {"gap_radii", p.gap_radii},
                    {"first_x_m", p.first_x_m},
                    {"feed_spacing_m", p.feed_spacing_m},
                    {"disks", disks},
                    {"fixed", p.fixed},
                    {"time_step_fraction", p.time_step_fraction},
                    {"saltation_threshold_diameters", p.saltation_threshold_diameters}};
  const dem::ContactParameters& k = p.contact;
  const char* rolling[] = {"none", "constant_torque", "epsd"};
  j["contact"] = {{"normal_stiffness_N_m", k.normal_stiffness_N_m},
                  {"tangential_stiffness_N_m", k.tangential_stiffness_N_m},
                  {"friction", k.friction},
                  {"restitution", k.restitution},
                  {"dashpot", k.dashpot == dem::DashpotCalibration::no_attraction_exact
                                  ? "no_attraction_exact"
                                  : "log_decrement"},
                  {"rolling_model", rolling[static_cast<int>(k.rolling_model)]},
                  {"rolling_friction", k.rolling_friction}};
  j["coupling"] = {
      {"weighting", c.coupling.weighting == imb::Weighting::kNobleTorczynski ? "noble_torczynski"
                                                                             : "solid_fraction"},
      {"solid_velocity",
       c.coupling.solid_velocity == imb::SolidVelocity::kCentre ? "centre" : "with_rotation"},
      {"hydrodynamic_radius_ratio", c.coupling.hydrodynamic_radius_ratio},
      {"remap_distance_cells", c.coupling.remap_distance}};
  j["gravity_m_s2"] = {c.gravity_m_s2[0], c.gravity_m_s2[1]};
  j["run"] = {{"duration_s", s.run.duration_s}, {"threads", s.run.threads}};
  const OutputSettings& o = s.output;
  j["output"] = {{"interval_s", o.interval_s},
                 {"frame_interval_s", o.frame_interval_s},
                 {"png_frames", o.png_frames},
                 {"video", o.video},
                 {"vtk", o.vtk},
                 {"width", o.render.width},
                 {"height", o.render.height},
                 {"contour_levels", o.render.contour_levels},
                 {"colour_map", o.render.colour_map},
                 {"velocity_max_m_s", o.render.velocity_max_m_s},
                 {"auto_range", o.render.auto_range},
                 {"isolines", o.render.isolines},
                 {"velocity_vectors", o.render.velocity_vectors},
                 {"trail_s", o.render.trail_seconds},
                 {"title", o.render.title},
                 {"particle_colour",
                  render::particle_colouring_names()[static_cast<int>(o.render.particle_colouring)]},
                 {"particle_colour_map", o.render.particle_colour_map},
                 {"cross_section_inset", o.render.cross_section_inset},
                 {"perspective_view", o.render.perspective_view},
                 {"perspective_height", o.render.perspective_height},
                 {"plot_bead_velocity", o.render.plot_bead_velocity},
                 {"plot_bulk_velocity", o.render.plot_bulk_velocity},
                 {"plot_lift", o.render.plot_lift},
                 {"plot_height", o.render.plot_height},
                 {"profile_inset", o.render.profile_inset},
                 {"bead_numbers", o.render.bead_numbers},
                 {"saltation_markers", o.render.saltation_markers},
                 {"scale_bar", o.render.scale_bar},
                 {"time_label", o.render.time_label},
                 {"fps", o.video_options.fps},
                 {"bit_rate", o.video_options.bit_rate}};
  // Unset (mid-length) is no value the schema accepts, so it is left out.
  if (o.render.profile_x_m >= 0) j["output"]["profile_x_m"] = o.render.profile_x_m;
  if (o.render.cross_section_x_m >= 0)
    j["output"]["cross_section_x_m"] = o.render.cross_section_x_m;
  return j;
}

}  // namespace pf::app
