// flow.csv and particles.csv (see run_recorders.hpp).
#include "app/run_recorders.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "app/csv_table.hpp"
#include "engine/diag/bed_structure.hpp"
#include "engine/diag/bed_transport.hpp"
#include "engine/sim/pipe_spheres.hpp"

namespace pf::app {

FlowRecorder::FlowRecorder(const std::string& path, bool append)
    : csv_(path,
           {"time_s", "bulk_velocity_m_s", "max_velocity_m_s", "kinetic_energy_J", "mass_kg",
            "drive_acceleration_m_s2", "pressure_gradient_Pa_m", "drive_wall_shear_Pa",
            "model_wall_shear_Pa", "fluid_vx_at_bead_top_m_s"},
           append) {}

void FlowRecorder::record(const sim::FlowSample& s) {
  csv_.row({s.time_s, s.bulk_velocity_m_s, s.max_velocity_m_s, s.kinetic_energy_J, s.mass_kg,
            s.drive_acceleration_m_s2, s.pressure_gradient_Pa_m, s.drive_wall_shear_Pa,
            s.model_wall_shear_Pa, s.fluid_vx_at_bead_top_m_s});
  last_ = s;
}

namespace {

std::vector<std::string> particle_columns(bool spheres) {
  std::vector<std::string> columns = {"time_s", "id",     "x_m",         "y_m",
                                      "vx_m_s", "vy_m_s", "omega_rad_s", "fx_N",
                                      "fy_N",   "lift_m", "saltated"};
  if (spheres)
    columns.insert(columns.end(), {"z_m", "vz_m_s", "fz_N", "omega_x_rad_s", "omega_y_rad_s"});
  return columns;
}

}  // namespace

ParticleRecorder::ParticleRecorder(const std::string& path, bool append, bool spheres)
    : csv_(path, particle_columns(spheres), append), spheres_(spheres) {}

void ParticleRecorder::write(double time_s, const Row& r) {
  const auto g = [](double v) { return fmt::format("{:.9g}", v); };
  std::vector<std::string> cells = {
      g(time_s),          fmt::format("{}", r.id), g(r.position_m.x()), g(r.position_m.y()),
      g(r.velocity_m_s.x()), g(r.velocity_m_s.y()), g(r.omega_rad_s.z()), g(r.force_N.x()),
      g(r.force_N.y()),   g(r.lift_m),             r.saltated ? "1" : "0"};
  if (spheres_)
    cells.insert(cells.end(), {g(r.position_m.z()), g(r.velocity_m_s.z()), g(r.force_N.z()),
                               g(r.omega_rad_s.x()), g(r.omega_rad_s.y())});
  csv_.row_text(cells);
}

void ParticleRecorder::record(const sim::Simulation& simulation) {
  const dem::DemSystem* dem = simulation.particles();
  if (!dem) return;
  const UnitConverter& u = simulation.units();
  const auto disks = dem->disks();
  const auto& loads = simulation.last_loads();
  const auto& salt = simulation.saltation().records();
  for (std::size_t k = 0; k < disks.size(); ++k) {
    const dem::Disk& d = disks[k];
    Row row;
    row.id = d.id;
    row.position_m = {d.position_m.x(), d.position_m.y(), 0.0};
    row.velocity_m_s = {d.velocity_m_s.x(), d.velocity_m_s.y(), 0.0};
    row.omega_rad_s = {0.0, 0.0, d.omega_rad_s};
    row.force_N = k < loads.size() ? Eigen::Vector3d(u.force_to_si(loads[k].fx),
                                                     u.force_to_si(loads[k].fy), 0.0)
                                   : Eigen::Vector3d::Zero();
    row.lift_m = diag::SaltationTracker::lift_m(d);
    row.saltated = k < salt.size() && salt[k].saltated;
    write(simulation.time_s(), row);
  }
}

void ParticleRecorder::record(const sim::PipeSimulation& simulation) {
  const dem::SphereSystem* system = simulation.spheres();
  if (!system) return;
  const UnitConverter& u = simulation.units();
  // The scene's frame (particles.disks): y from the pipe's lowest point, z from the mid-plane.
  const Eigen::Vector3d origin(0.0, sim::pipe_bottom_y_m(simulation.config()),
                               system->parameters().domain.axis_yz_m.y());
  const auto spheres = system->spheres();
  const auto loads = simulation.last_loads();
  const auto& salt = simulation.saltation().records();
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const dem::Sphere& s = spheres[k];
    Row row;
    row.id = s.id;
    row.position_m = s.position_m - origin;
    row.velocity_m_s = s.velocity_m_s;
    row.omega_rad_s = s.omega_rad_s;
    row.force_N = Eigen::Vector3d::Zero();
    if (k < loads.size())
      for (int a = 0; a < 3; ++a) row.force_N[a] = u.force_to_si(loads[k].force[a]);
    row.lift_m = simulation.saltation().lift_m(s);
    row.saltated = k < salt.size() && salt[k].saltated;
    write(simulation.time_s(), row);
  }
}

namespace {

const std::vector<std::string> kBedColumns = {
    "time_s",           "transport_beads_s", "transport_kg_s", "transport_m2_s",
    "saltating_fraction", "surface_height_m", "porosity",       "mean_vx_m_s",
    "pressure_gradient_Pa_m", "bed_shear_Pa", "shields_number"};

double median_diameter_m(std::span<const dem::Disk> disks) {
  std::vector<double> d;
  d.reserve(disks.size());
  for (const dem::Disk& disk : disks) d.push_back(2.0 * disk.radius_m);
  if (d.empty()) return 0.0;
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

double largest_diameter_m(std::span<const dem::Disk> disks) {
  double largest = 0.0;
  for (const dem::Disk& disk : disks) largest = std::max(largest, 2.0 * disk.radius_m);
  return largest;
}

// Layers of a quarter of the smallest bead resolve the bed's surface (bed_structure.hpp).
double structure_layer_m(std::span<const dem::Disk> disks) {
  double smallest = 1e300;
  for (const dem::Disk& disk : disks) smallest = std::min(smallest, 2.0 * disk.radius_m);
  return 0.25 * smallest;
}

}  // namespace

BedRecorder::BedRecorder(const std::string& directory, bool append)
    : bed_(directory + "/bed.csv", kBedColumns, append),
      profile_(directory + "/bed_profile.csv",
               {"time_s", "bottom_m", "top_m", "beads", "mean_vx_m_s"}, append) {
  if (append) rows_ = read_csv_table(directory + "/bed.csv").rows;
}

void BedRecorder::record(const sim::Simulation& simulation, const sim::FlowSample& flow) {
  const dem::DemSystem* dem = simulation.particles();
  if (!dem) return;
  const auto disks = dem->disks();
  const dem::Domain& domain = dem->parameters().domain;
  const diag::BedStructure structure =
      diag::bed_structure(disks, domain.length_m, domain.height_m, structure_layer_m(disks));
  const diag::TransportRate rate = diag::transport_rate(disks, domain.length_m);
  double mean_vx = 0.0;
  for (const dem::Disk& d : disks) mean_vx += d.velocity_m_s.x() / static_cast<double>(disks.size());
  const double tau_b = diag::bed_shear_Pa(flow.pressure_gradient_Pa_m, domain.height_m,
                                          structure.surface_height_m, flow.top_wall_shear_Pa);
  const sim::SimulationConfig& c = simulation.config();
  const double g = std::hypot(c.gravity_m_s2[0], c.gravity_m_s2[1]);
  const double shields = diag::shields_number(tau_b, c.particles.density_kg_m3,
                                              c.fluid.density_kg_m3, g, median_diameter_m(disks));
  std::vector<double> row = {simulation.time_s(),
                             rate.beads_per_s,
                             rate.kg_per_s,
                             rate.area_m2_s,
                             diag::saltating_fraction(*dem, structure.surface_height_m),
                             structure.surface_height_m,
                             structure.porosity,
                             mean_vx,
                             flow.pressure_gradient_Pa_m,
                             tau_b,
                             shields};
  bed_.row(row);
  // Kept as bed.csv holds them: a resumed run reads the first part's rows back from it.
  for (double& value : row) value = as_written(value);
  rows_.push_back(std::move(row));
  for (const diag::VelocityLayer& layer :
       diag::bed_velocity_profile(disks, domain.height_m, 0.5 * largest_diameter_m(disks)))
    profile_.row({simulation.time_s(), layer.bottom_m, layer.top_m,
                  static_cast<double>(layer.disks), layer.mean_vx_m_s});
}

nlohmann::json BedRecorder::summary(const sim::Simulation& simulation) const {
  nlohmann::json j;
  const dem::DemSystem* dem = simulation.particles();
  if (dem) {
    j["beads"] = dem->disks().size();
    j["median_diameter_m"] = median_diameter_m(dem->disks());
  }
  if (const auto& settling = simulation.bed_settling()) {
    j["settling"] = {{"time_s", settling->settling_time_s},
                     {"max_speed_m_s", settling->max_speed_m_s},
                     {"at_rest", settling->at_rest}};
  }
  if (!rows_.empty()) {
    const std::vector<double>& first = rows_.front();
    j["initial"] = {{"surface_height_m", first[5]}, {"porosity", first[6]}};
  }
  const std::size_t from = rows_.size() / 2;
  nlohmann::json means;
  for (std::size_t column = 1; column < kBedColumns.size(); ++column) {
    double sum = 0.0;
    for (std::size_t k = from; k < rows_.size(); ++k) sum += rows_[k][column];
    const std::size_t n = rows_.size() - from;
    means[kBedColumns[column]] = n > 0 ? sum / static_cast<double>(n) : 0.0;
  }
  j["second_half_means"] = means;
  return j;
}

}  // namespace pf::app
