// Scene loading and validation (see scene_loader.hpp and scenes/SCHEMA.md).
#include "app/scene_loader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/output_cadence.hpp"
#include "app/system_memory.hpp"
#include "app/yaml_reader.hpp"
#include "engine/lbm/initial_profile.hpp"
#include "engine/lbm/pipe_profile.hpp"
#include "engine/sim/pipe_simulation.hpp"
#include "engine/sim/pipe_spheres.hpp"
#include "engine/sim/simulation.hpp"

namespace pf::app {

namespace {

// D2Q9's sound speed is 1/sqrt(3) lattice units; beyond Mach 0.3 the
// low-Mach equilibrium is no longer a model of water.
constexpr double kMaxLatticeMach = 0.3;

// Twenty times the largest lattice measured (8000 x 1600), and far below where the int cell
// indices of the engine would overflow; a typo in dx_m is refused instead of allocated.
constexpr double kMaxLatticeCells = 256.0 * 1024 * 1024;
constexpr double kBytesPerCell = 2 * 9 * sizeof(double);  // two population lattices

// Sets one key from the command line. A value that is not YAML is reported against its option
// and key, and left out, so that the rest of the scene is still checked.
void apply_override(YAML::Node& root, const SceneOverride& o, ProblemList& problems) {
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    problems.add(YAML::Mark::null_mark(), o.key_path,
                 fmt::format("expected a YAML value (a number, text, [a, list] or {{key: value}}), "
                             "got '{}': {} at column {}",
                             o.value, e.msg, e.mark.column + 1));
    return;
  }
  // A scene that is not a mapping has nowhere to put the key; the reader reports the scene.
  if (!root.IsMap()) return;
  std::vector<std::string> parts;
  std::stringstream ss(o.key_path);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  YAML::Node cur = root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!cur[parts[i]].IsMap()) cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
    // reset() rebinds; plain assignment would overwrite the referenced node.
    YAML::Node child = cur[parts[i]];
    cur.reset(child);
  }
  cur[parts.back()] = value;
}

// The name becomes a folder under runs/ and sweeps/ and the video's file name: it must be one
// path component that can neither climb out of those folders nor hide in them.
constexpr std::size_t kMaxNameLength = 100;

bool is_safe_name(const std::string& name) {
  if (name.empty() || name.size() > kMaxNameLength || name.front() == '.') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
           c == '_' || c == '.';
  });
}

void check_name(MapReader& root, const std::string& name) {
  if (is_safe_name(name)) return;
  root.problem("name",
               fmt::format("expected one safe path component (letters, digits, '-', '_' and '.', "
                           "not starting with a dot, at most {} characters: it names the output "
                           "folder runs/<name>), got '{}'{}",
                           kMaxNameLength, name,
                           root.has("name") ? "" : " from the file name; set name: to choose one"));
}

void read_pipe(MapReader r, sim::PipeConfig& pipe) {
  pipe.length_m = r.number("length_m", pipe.length_m, positive("m"));
  pipe.diameter_m = r.number("diameter_m", pipe.diameter_m, positive("m"));
  pipe.ends = static_cast<sim::PipeEnds>(
      r.choice("ends", {"periodic", "walls"}, static_cast<int>(pipe.ends)));
}

void read_lattice(MapReader r, sim::LatticeConfig& lattice) {
  lattice.dx_m = r.number("dx_m", lattice.dx_m, positive("m"));
  lattice.dt_s = r.number("dt_s", lattice.dt_s, positive("s"));
  lattice.thickness_m = r.number("thickness_m", lattice.dx_m, positive("m"));
}

void read_fluid(MapReader r, sim::FluidConfig& fluid) {
  fluid.density_kg_m3 = r.number("density_kg_m3", fluid.density_kg_m3, positive("kg/m^3"));
  fluid.viscosity_m2_s = r.number("viscosity_m2_s", fluid.viscosity_m2_s, positive("m^2/s"));
  fluid.collision = static_cast<lbm::CollisionOperator>(
      r.choice("collision", {"bgk", "regularized"}, static_cast<int>(fluid.collision)));
  fluid.smagorinsky_constant =
      r.number("smagorinsky_constant", fluid.smagorinsky_constant, between(0.0, 1.0, ""));
  fluid.wall_model = static_cast<lbm::WallModel>(
      r.choice("wall_model", {"none", "mixing_length"}, static_cast<int>(fluid.wall_model)));
  // The default (aa) is the faster kernel in `pipeflow bench` in 2D and 3D (bench/README.md).
  fluid.streaming = static_cast<lbm::StreamingScheme>(
      r.choice("streaming", {"pull", "aa"}, static_cast<int>(fluid.streaming)));
  fluid.precision = static_cast<lbm::PopulationPrecision>(
      r.choice("precision", {"float64", "float32"}, static_cast<int>(fluid.precision)));
}

void read_initial_flow(MapReader r, sim::InitialFlowConfig& flow) {
  flow.velocity_m_s = r.number("velocity_m_s", flow.velocity_m_s, non_negative("m/s"));
  flow.velocity_is_bulk =
      r.choice("velocity_is", {"centreline", "bulk"}, flow.velocity_is_bulk ? 1 : 0) == 1;
  flow.exponent = r.number("power_law_exponent", flow.exponent, between(1.0, 20.0, ""));
  flow.perturbation = r.number("perturbation", flow.perturbation, between(0.0, 0.5, "fraction of V"));
  flow.seed = static_cast<std::uint64_t>(r.integer("seed", static_cast<long>(flow.seed), 0, 1L << 62));
  flow.fluid_inside_particles = static_cast<sim::FluidInsideParticles>(
      r.choice("inside_particles", {"particle_velocity", "profile"},
               static_cast<int>(flow.fluid_inside_particles)));
}

void read_drive(MapReader r, sim::DriveConfig& drive) {
  drive.mode = static_cast<lbm::DriveMode>(
      r.choice("mode", {"none", "constant", "bulk_velocity"}, static_cast<int>(drive.mode)));
  drive.acceleration_m_s2 =
      r.number("acceleration_m_s2", drive.acceleration_m_s2, between(-1e4, 1e4, "m/s^2"));
  drive.target_bulk_velocity_m_s =
      r.number("target_bulk_velocity_m_s", drive.target_bulk_velocity_m_s, non_negative("m/s"));
  drive.response_time_s = r.number("response_time_s", drive.response_time_s, positive("s"));
  if (drive.mode == lbm::DriveMode::kBulkVelocity && !r.has("target_bulk_velocity_m_s"))
    r.problem("mode", "mode bulk_velocity needs drive.target_bulk_velocity_m_s");
}

// In pipe3d each entry is a sphere, with z_m and vz_m_s across the pipe; a 2D disk has no z.
void read_disk_list(MapReader& r, std::vector<sim::DiskSpec>& disks, bool pipe3d) {
  int k = 0;
  for (const YAML::Node& item : r.list("disks")) {
    MapReader d(item, r.key_path("disks") + fmt::format("[{}]", k++), r.problems());
    sim::DiskSpec spec;
    spec.x_m = d.number("x_m", spec.x_m, between(-1e3, 1e3, "m"));
    spec.y_m = d.number("y_m", spec.y_m, between(-1e3, 1e3, "m"));
    spec.diameter_m = d.number("diameter_m", spec.diameter_m, positive("m"));
    spec.vx_m_s = d.number("vx_m_s", spec.vx_m_s, between(-100, 100, "m/s"));
    spec.vy_m_s = d.number("vy_m_s", spec.vy_m_s, between(-100, 100, "m/s"));
    spec.z_m = d.number("z_m", spec.z_m, between(-1e3, 1e3, "m"));
    spec.vz_m_s = d.number("vz_m_s", spec.vz_m_s, between(-100, 100, "m/s"));
    for (const char* key : {"z_m", "vz_m_s"})
      if (!pipe3d && d.has(key))
        d.problem(key, "a 2D disk has no z: z_m and vz_m_s are for geometry: pipe3d (spheres)");
    disks.push_back(spec);
  }
}

void read_bed(MapReader r, sim::ParticlesConfig& p) {
  dem::BedDeposit& b = p.bed;
  if (r.has("bed_height_m")) b.bed_height_m = r.number("bed_height_m", 0.0, positive("m"));
  if (r.has("solid_fraction"))
    b.solid_fraction = r.number("solid_fraction", 0.0, {0.0, 0.9, true, "of the pipe's area"});
  dem::BedSizes& s = b.sizes;
  s.distribution = static_cast<dem::SizeDistribution>(
      r.choice("size_distribution", {"uniform", "log_normal"}, static_cast<int>(s.distribution)));
  s.min_diameter_m = r.number("min_diameter_m", s.min_diameter_m, positive("m"));
  s.max_diameter_m = r.number("max_diameter_m", s.max_diameter_m, positive("m"));
  s.median_diameter_m = r.number("median_diameter_m", s.median_diameter_m, positive("m"));
  s.geometric_std = r.number("geometric_std", s.geometric_std, {1.0, 10.0, true, ""});
  b.seed = static_cast<std::uint64_t>(r.integer("seed", static_cast<long>(b.seed), 0, 1L << 62));
  dem::SettlingOptions& settle = p.settling;
  settle.rest_speed_m_s = r.number("rest_speed_m_s", settle.rest_speed_m_s, positive("m/s"));
  settle.max_time_s = r.number("settle_max_s", settle.max_time_s, positive("s"));
  settle.local_damping =
      r.number("settle_damping", settle.local_damping, between(0.0, 0.95, ""));
  if (s.max_diameter_m < s.min_diameter_m)
    r.problem("max_diameter_m", fmt::format("max_diameter_m = {} is below min_diameter_m = {}",
                                            s.max_diameter_m, s.min_diameter_m));
  if (s.distribution == dem::SizeDistribution::kLogNormal &&
      (s.median_diameter_m < s.min_diameter_m || s.median_diameter_m > s.max_diameter_m))
    r.problem("median_diameter_m", fmt::format("median_diameter_m = {} lies outside "
                                               "[min_diameter_m, max_diameter_m] = [{}, {}]",
                                               s.median_diameter_m, s.min_diameter_m,
                                               s.max_diameter_m));
}

// No solid is denser than osmium (22 590 kg/m^3).
constexpr double kMaxSaneDensity_kg_m3 = 25000;

void read_particles(MapReader r, sim::ParticlesConfig& p, sim::Geometry geometry) {
  p.count = static_cast<int>(r.integer("count", p.count, 0, 100000));
  p.diameter_m = r.number("diameter_m", p.diameter_m, positive("m"));
  p.density_kg_m3 = r.number("density_kg_m3", p.density_kg_m3,
                             {0.0, kMaxSaneDensity_kg_m3, true, "kg/m^3, below osmium's 22 590"});
  p.layout = static_cast<sim::ParticleLayout>(
      r.choice("layout", {"bed_row", "list", "bed", "feed"}, static_cast<int>(p.layout)));
  p.gap_radii = r.number("gap_radii", p.gap_radii, non_negative("radii"));
  p.first_x_m = r.number("first_x_m", p.first_x_m, non_negative("m"));
  p.feed_spacing_m = r.number("feed_spacing_m", p.feed_spacing_m, positive("m"));
  if (p.layout == sim::ParticleLayout::kFeed && p.count > 0)
    r.problem("count", "layout feed takes its count from pipe.length_m / particles.feed_spacing_m: "
                       "leave particles.count out (or use layout bed_row)");
  read_disk_list(r, p.disks, geometry == sim::Geometry::kPipe3d);
  if (p.layout == sim::ParticleLayout::kExplicit && p.disks.empty())
    r.problem("layout", "layout list needs particles.disks: a list of {x_m, y_m, diameter_m}");
  read_bed(r.section("bed"), p);
  if (p.layout == sim::ParticleLayout::kBed && p.count == 0 && !p.bed.bed_height_m &&
      !p.bed.solid_fraction)
    r.problem("layout", "layout bed needs particles.count, particles.bed.bed_height_m or "
                        "particles.bed.solid_fraction");
  p.fixed = r.boolean("fixed", p.fixed);
  p.time_step_fraction =
      r.number("time_step_fraction", p.time_step_fraction, {0.0, 0.3, true, "of the contact period"});
  p.saltation_threshold_diameters = r.number("saltation_threshold_diameters",
                                             p.saltation_threshold_diameters, positive("diameters"));
}

void read_contact(MapReader r, dem::ContactParameters& c) {
  c.normal_stiffness_N_m = r.number("normal_stiffness_N_m", c.normal_stiffness_N_m, positive("N/m"));
  c.tangential_stiffness_N_m =
      r.number("tangential_stiffness_N_m", c.tangential_stiffness_N_m, positive("N/m"));
  c.friction = r.number("friction", c.friction, non_negative(""));
  c.restitution = r.number("restitution", c.restitution, {0.0, 1.0, true, "in (0, 1]"});
  c.dashpot = static_cast<dem::DashpotCalibration>(
      r.choice("dashpot", {"no_attraction_exact", "log_decrement"}, static_cast<int>(c.dashpot)));
  c.rolling_model = static_cast<dem::RollingResistanceModel>(r.choice(
      "rolling_model", {"none", "constant_torque", "epsd"}, static_cast<int>(c.rolling_model)));
  c.rolling_friction = r.number("rolling_friction", c.rolling_friction, non_negative(""));
}

void read_coupling(MapReader r, imb::ImbParameters& c) {
  c.weighting = static_cast<imb::Weighting>(
      r.choice("weighting", {"noble_torczynski", "solid_fraction"}, static_cast<int>(c.weighting)));
  c.solid_velocity = static_cast<imb::SolidVelocity>(
      r.choice("solid_velocity", {"centre", "with_rotation"}, static_cast<int>(c.solid_velocity)));
  c.hydrodynamic_radius_ratio = r.number("hydrodynamic_radius_ratio", c.hydrodynamic_radius_ratio,
                                         {0.0, 1.0, true, " of the contact radius"});
  c.remap_distance =
      r.number("remap_distance_cells", c.remap_distance, {0.0, 0.5, false, " cells"});
}

// The live plots, profile inset and labels of issue 15 (render_options.hpp).
void read_teaching_overlays(MapReader& r, render::RenderOptions& v) {
  v.plot_bead_velocity = r.boolean("plot_bead_velocity", v.plot_bead_velocity);
  v.plot_bulk_velocity = r.boolean("plot_bulk_velocity", v.plot_bulk_velocity);
  v.plot_lift = r.boolean("plot_lift", v.plot_lift);
  v.plot_height = static_cast<int>(r.integer("plot_height", v.plot_height, 64, 4096));
  v.profile_inset = r.boolean("profile_inset", v.profile_inset);
  v.profile_x_m = r.number("profile_x_m", v.profile_x_m, non_negative("m, along the pipe"));
  v.bead_numbers = r.boolean("bead_numbers", v.bead_numbers);
  v.saltation_markers = r.boolean("saltation_markers", v.saltation_markers);
  v.scale_bar = r.boolean("scale_bar", v.scale_bar);
  v.time_label = r.boolean("time_label", v.time_label);
}

void read_output(MapReader r, OutputSettings& o, sim::Geometry geometry) {
  const std::size_t problems_before = r.problems().problems().size();
  o.interval_s = r.number("interval_s", o.interval_s, positive("s"));
  // Left out: a frame at every sample, as before the key existed.
  o.frame_interval_s = r.number("frame_interval_s", o.interval_s, positive("s"));
  // Only two readable intervals are compared: a bad one is reported once, by itself.
  if (r.problems().problems().size() == problems_before &&
      !is_whole_multiple(o.frame_interval_s, o.interval_s))
    r.problem(
        "frame_interval_s",
        fmt::format("expected a whole multiple (1, 2, 3, ... times) of output.interval_s = {} "
                    "s, so that every frame falls on a sample; got {} s ({:.6g} times it)",
                    o.interval_s, o.frame_interval_s, o.frame_interval_s / o.interval_s));
  o.png_frames = r.boolean("png_frames", o.png_frames);
  o.video = r.boolean("video", o.video);
  o.vtk = r.boolean("vtk", o.vtk);
  render::RenderOptions& v = o.render;
  // The preset only changes defaults: keys given beside it still win.
  if (r.choice("preset", {"none", "teaching"}, 0) == 1) v = render::teaching_preset(v);
  v.width = static_cast<int>(r.integer("width", v.width, 64, 8192));
  v.height = static_cast<int>(r.integer("height", v.height, 32, 8192));
  v.contour_levels = static_cast<int>(r.integer("contour_levels", v.contour_levels, 2, 256));
  const std::vector<std::string> maps = {"jet", "rainbow", "viridis", "coolwarm", "grey"};
  const auto current = std::find(maps.begin(), maps.end(), v.colour_map);
  v.colour_map = maps[r.choice("colour_map", maps, static_cast<int>(current - maps.begin()))];
  v.velocity_max_m_s = r.number("velocity_max_m_s", v.velocity_max_m_s, non_negative("m/s; 0: 1.25 V"));
  v.auto_range = r.boolean("auto_range", v.auto_range);
  v.isolines = r.boolean("isolines", v.isolines);
  v.velocity_vectors = r.boolean("velocity_vectors", v.velocity_vectors);
  v.trail_seconds = r.number("trail_s", v.trail_seconds, non_negative("s"));
  v.title = r.boolean("title", v.title);
  v.particle_colouring = static_cast<render::ParticleColouring>(
      r.choice("particle_colour", render::particle_colouring_names(),
               static_cast<int>(v.particle_colouring)));
  const auto current_particle_map = std::find(maps.begin(), maps.end(), v.particle_colour_map);
  v.particle_colour_map = maps[r.choice("particle_colour_map", maps,
                                        static_cast<int>(current_particle_map - maps.begin()))];
  read_teaching_overlays(r, v);
  v.cross_section_inset = r.boolean("cross_section_inset", v.cross_section_inset);
  v.cross_section_x_m =
      r.number("cross_section_x_m", v.cross_section_x_m, non_negative("m, along the pipe"));
  v.perspective_view = r.boolean("perspective_view", v.perspective_view);
  if (v.perspective_view && geometry != sim::Geometry::kPipe3d)
    r.problem("perspective_view",
              "a perspective of the spheres in the round pipe needs geometry: pipe3d (expected false)");
  v.perspective_height =
      static_cast<int>(r.integer("perspective_height", v.perspective_height, 64, 8192));
  o.video_options.fps = static_cast<int>(r.integer("fps", o.video_options.fps, 1, 240));
  o.video_options.bit_rate = r.number("bit_rate", o.video_options.bit_rate, positive("bits/s"));
}

// Both geometries: the sizes against the pipe and the lattice, then the engine's own checks
// of the particles it would place (disks in 2D, spheres in pipe3d).
void check_particles(MapReader& root, const Scene& s) {
  const sim::SimulationConfig& c = s.simulation;
  const sim::ParticlesConfig& p = c.particles;
  if (!sim::has_particles(c)) return;
  const bool row = p.layout == sim::ParticleLayout::kBedRow || p.layout == sim::ParticleLayout::kFeed;
  double largest = row                                     ? p.diameter_m
                   : p.layout == sim::ParticleLayout::kBed ? p.bed.sizes.max_diameter_m
                                                           : 0.0;
  for (const sim::DiskSpec& d : p.disks) largest = std::max(largest, d.diameter_m);
  if (largest >= c.pipe.diameter_m) {
    root.problem("particles", fmt::format("a particle of diameter {} m does not fit in the pipe of "
                                          "diameter {} m", largest, c.pipe.diameter_m));
    return;
  }
  const double smallest =
      p.layout == sim::ParticleLayout::kBed ? p.bed.sizes.min_diameter_m : largest;
  if (smallest < 2 * c.lattice.dx_m)
    root.problem("particles", fmt::format("particles of diameter {} m span under two lattice cells "
                                          "(dx = {} m): the fluid cannot resolve them",
                                          smallest, c.lattice.dx_m));
  const std::vector<std::string> problems = c.geometry == sim::Geometry::kPipe3d
                                                ? sim::validate_spheres(c)
                                                : sim::validate_particles(c);
  for (const std::string& message : problems) root.problem("particles", message);
}

// What geometry: pipe3d does not carry (end walls), and whether its lattice fits in memory.
// Returns false for end walls: the spheres' checks would only say the same again.
bool check_pipe3d(MapReader& root, const Scene& s) {
  const sim::SimulationConfig& c = s.simulation;
  if (c.pipe.ends == sim::PipeEnds::kWalls) {
    root.problem("pipe", "geometry pipe3d is periodic along the axis: expected pipe.ends: periodic");
    return false;
  }
  const sim::PipeLatticeSize size = sim::pipe_lattice_size(c);
  const double available = available_memory_bytes();
  if (size.bytes > available)
    root.problem("lattice",
                 fmt::format("dx_m = {} gives a {:.0f} x {:.0f} x {:.0f} D3Q19 lattice that needs "
                             "{:.0f} bytes ({:.2f} GiB); this machine has {:.0f} bytes ({:.2f} GiB) "
                             "available — raise lattice.dx_m or shorten pipe.length_m",
                             c.lattice.dx_m, std::round(c.pipe.length_m / c.lattice.dx_m),
                             std::ceil(size.diameter) + 2, std::ceil(size.diameter) + 2, size.bytes,
                             size.bytes / (1 << 30), available, available / (1 << 30)));
  return true;
}

void check_consistency(MapReader& root, const Scene& s) {
  const sim::SimulationConfig& c = s.simulation;
  const bool pipe3d = c.geometry == sim::Geometry::kPipe3d;
  const double dx = c.lattice.dx_m, dt = c.lattice.dt_s;
  if (c.pipe.diameter_m / dx < 4)
    root.problem("lattice", fmt::format("dx_m = {} gives {:.1f} cells across the pipe; need at least 4",
                                        dx, c.pipe.diameter_m / dx));
  if (c.pipe.length_m / dx < 4)
    root.problem("lattice", fmt::format("dx_m = {} gives {:.1f} cells along the pipe; need at least 4",
                                        dx, c.pipe.length_m / dx));
  const double cells = (c.pipe.length_m / dx) * (c.pipe.diameter_m / dx);
  const bool usable_pipe = !pipe3d || check_pipe3d(root, s);
  if (!pipe3d && cells > kMaxLatticeCells)
    root.problem("lattice", fmt::format("dx_m = {} gives {:.3g} lattice cells; at most {:.3g} "
                                        "(about {} GB of populations)",
                                        dx, cells, kMaxLatticeCells,
                                        static_cast<int>(kMaxLatticeCells * kBytesPerCell / 1e9)));
  const double n = c.initial_flow.exponent;
  const double bulk_ratio = pipe3d ? lbm::pipe_power_law_bulk_ratio(n) : lbm::power_law_bulk_ratio(n);
  const double peak = c.initial_flow.velocity_is_bulk ? c.initial_flow.velocity_m_s / bulk_ratio
                                                      : c.initial_flow.velocity_m_s;
  const double mach = std::max(peak, c.drive.target_bulk_velocity_m_s) * dt / dx * std::sqrt(3.0);
  if (mach > kMaxLatticeMach)
    root.problem("initial_flow",
                 fmt::format("the flow velocity is Mach {:.2f} on this lattice (u dt/dx * sqrt 3); "
                             "it must stay below {} — lower lattice.dt_s or raise lattice.dx_m",
                             mach, kMaxLatticeMach));
  if (!(s.output.interval_s >= dt))
    root.problem("output", fmt::format("output.interval_s = {} is shorter than one step ({} s)",
                                       s.output.interval_s, dt));
  if (s.output.render.cross_section_x_m > c.pipe.length_m)
    root.problem("output", fmt::format("output.cross_section_x_m = {} m lies beyond the pipe's "
                                       "length of {} m", s.output.render.cross_section_x_m,
                                       c.pipe.length_m));
  if (s.output.render.profile_x_m > c.pipe.length_m)
    root.problem("output", fmt::format("output.profile_x_m = {} m lies beyond the pipe's length "
                                       "of {} m", s.output.render.profile_x_m, c.pipe.length_m));
  if (usable_pipe) check_particles(root, s);
}

Scene read_scene(YAML::Node root, const std::string& file, const std::vector<SceneOverride>& overrides) {
  ProblemList problems(file);
  for (const SceneOverride& o : overrides) {
    problems.mark_override(o.key_path, o.option);
    apply_override(root, o, problems);
  }
  Scene scene;
  scene.file = file;
  {
    MapReader r(root, "", problems);
    scene.name = r.text("name", std::filesystem::path(file).stem().string());
    check_name(r, scene.name);
    r.text("description", "");
    scene.simulation.geometry =
        static_cast<sim::Geometry>(r.choice("geometry", {"channel2d", "pipe3d"}, 0));
    read_pipe(r.section("pipe"), scene.simulation.pipe);
    read_lattice(r.section("lattice"), scene.simulation.lattice);
    read_fluid(r.section("fluid"), scene.simulation.fluid);
    read_initial_flow(r.section("initial_flow"), scene.simulation.initial_flow);
    read_drive(r.section("drive"), scene.simulation.drive);
    read_particles(r.section("particles"), scene.simulation.particles, scene.simulation.geometry);
    read_contact(r.section("contact"), scene.simulation.particles.contact);
    read_coupling(r.section("coupling"), scene.simulation.coupling);
    scene.simulation.gravity_m_s2 = r.pair("gravity_m_s2", scene.simulation.gravity_m_s2);
    {
      MapReader run = r.section("run");
      scene.run.duration_s = run.number("duration_s", scene.run.duration_s, positive("s"));
      scene.run.threads = static_cast<int>(run.integer("threads", scene.run.threads, 0, 1024));
    }
    read_output(r.section("output"), scene.output, scene.simulation.geometry);
    scene.output.render.plot_time_max_s = scene.run.duration_s;  // the plots' time axis
    if (problems.empty()) check_consistency(r, scene);
  }
  if (!problems.empty()) throw SceneError(problems.problems());
  return scene;
}

YAML::Node parse_yaml(const std::string& text, const std::string& label) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    return root;
  } catch (const YAML::Exception& e) {
    throw SceneError({problem_at(label, "YAML syntax error: " + e.msg, e.mark)});
  }
}

// Reads at most kMaxSceneFileBytes: a device or a huge file is refused instead of read forever.
std::string read_scene_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw SceneError(
        {problem_at(path, "is a folder, not a scene file: give the path of a YAML scene")});
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw SceneError({problem_at(path, std::filesystem::exists(path, ec)
                                           ? "cannot read the scene file (permissions?)"
                                           : "scene file not found")});
  }
  std::string text;
  std::array<char, 1 << 16> chunk;
  while (in && text.size() <= kMaxSceneFileBytes) {
    in.read(chunk.data(), chunk.size());
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw SceneError({problem_at(path, "cannot read the scene file")});
  if (text.size() > kMaxSceneFileBytes)
    throw SceneError({problem_at(
        path, fmt::format("is larger than {} MiB: not a scene file", kMaxSceneFileBytes >> 20))});
  return text;
}

// yaml-cpp can still throw while the reader walks an odd document (a key that is itself a
// mapping, say); that is bad input too, reported against the file.
Scene read_scene_guarded(YAML::Node root, const std::string& file,
                         const std::vector<SceneOverride>& overrides) {
  try {
    return read_scene(std::move(root), file, overrides);
  } catch (const YAML::Exception& e) {
    throw SceneError({problem_at(file, "cannot read this YAML: " + e.msg, e.mark)});
  }
}

}  // namespace

SceneOverride parse_override(const std::string& assignment, const std::string& option) {
  const auto eq = assignment.find('=');
  const std::string key_path = eq == std::string::npos ? "" : assignment.substr(0, eq);
  const bool empty_part = key_path.empty() || key_path.front() == '.' || key_path.back() == '.' ||
                          key_path.find("..") != std::string::npos;
  if (empty_part) {
    throw SceneError({problem_at(option + " " + assignment,
                                 "expected KEY.PATH=VALUE with non-empty key names, e.g. " +
                                     option + " fluid.viscosity_m2_s=1e-6")});
  }
  return {key_path, assignment.substr(eq + 1), option};
}

Scene load_scene(const std::string& path, const std::vector<SceneOverride>& overrides) {
  return read_scene_guarded(parse_yaml(read_scene_file(path), path), path, overrides);
}

Scene load_scene_text(const std::string& yaml_text, const std::string& label,
                      const std::vector<SceneOverride>& overrides) {
  return read_scene_guarded(parse_yaml(yaml_text, label), label, overrides);
}

}  // namespace pf::app
