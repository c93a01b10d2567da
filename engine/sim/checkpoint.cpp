// Checkpoint writing, verification and restore (see checkpoint.hpp for the layout).
#include "engine/sim/checkpoint.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <optional>
#include <sstream>
#include <type_traits>
#include <utility>
#include <vector>

#include "engine/sim/diagnostics_sections.hpp"

namespace pf::sim {

namespace {

using namespace checkpoint_io;
constexpr Tag kMagic = {'P', 'F', 'C', 'K'};
constexpr Tag kParticlesTag = {'P', 'A', 'R', 'T'};
constexpr Tag kBedSettlingTag = {'B', 'E', 'D', 'S'};
constexpr Tag kTracedPositionsTag = {'T', 'R', 'C', 'E'};
constexpr std::size_t kTracedPositionBytes = 2 * 8;

// Bytes per stored element (the layout in checkpoint.hpp).
constexpr std::size_t kDiskBytes = 4 + 17 * 8;
constexpr std::size_t kHistoryBytes = 2 * 4 + 2 * 8;
constexpr std::size_t kLoadBytes = 3 * 8;
constexpr std::size_t kFluidHeadBytes = 3 * 4 + 2 * 8 + 8;

// ---- writing -------------------------------------------------------------------------------

std::string meta_section(const CheckpointMeta& meta, const Simulation& simulation) {
  ByteBuffer b;
  b.put_string(meta.scene_hash);
  b.put(static_cast<std::int64_t>(simulation.step_count()));
  b.put(simulation.time_s());
  b.put(static_cast<std::int32_t>(simulation.nx()));
  b.put(static_cast<std::int32_t>(simulation.ny()));
  const dem::DemSystem* dem = simulation.particles();
  b.put(static_cast<std::uint64_t>(dem ? dem->disks().size() : 0));
  return b.bytes();
}

std::string particles_section(const Simulation& simulation) {
  const dem::DemSystem& dem = *simulation.particles();
  ByteBuffer b;
  b.put(dem.time_s());
  b.put(static_cast<std::int32_t>(simulation.dem_substeps()));
  b.put(static_cast<std::uint64_t>(dem.disks().size()));
  for (const dem::Disk& d : dem.disks()) {
    b.put(static_cast<std::int32_t>(d.id));
    b.put_vector(d.position_m);
    b.put_vector(d.velocity_m_s);
    b.put(d.angle_rad);
    b.put(d.omega_rad_s);
    b.put(d.radius_m);
    b.put(d.thickness_m);
    b.put(d.mass_kg);
    b.put(d.inertia_kg_m2);
    b.put_vector(d.hydro_force_N);
    b.put(d.hydro_torque_N_m);
    b.put_vector(d.contact_force_N);
    b.put(d.contact_torque_N_m);
  }
  const auto entries = dem.history().entries();
  b.put(static_cast<std::uint64_t>(entries.size()));
  for (const dem::ContactHistoryEntry& e : entries) {
    b.put(static_cast<std::int32_t>(e.key.first_id));
    b.put(static_cast<std::int32_t>(e.key.second_id));
    b.put(e.tangential_spring_m);
    b.put(e.rolling_spring_torque_N_m);
  }
  const auto& loads = simulation.last_loads();
  b.put(static_cast<std::uint64_t>(loads.size()));
  for (const imb::BodyLoad& l : loads) {
    b.put(l.fx);
    b.put(l.fy);
    b.put(l.torque);
  }
  return b.bytes();
}

void write_all(HashingWriter& out, const Simulation& simulation, const CheckpointMeta& meta) {
  out.section(kMetaTag, meta_section(meta, simulation));
  out.section(kApplicationTag, meta.application);

  const lbm::FluidSolver& fluid = simulation.fluid();
  std::vector<double> reordered;  // only where the lattice is not in that layout (AA, odd step)
  const std::span<const double> populations = fluid.stored_populations(reordered);
  ByteBuffer fluid_head;
  fluid_head.put(static_cast<std::int32_t>(fluid.nx()));
  fluid_head.put(static_cast<std::int32_t>(fluid.ny()));
  fluid_head.put(static_cast<std::int32_t>(fluid.precision()));
  fluid_head.put(fluid.body_acceleration_x());
  fluid_head.put(fluid.body_acceleration_y());
  fluid_head.put(static_cast<std::uint64_t>(populations.size()));
  // The populations go straight from the solver's memory where they can.
  out.section(kFluidTag, fluid_head.bytes(), populations.data(),
              populations.size() * sizeof(double));

  ByteBuffer drive;
  drive.put(simulation.drive().integral());
  drive.put(simulation.drive().acceleration());
  drive.put(simulation.last_bulk_velocity());
  const auto row_tau = simulation.fluid().row_relaxation();
  drive.put_doubles(std::vector<double>(row_tau.begin(), row_tau.end()));
  out.section(kDriveTag, drive.bytes());

  if (simulation.has_particles()) out.section(kParticlesTag, particles_section(simulation));
  out.section(kSaltationTag, saltation_section(simulation.saltation().records()));
  out.section(kStatisticsTag, statistics_section(simulation.particle_statistics()));
  if (simulation.has_particles()) {
    ByteBuffer traced;
    const std::vector<imb::TracedPosition> positions = simulation.coupling().traced_positions();
    traced.put(static_cast<std::uint64_t>(positions.size()));
    for (const imb::TracedPosition& p : positions) {
      traced.put(p.x);
      traced.put(p.y);
    }
    out.section(kTracedPositionsTag, traced.bytes());
  }
  if (const auto& settling = simulation.bed_settling()) {
    ByteBuffer bed;
    bed.put(settling->settling_time_s);
    bed.put(settling->max_speed_m_s);
    bed.put(static_cast<std::uint8_t>(settling->at_rest ? 1 : 0));
    out.section(kBedSettlingTag, bed.bytes());
  }
}

// ---- reading -------------------------------------------------------------------------------

struct ParsedCheckpoint {
  CheckpointMeta meta;
  SimulationState state;
  int fluid_nx = 0;
  int fluid_ny = 0;
  bool has_particles = false;
};

void parse_meta(Cursor& c, CheckpointMeta& meta) {
  meta.scene_hash = c.get_string();
  meta.step_count = static_cast<long>(c.get<std::int64_t>());
  meta.time_s = c.get<double>();
  meta.nx = c.get<std::int32_t>();
  meta.ny = c.get<std::int32_t>();
  meta.particle_count = static_cast<std::size_t>(c.get<std::uint64_t>());
}

void parse_particles(Cursor& c, DiskRunState& s) {
  s.dem_time_s = c.get<double>();
  s.dem_substeps = c.get<std::int32_t>();
  s.bodies.resize(c.get_count(kDiskBytes));
  for (dem::Disk& d : s.bodies) {
    d.id = c.get<std::int32_t>();
    d.position_m = c.get_vector();
    d.velocity_m_s = c.get_vector();
    d.angle_rad = c.get<double>();
    d.omega_rad_s = c.get<double>();
    d.radius_m = c.get<double>();
    d.thickness_m = c.get<double>();
    d.mass_kg = c.get<double>();
    d.inertia_kg_m2 = c.get<double>();
    d.hydro_force_N = c.get_vector();
    d.hydro_torque_N_m = c.get<double>();
    d.contact_force_N = c.get_vector();
    d.contact_torque_N_m = c.get<double>();
  }
  s.contact_history.resize(c.get_count(kHistoryBytes));
  for (dem::ContactHistoryEntry& e : s.contact_history) {
    e.key.first_id = c.get<std::int32_t>();
    e.key.second_id = c.get<std::int32_t>();
    e.tangential_spring_m = c.get<double>();
    e.rolling_spring_torque_N_m = c.get<double>();
  }
  s.loads.resize(c.get_count(kLoadBytes));
  for (imb::BodyLoad& l : s.loads) {
    l.fx = c.get<double>();
    l.fy = c.get<double>();
    l.torque = c.get<double>();
  }
  if (!s.loads.empty() && s.loads.size() != s.bodies.size())
    c.corrupt(std::to_string(s.loads.size()) + " loads for " + std::to_string(s.bodies.size()) +
              " disks");
}

// The fluid section: the head through a Cursor, the populations straight into the state.
void parse_fluid(HashingReader& in, std::uint64_t length, ParsedCheckpoint& out) {
  const std::string context = "checkpoint " + in.path() + " section FLUI";
  if (length < kFluidHeadBytes) throw CheckpointError(context + " is corrupt: it is too short");
  const std::string head = in.read_string(kFluidHeadBytes, "section FLUI");
  Cursor c(head, context);
  out.fluid_nx = c.get<std::int32_t>();
  out.fluid_ny = c.get<std::int32_t>();
  const auto precision = c.get<std::int32_t>();
  if (precision != static_cast<std::int32_t>(lbm::PopulationPrecision::kFloat64) &&
      precision != static_cast<std::int32_t>(lbm::PopulationPrecision::kFloat32))
    throw CheckpointError(context + " is corrupt: unknown population precision " +
                          std::to_string(precision));
  out.state.precision = static_cast<lbm::PopulationPrecision>(precision);
  out.state.body_acceleration_x = c.get<double>();
  out.state.body_acceleration_y = c.get<double>();
  const std::uint64_t n = c.get<std::uint64_t>();
  if (n != (length - kFluidHeadBytes) / sizeof(double) ||
      (length - kFluidHeadBytes) % sizeof(double) != 0)
    throw CheckpointError(context + " is corrupt: " + std::to_string(n) +
                          " populations in a section of " + std::to_string(length) + " bytes");
  if (n > in.remaining() / sizeof(double)) in.truncated("section FLUI");
  out.state.populations.resize(static_cast<std::size_t>(n));
  in.read(out.state.populations.data(), static_cast<std::size_t>(n) * sizeof(double),
          "section FLUI");
}

// Reads the whole file, verifying magic, version, section structure and checksum. With
// meta_only the engine-state sections are hashed and skipped.
ParsedCheckpoint parse_checkpoint(const std::string& path, bool meta_only) {
  HashingReader in(path);
  ParsedCheckpoint out;
  out.meta.format_version = kCheckpointFormatVersion;
  const auto read_section = [&](const Tag& tag, std::uint64_t length, HashingReader&) {
    const std::string name = "section " + tag_text(tag);
    const std::string context = "checkpoint " + path + " " + name;
    if (tag == kFluidTag && !meta_only) {
      parse_fluid(in, length, out);
      return;
    }
    const std::optional<std::string> bytes = section_bytes(in, tag, length, meta_only);
    if (!bytes) return;
    if (tag == kApplicationTag) {
      out.meta.application = *bytes;
      return;
    }
    Cursor c(*bytes, context);
    if (tag == kMetaTag) {
      parse_meta(c, out.meta);
    } else if (tag == kDriveTag) {
      out.state.drive_integral = c.get<double>();
      out.state.drive_acceleration = c.get<double>();
      out.state.last_bulk_velocity = c.get<double>();
      out.state.row_relaxation = c.get_doubles();
    } else if (tag == kParticlesTag) {
      parse_particles(c, out.state.particles);
      out.has_particles = true;
    } else if (tag == kSaltationTag) {
      out.state.particles.saltation = parse_saltation(c);
    } else if (tag == kStatisticsTag) {
      out.state.particles.statistics = parse_statistics(c);
    } else if (tag == kTracedPositionsTag) {
      out.state.traced_positions.resize(c.get_count(kTracedPositionBytes));
      for (imb::TracedPosition& p : out.state.traced_positions) {
        p.x = c.get<double>();
        p.y = c.get<double>();
      }
    } else if (tag == kBedSettlingTag) {
      BedSettlingReport& bed = out.state.bed_settling.emplace();
      bed.settling_time_s = c.get<double>();
      bed.max_speed_m_s = c.get<double>();
      const auto at_rest = c.get<std::uint8_t>();
      if (at_rest > 1) c.corrupt("at_rest is neither 0 nor 1");
      bed.at_rest = at_rest == 1;
    } else {
      c.corrupt("unknown section");
    }
    c.expect_end();
  };
  const std::vector<Tag> seen =
      read_checkpoint_sections(in, kMagic, kCheckpointFormatVersion, read_section);

  // Every section this version writes must be there (PART only with particles).
  std::vector<Tag> required = {kMetaTag,  kApplicationTag, kFluidTag,
                               kDriveTag, kSaltationTag,   kStatisticsTag};
  if (out.meta.particle_count > 0) required.push_back(kParticlesTag);
  require_sections(path, seen, required);
  if (meta_only) return out;

  const auto inconsistent = [&path](const std::string& why) {
    throw CheckpointError("checkpoint " + path + " is corrupt: " + why);
  };
  if (out.fluid_nx != out.meta.nx || out.fluid_ny != out.meta.ny)
    inconsistent("the fluid section's lattice differs from the header's");
  if (out.meta.nx <= 0 || out.meta.ny <= 0 ||
      out.state.populations.size() != static_cast<std::size_t>(lbm::kQ) *
                                          static_cast<std::size_t>(out.meta.nx) *
                                          static_cast<std::size_t>(out.meta.ny))
    inconsistent("the fluid populations do not fill the lattice");
  if (out.state.row_relaxation.size() != static_cast<std::size_t>(out.meta.ny))
    inconsistent("the drive section's per-row relaxation times do not match the lattice's rows");
  for (double tau : out.state.row_relaxation) {
    if (!(tau > 0.5)) inconsistent("a per-row relaxation time is not above 1/2");
  }
  if (out.has_particles != (out.meta.particle_count > 0) ||
      out.state.particles.bodies.size() != out.meta.particle_count)
    inconsistent("the particle section does not hold the header's particle count");
  out.state.step_count = out.meta.step_count;
  return out;
}

// A checkpoint of this scene holds the scene's own bodies (ids, sizes and masses never change
// in a run) at finite positions inside the pipe, with finite velocities and forces. The checksum
// guards against accidents, not against a file written to do harm: a disk at 1e252 m would reach
// the coupling's float-to-int cell indices (found by fuzz/checkpoint_fuzzer.cpp).
std::optional<std::string> restored_disk_problem(const SimulationState& state,
                                                 const Simulation& simulation) {
  if (!simulation.particles()) return std::nullopt;
  const auto scene_disks = simulation.particles()->disks();
  const dem::Domain& domain = simulation.particles()->parameters().domain;
  for (std::size_t k = 0; k < state.particles.bodies.size() && k < scene_disks.size(); ++k) {
    const dem::Disk& d = state.particles.bodies[k];
    const dem::Disk& scene = scene_disks[k];
    const std::string name = "disk " + std::to_string(k + 1);
    if (d.id != scene.id || d.radius_m != scene.radius_m || d.thickness_m != scene.thickness_m ||
        d.mass_kg != scene.mass_kg || d.inertia_kg_m2 != scene.inertia_kg_m2)
      return name + " is not the scene's (its id, size or mass differ)";
    const bool finite = d.position_m.allFinite() && d.velocity_m_s.allFinite() &&
                        std::isfinite(d.angle_rad) && std::isfinite(d.omega_rad_s) &&
                        d.hydro_force_N.allFinite() && std::isfinite(d.hydro_torque_N_m) &&
                        d.contact_force_N.allFinite() && std::isfinite(d.contact_torque_N_m);
    if (!finite) return name + " has a position, velocity or force that is not finite";
    const double x = d.position_m.x(), y = d.position_m.y();
    if (x < 0.0 || x >= domain.length_m || y < -d.radius_m || y > domain.height_m + d.radius_m)
      return name + " lies outside the pipe";
  }
  const bool populations_finite = std::all_of(state.populations.begin(), state.populations.end(),
                                              [](double f) { return std::isfinite(f); });
  if (!populations_finite) return "the fluid populations are not all finite";
  return std::nullopt;
}

}  // namespace

void write_checkpoint(const std::string& path, const Simulation& simulation,
                      const CheckpointMeta& meta) {
  write_checkpoint_file(path, kMagic, kCheckpointFormatVersion,
                        [&](HashingWriter& out) { write_all(out, simulation, meta); });
}

CheckpointMeta read_checkpoint_meta(const std::string& path) {
  return parse_checkpoint(path, true).meta;
}

CheckpointMeta restore_checkpoint(const std::string& path, Simulation& simulation,
                                  const CheckpointMeta& expected) {
  ParsedCheckpoint parsed = parse_checkpoint(path, false);
  const CheckpointMeta& meta = parsed.meta;
  if (meta.scene_hash != expected.scene_hash) {
    throw CheckpointError("checkpoint " + path + " was written by scene hash " + meta.scene_hash +
                          ", this scene is " + expected.scene_hash);
  }
  if (meta.nx != simulation.nx() || meta.ny != simulation.ny()) {
    std::ostringstream msg;
    msg << "checkpoint " << path << " holds a " << meta.nx << " x " << meta.ny
        << " lattice, this scene has " << simulation.nx() << " x " << simulation.ny();
    throw CheckpointError(msg.str());
  }
  if (parsed.state.precision != simulation.fluid().precision()) {
    const auto name = [](lbm::PopulationPrecision p) {
      return p == lbm::PopulationPrecision::kFloat32 ? "float32" : "float64";
    };
    throw CheckpointError("checkpoint " + path + " stores " + name(parsed.state.precision) +
                          " populations, this scene asks for fluid.precision: " +
                          name(simulation.fluid().precision()) +
                          "; resume with the precision the run was written with");
  }
  const std::size_t particles = simulation.particles() ? simulation.particles()->disks().size() : 0;
  if (meta.particle_count != particles) {
    throw CheckpointError("checkpoint " + path + " holds " + std::to_string(meta.particle_count) +
                          " particles, this scene has " + std::to_string(particles));
  }
  if (const auto problem = restored_disk_problem(parsed.state, simulation))
    throw CheckpointError("checkpoint " + path + " is corrupt: " + *problem);
  try {
    simulation.restore_state(std::move(parsed.state));
  } catch (const std::invalid_argument& e) {
    throw CheckpointError("checkpoint " + path + " cannot be restored: " + e.what());
  }
  return parsed.meta;
}

}  // namespace pf::sim
