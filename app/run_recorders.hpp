// The CSV recorders of a run: flow.csv and particles.csv, one row (or one row
// per particle) each output interval, and for a bed layout bed.csv and bed_profile.csv.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "app/csv_writer.hpp"
#include "engine/sim/pipe_simulation.hpp"
#include "engine/sim/simulation.hpp"

namespace pf::app {

class FlowRecorder {
 public:
  FlowRecorder(const std::string& path, bool append);
  void record(const sim::FlowSample& sample);
  const sim::FlowSample& last() const { return last_; }
  long bytes() const { return csv_.bytes(); }

 private:
  CsvWriter csv_;
  sim::FlowSample last_;
};

// time_s, id, x_m, y_m, vx_m_s, vy_m_s, omega_rad_s, fx_N, fy_N, lift_m, saltated; y from the
// pipe's bottom, omega about z (the 2D disk's spin). A 3D pipe's spheres add z_m (across from
// the vertical mid-plane), vz_m_s, fz_N, omega_x_rad_s and omega_y_rad_s after these.
class ParticleRecorder {
 public:
  ParticleRecorder(const std::string& path, bool append, bool spheres = false);
  void record(const sim::Simulation& simulation);
  void record(const sim::PipeSimulation& simulation);
  long bytes() const { return csv_.bytes(); }

 private:
  // One particle's row in SI units (2D: z parts 0).
  struct Row {
    int id = 0;
    Eigen::Vector3d position_m, velocity_m_s, omega_rad_s, force_N;
    double lift_m = 0;
    bool saltated = false;
  };
  void write(double time_s, const Row& row);

  CsvWriter csv_;
  bool spheres_;
};

// bed.csv: time_s, transport_beads_s, transport_kg_s, transport_m2_s, saltating_fraction,
// surface_height_m, porosity, mean_vx_m_s, pressure_gradient_Pa_m, bed_shear_Pa, shields_number;
// bed_profile.csv: time_s, bottom_m, top_m, beads, mean_vx_m_s (the bead velocity in layers of
// half the largest diameter, empty layers left out).
class BedRecorder {
 public:
  // A resumed run reads back the rows it keeps (after the files were cut back to the
  // checkpoint), so that the summary averages the whole run.
  BedRecorder(const std::string& directory, bool append);
  void record(const sim::Simulation& simulation, const sim::FlowSample& flow);
  long bed_bytes() const { return bed_.bytes(); }
  long profile_bytes() const { return profile_.bytes(); }
  // Means over the second half of the rows (the first half is the bed's start-up), and the
  // bed as the flow found it.
  nlohmann::json summary(const sim::Simulation& simulation) const;

 private:
  CsvWriter bed_;
  CsvWriter profile_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace pf::app
