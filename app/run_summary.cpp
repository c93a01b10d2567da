// summary.json contents (see run_summary.hpp).
#include "app/run_summary.hpp"

#include "app/scene_json.hpp"

#include <fmt/format.h>

namespace pf::app {

const char* status_name(RunStatus s) {
  switch (s) {
    case RunStatus::kCompleted: return "completed";
    case RunStatus::kInterrupted: return "interrupted";
    default: return "failed";
  }
}

void print_particle_results(const nlohmann::json& summary) {
  if (summary["particles"].empty()) return;
  fmt::print(stderr, "particles: mean v_x {:.4f} m/s, stable v_x {:.4f} m/s, {} saltated\n",
             summary["mean_particle_vx_m_s"].get<double>(),
             summary["stable_particle_vx_m_s"].get<double>(),
             summary["saltation_count"].get<int>());
}

void mark_failed(const std::exception& e, RunStatus& status, std::string& error, int& exit_code) {
  status = RunStatus::kFailed;
  error = e.what();
  exit_code = 1;
  fmt::print(stderr, "\nerror: {}\n", error);
}

namespace {

// The particle results of a run with disks (2D) or spheres (3D), the same keys for both.
template <class Particle>
void add_particle_results(nlohmann::json& j, std::span<const Particle> particles,
                          const diag::SaltationTracker& saltation,
                          const diag::ParticleStatistics& stats, int dem_substeps) {
  nlohmann::json list = nlohmann::json::array();
  const auto& salt = saltation.records();
  const auto mean = stats.per_particle_mean_vx_m_s();
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const diag::SaltationRecord& r = salt[k];
    list.push_back({{"id", particles[k].id},
                    {"diameter_m", 2 * particles[k].radius_m},
                    {"saltated", r.saltated},
                    {"saltation_order", r.order},
                    {"first_saltation_time_s", r.saltated ? nlohmann::json(r.first_saltation_time_s)
                                                          : nlohmann::json(nullptr)},
                    {"max_lift_m", r.max_lift_m},
                    {"mean_vx_m_s", k < mean.size() ? mean[k] : 0.0},
                    {"final_vx_m_s", particles[k].velocity_m_s.x()}});
  }
  j["dem_substeps_per_step"] = dem_substeps;
  j["particles"] = list;
  j["saltation_count"] = saltation.saltation_count();
  j["saltation_threshold_diameters"] = saltation.threshold_diameters();
  j["mean_particle_vx_m_s"] = stats.mean_vx_m_s_overall();
  const diag::StableVelocity stable = stats.stable_velocity();
  j["stable_particle_vx_m_s"] = stable.value_m_s;
  j["stable_velocity_rule"] = {{"window", "last 20% of the output samples"},
                               {"drift_bound", 0.05},
                               {"drift_fraction", stable.drift_fraction},
                               {"steady", stable.steady}};
}

}  // namespace

namespace {

// What every run's summary holds: status, scene, timing, the phases and the last flow sample.
nlohmann::json summary_head(const Scene& scene, RunStatus status, const std::string& error,
                            long steps, double sim_time_s, double wall_s, double cells,
                            long frames, const sim::PhaseTimers& timers,
                            const sim::FlowSample& flow) {
  nlohmann::json j;
  j["pipeflow_version"] = "0.1.0";
  j["status"] = status_name(status);
  if (!error.empty()) j["error"] = error;
  j["scene"] = scene_to_json(scene);
  j["scene_file"] = scene.file;
  j["steps"] = steps;
  j["sim_time_s"] = sim_time_s;
  j["wall_time_s"] = wall_s;
  j["mlups"] = wall_s > 0 ? 1e-6 * steps * cells / wall_s : 0.0;
  j["frames"] = frames;
  nlohmann::json phases;
  for (int p = 0; p < static_cast<int>(sim::Phase::kCount); ++p)
    phases[std::string(sim::kPhaseNames[p])] = timers.seconds(static_cast<sim::Phase>(p));
  j["phase_wall_time_s"] = phases;
  j["flow"] = {{"time_s", flow.time_s},
               {"bulk_velocity_m_s", flow.bulk_velocity_m_s},
               {"max_velocity_m_s", flow.max_velocity_m_s},
               {"kinetic_energy_J", flow.kinetic_energy_J},
               {"mass_kg", flow.mass_kg}};
  return j;
}

}  // namespace

nlohmann::json pipe_run_summary(const Scene& scene, sim::PipeSimulation& simulation, double wall_s,
                                RunStatus status, const std::string& error,
                                const sim::FlowSample& flow, long frames) {
  const lbm::PipeFluidSolver& fluid = simulation.fluid();
  // MLUPS of the cells the kernel updates: the fluid cells.
  nlohmann::json j = summary_head(scene, status, error, simulation.step_count(),
                                  simulation.time_s(), wall_s,
                                  static_cast<double>(fluid.global_fluid_cells()), frames,
                                  simulation.timers(), flow);
  j["lattice"] = {{"velocity_set", "D3Q19"},
                  {"nx", fluid.slab().global_planes},
                  {"ny", fluid.n()},
                  {"nz", fluid.n()},
                  {"fluid_cells", fluid.global_fluid_cells()},
                  {"ranks", fluid.communicator().ranks()},
                  {"wall_links", fluid.wall_links().size()},
                  {"tau0", fluid.collision().tau0}};
  const dem::SphereSystem* spheres = simulation.spheres();
  add_particle_results(j, spheres ? spheres->spheres() : std::span<const dem::Sphere>{},
                       simulation.saltation(), simulation.particle_statistics(),
                       simulation.dem_substeps());
  return j;
}

nlohmann::json run_summary(const Scene& scene, sim::Simulation& simulation, double wall_s,
                           RunStatus status, const std::string& error,
                           const sim::FlowSample& flow, long frames) {
  nlohmann::json j = summary_head(scene, status, error, simulation.step_count(),
                                  simulation.time_s(), wall_s,
                                  static_cast<double>(simulation.nx()) * simulation.ny(), frames,
                                  simulation.timers(), flow);
  j["lattice"] = {{"nx", simulation.nx()},
                  {"ny", simulation.ny()},
                  {"tau0", simulation.fluid().collision().tau0}};
  const dem::DemSystem* dem = simulation.particles();
  add_particle_results(j, dem ? dem->disks() : std::span<const dem::Disk>{}, simulation.saltation(),
                       simulation.particle_statistics(), simulation.dem_substeps());
  return j;
}

}  // namespace pf::app
