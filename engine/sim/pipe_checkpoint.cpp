// 3D pipe checkpoints (see pipe_checkpoint.hpp).
#include "engine/sim/pipe_checkpoint.hpp"

#include <cmath>
#include <optional>
#include <vector>

#include "engine/sim/diagnostics_sections.hpp"

namespace pf::sim {

namespace {

using namespace checkpoint_io;
constexpr Tag kMagic = {'P', 'F', '3', 'D'};
constexpr Tag kWallModelTag = {'W', 'A', 'L', 'L'};
constexpr Tag kSpheresTag = {'S', 'P', 'H', 'R'};

// Bytes per stored element (the layout in pipe_checkpoint.hpp).
constexpr std::size_t kSphereBytes = 4 + 28 * 8;
constexpr std::size_t kSphereContactBytes = 2 * 4 + 6 * 8;
constexpr std::size_t kSphereLoadBytes = 6 * 8;

struct ParsedPipeCheckpoint {
  CheckpointMeta meta;
  int n = 0;
  std::array<double, 3> body_acceleration{};
  lbm::PopulationPrecision precision = lbm::PopulationPrecision::kFloat64;
  std::vector<double> populations;  // the whole pipe's, as stored
  double drive_integral = 0, drive_acceleration = 0, last_bulk_velocity = 0;
  std::vector<double> wall_model_velocity;
  SphereRunState particles;
};

std::string spheres_section(const PipeSimulation& simulation) {
  const dem::SphereSystem& system = *simulation.spheres();
  ByteBuffer b;
  b.put(system.time_s());
  b.put(static_cast<std::int32_t>(simulation.dem_substeps()));
  b.put(static_cast<std::uint64_t>(system.spheres().size()));
  for (const dem::Sphere& s : system.spheres()) {
    b.put(static_cast<std::int32_t>(s.id));
    b.put_vector(s.position_m);
    b.put_vector(s.velocity_m_s);
    for (double q : {s.orientation.w(), s.orientation.x(), s.orientation.y(), s.orientation.z()})
      b.put(q);
    b.put_vector(s.omega_rad_s);
    b.put(s.radius_m);
    b.put(s.mass_kg);
    b.put(s.inertia_kg_m2);
    b.put_vector(s.hydro_force_N);
    b.put_vector(s.hydro_torque_N_m);
    b.put_vector(s.contact_force_N);
    b.put_vector(s.contact_torque_N_m);
  }
  const auto entries = system.history().entries();
  b.put(static_cast<std::uint64_t>(entries.size()));
  for (const dem::SphereContactHistoryEntry& e : entries) {
    b.put(static_cast<std::int32_t>(e.key.first_id));
    b.put(static_cast<std::int32_t>(e.key.second_id));
    b.put_vector(e.tangential_spring_m);
    b.put_vector(e.rolling_spring_torque_N_m);
  }
  const auto loads = simulation.last_loads();
  b.put(static_cast<std::uint64_t>(loads.size()));
  for (const imb::SphereLoad& l : loads) {
    for (double f : l.force) b.put(f);
    for (double t : l.torque) b.put(t);
  }
  return b.bytes();
}

void parse_spheres(Cursor& c, SphereRunState& s) {
  s.dem_time_s = c.get<double>();
  s.dem_substeps = c.get<std::int32_t>();
  s.bodies.resize(c.get_count(kSphereBytes));
  for (dem::Sphere& sphere : s.bodies) {
    sphere.id = c.get<std::int32_t>();
    sphere.position_m = c.get_vector3();
    sphere.velocity_m_s = c.get_vector3();
    const double w = c.get<double>(), x = c.get<double>(), y = c.get<double>(), z = c.get<double>();
    sphere.orientation = Eigen::Quaterniond(w, x, y, z);
    sphere.omega_rad_s = c.get_vector3();
    sphere.radius_m = c.get<double>();
    sphere.mass_kg = c.get<double>();
    sphere.inertia_kg_m2 = c.get<double>();
    sphere.hydro_force_N = c.get_vector3();
    sphere.hydro_torque_N_m = c.get_vector3();
    sphere.contact_force_N = c.get_vector3();
    sphere.contact_torque_N_m = c.get_vector3();
  }
  s.contact_history.resize(c.get_count(kSphereContactBytes));
  for (dem::SphereContactHistoryEntry& e : s.contact_history) {
    e.key.first_id = c.get<std::int32_t>();
    e.key.second_id = c.get<std::int32_t>();
    e.tangential_spring_m = c.get_vector3();
    e.rolling_spring_torque_N_m = c.get_vector3();
  }
  s.loads.resize(c.get_count(kSphereLoadBytes));
  for (imb::SphereLoad& l : s.loads) {
    for (double& f : l.force) f = c.get<double>();
    for (double& t : l.torque) t = c.get<double>();
  }
  if (!s.loads.empty() && s.loads.size() != s.bodies.size())
    c.corrupt(std::to_string(s.loads.size()) + " loads for " + std::to_string(s.bodies.size()) +
              " spheres");
}

// A checkpoint of this scene holds the scene's own spheres (ids, sizes and masses never change
// in a run) at finite states with their centres inside the pipe: as the 2D checkpoint's disks,
// guarded against a file written to do harm, not only against accidents.
std::optional<std::string> restored_sphere_problem(const SphereRunState& state,
                                                   const PipeSimulation& simulation) {
  if (!simulation.spheres()) return std::nullopt;
  const auto scene = simulation.spheres()->spheres();
  const dem::PipeDomain& domain = simulation.spheres()->parameters().domain;
  for (std::size_t k = 0; k < state.bodies.size() && k < scene.size(); ++k) {
    const dem::Sphere& s = state.bodies[k];
    const std::string name = "sphere " + std::to_string(k + 1);
    if (s.id != scene[k].id || s.radius_m != scene[k].radius_m || s.mass_kg != scene[k].mass_kg ||
        s.inertia_kg_m2 != scene[k].inertia_kg_m2)
      return name + " is not the scene's (its id, size or mass differ)";
    const bool finite = s.position_m.allFinite() && s.velocity_m_s.allFinite() &&
                        s.orientation.coeffs().allFinite() && s.omega_rad_s.allFinite() &&
                        s.hydro_force_N.allFinite() && s.hydro_torque_N_m.allFinite() &&
                        s.contact_force_N.allFinite() && s.contact_torque_N_m.allFinite();
    if (!finite) return name + " has a position, velocity, orientation or force that is not finite";
    const double off_axis_m = std::hypot(s.position_m.y() - domain.axis_yz_m.x(),
                                         s.position_m.z() - domain.axis_yz_m.y());
    if (s.position_m.x() < 0.0 || s.position_m.x() >= domain.length_m ||
        !(off_axis_m < domain.radius_m))
      return name + " lies outside the pipe";
  }
  return std::nullopt;
}

ParsedPipeCheckpoint parse_pipe_checkpoint(const std::string& path, bool meta_only) {
  HashingReader in(path);
  ParsedPipeCheckpoint out;
  const auto read_section = [&](const Tag& tag, std::uint64_t length, HashingReader&) {
    const std::string name = "section " + tag_text(tag);
    const std::optional<std::string> bytes = section_bytes(in, tag, length, meta_only);
    if (!bytes) return;
    if (tag == kApplicationTag) {
      out.meta.application = *bytes;
      return;
    }
    Cursor c(*bytes, "checkpoint " + path + " " + name);
    if (tag == kMetaTag) {
      out.meta.scene_hash = c.get_string();
      out.meta.step_count = static_cast<long>(c.get<std::int64_t>());
      out.meta.time_s = c.get<double>();
      out.meta.nx = c.get<std::int32_t>();
      out.n = c.get<std::int32_t>();
      out.meta.ny = out.n;
    } else if (tag == kFluidTag) {
      for (double& a : out.body_acceleration) a = c.get<double>();
      const auto precision = c.get<std::int32_t>();
      if (precision != static_cast<std::int32_t>(lbm::PopulationPrecision::kFloat64) &&
          precision != static_cast<std::int32_t>(lbm::PopulationPrecision::kFloat32))
        c.corrupt("unknown population precision " + std::to_string(precision));
      out.precision = static_cast<lbm::PopulationPrecision>(precision);
      out.populations = c.get_doubles();
    } else if (tag == kDriveTag) {
      out.drive_integral = c.get<double>();
      out.drive_acceleration = c.get<double>();
      out.last_bulk_velocity = c.get<double>();
    } else if (tag == kWallModelTag) {
      out.wall_model_velocity = c.get_doubles();
    } else if (tag == kSpheresTag) {
      parse_spheres(c, out.particles);
    } else if (tag == kSaltationTag) {
      out.particles.saltation = parse_saltation(c);
    } else if (tag == kStatisticsTag) {
      out.particles.statistics = parse_statistics(c);
    } else {
      c.corrupt("unknown section");
    }
    c.expect_end();
  };
  const std::vector<Tag> seen =
      read_checkpoint_sections(in, kMagic, kPipeCheckpointFormatVersion, read_section);
  require_sections(path, seen,
                   {kMetaTag, kApplicationTag, kFluidTag, kDriveTag, kWallModelTag, kSaltationTag,
                    kStatisticsTag});
  if (meta_only) return out;
  const std::size_t cells = std::size_t(std::max(out.meta.nx, 0)) * std::max(out.n, 0) * std::max(out.n, 0);
  if (out.meta.nx <= 0 || out.n <= 0 || out.populations.size() != lbm::D3Q19::kQ * cells)
    throw CheckpointError("checkpoint " + path + " is corrupt: the fluid populations do not fill the lattice");
  for (double f : out.populations)
    if (!std::isfinite(f))
      throw CheckpointError("checkpoint " + path + " is corrupt: the fluid populations are not all finite");
  for (double u : out.wall_model_velocity)
    if (!std::isfinite(u))
      throw CheckpointError("checkpoint " + path + " is corrupt: the near-wall model's velocities are not all finite");
  return out;
}

}  // namespace

void write_pipe_checkpoint(const std::string& path, PipeSimulation& simulation,
                           const CheckpointMeta& meta) {
  const lbm::PipeFluidSolver& fluid = simulation.fluid();
  SlabCommunicator& comm = fluid.communicator();
  const std::size_t rows = std::size_t(fluid.n()) * fluid.n();
  const std::vector<double> stored = fluid.stored_populations();
  std::vector<double> populations, direction;
  for (int i = 0; i < lbm::D3Q19::kQ; ++i) {
    gather_rows_to_first(comm, fluid.slab(), rows,
                         std::span<const double>(stored).subspan(i * fluid.cells(), fluid.cells()),
                         direction);
    populations.insert(populations.end(), direction.begin(), direction.end());
  }
  // Rank 0's outcome for every rank: a failed write must not leave the others running on.
  std::string failure;
  if (comm.is_first()) {
    try {
      write_checkpoint_file(path, kMagic, kPipeCheckpointFormatVersion, [&](HashingWriter& out) {
        ByteBuffer head;
        head.put_string(meta.scene_hash);
        head.put(static_cast<std::int64_t>(simulation.step_count()));
        head.put(simulation.time_s());
        head.put(static_cast<std::int32_t>(fluid.slab().global_planes));
        head.put(static_cast<std::int32_t>(fluid.n()));
        out.section(kMetaTag, head.bytes());
        out.section(kApplicationTag, meta.application);
        ByteBuffer fluid_head;
        for (double a : fluid.body_acceleration()) fluid_head.put(a);
        fluid_head.put(static_cast<std::int32_t>(fluid.precision()));
        fluid_head.put(static_cast<std::uint64_t>(populations.size()));
        out.section(kFluidTag, fluid_head.bytes(), populations.data(),
                    populations.size() * sizeof(double));
        ByteBuffer drive;
        drive.put(simulation.drive().integral());
        drive.put(simulation.drive().acceleration());
        drive.put(simulation.last_bulk_velocity());
        out.section(kDriveTag, drive.bytes());
        const lbm::PipeMixingLengthModel* model = simulation.wall_model();
        const std::span<const double> wall =
            model ? model->bin_mean_velocity() : std::span<const double>{};
        ByteBuffer wall_head;
        wall_head.put(static_cast<std::uint64_t>(wall.size()));
        out.section(kWallModelTag, wall_head.bytes(), wall.data(), wall.size() * sizeof(double));
        if (simulation.has_spheres()) out.section(kSpheresTag, spheres_section(simulation));
        out.section(kSaltationTag, saltation_section(simulation.saltation().records()));
        out.section(kStatisticsTag, statistics_section(simulation.particle_statistics()));
      });
    } catch (const CheckpointError& e) {
      failure = e.what();
    }
  }
  if (comm.max_over_ranks(failure.empty() ? 0 : 1))
    throw CheckpointError(comm.is_first() ? failure : "rank 0 could not write checkpoint " + path);
}

CheckpointMeta read_pipe_checkpoint_meta(const std::string& path) {
  return parse_pipe_checkpoint(path, true).meta;
}

CheckpointMeta restore_pipe_checkpoint(const std::string& path, PipeSimulation& simulation,
                                       const CheckpointMeta& expected) {
  ParsedPipeCheckpoint parsed = parse_pipe_checkpoint(path, false);
  if (parsed.meta.scene_hash != expected.scene_hash)
    throw CheckpointError("checkpoint " + path + " was written by scene hash " +
                          parsed.meta.scene_hash + ", this scene is " + expected.scene_hash);
  const lbm::PipeFluidSolver& fluid = simulation.fluid();
  const AxisSlab& slab = fluid.slab();
  if (parsed.meta.nx != slab.global_planes || parsed.n != fluid.n())
    throw CheckpointError("checkpoint " + path + " holds a " + std::to_string(parsed.meta.nx) +
                          " x " + std::to_string(parsed.n) + " x " + std::to_string(parsed.n) +
                          " lattice, this scene has " + std::to_string(slab.global_planes) +
                          " x " + std::to_string(fluid.n()) + " x " + std::to_string(fluid.n()));
  if (parsed.precision != fluid.precision())
    throw CheckpointError("checkpoint " + path + " stores " + lbm::precision_name(parsed.precision) +
                          " populations, this scene asks for fluid.precision: " +
                          lbm::precision_name(fluid.precision()) +
                          "; resume with the precision the run was written with");
  const std::size_t spheres = simulation.spheres() ? simulation.spheres()->spheres().size() : 0;
  if (parsed.particles.bodies.size() != spheres)
    throw CheckpointError("checkpoint " + path + " holds " +
                          std::to_string(parsed.particles.bodies.size()) +
                          " spheres, this scene has " + std::to_string(spheres));
  if (const auto problem = restored_sphere_problem(parsed.particles, simulation))
    throw CheckpointError("checkpoint " + path + " is corrupt: " + *problem);
  // This rank's planes of every row of every direction.
  const std::size_t rows = std::size_t(fluid.n()) * fluid.n();
  PipeSimulationState state;
  state.particles = std::move(parsed.particles);
  state.populations.reserve(lbm::D3Q19::kQ * rows * slab.planes);
  for (std::size_t i = 0; i < lbm::D3Q19::kQ; ++i)
    for (std::size_t row = 0; row < rows; ++row) {
      const auto from = parsed.populations.begin() +
                        static_cast<std::ptrdiff_t>((i * rows + row) * slab.global_planes + slab.first);
      state.populations.insert(state.populations.end(), from, from + slab.planes);
    }
  state.step_count = parsed.meta.step_count;
  state.body_acceleration = parsed.body_acceleration;
  state.drive_integral = parsed.drive_integral;
  state.drive_acceleration = parsed.drive_acceleration;
  state.last_bulk_velocity = parsed.last_bulk_velocity;
  const lbm::PipeMixingLengthModel* model = simulation.wall_model();
  const std::size_t bins = model ? std::size_t(model->bins()) : 0;
  if (parsed.wall_model_velocity.size() != bins)
    throw CheckpointError("checkpoint " + path + " holds " +
                          std::to_string(parsed.wall_model_velocity.size()) +
                          " near-wall model velocities, this scene's model (fluid.wall_model) has " +
                          std::to_string(bins) + " radial bins");
  state.wall_model_velocity = std::move(parsed.wall_model_velocity);
  try {
    simulation.restore_state(std::move(state));
  } catch (const std::invalid_argument& e) {
    throw CheckpointError("checkpoint " + path + " cannot be restored: " + e.what());
  }
  return parsed.meta;
}

}  // namespace pf::sim
