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

void mark_failed(const std::exception& e, RunStatus& status, std::string& error, int& exit_code) {
  status = RunStatus::kFailed;
  error = e.what();
  exit_code = 1;
  fmt::print(stderr, "\nerror: {}\n", error);
}

namespace {

nlohmann::json particle_summary(const sim::Simulation& simulation) {
  nlohmann::json list = nlohmann::json::array();
  const dem::DemSystem* dem = simulation.particles();
  if (!dem) return list;
  const auto disks = dem->disks();
  const auto& salt = simulation.saltation().records();
  const auto mean = simulation.particle_statistics().per_particle_mean_vx_m_s();
  for (std::size_t k = 0; k < disks.size(); ++k) {
    const diag::SaltationRecord& r = salt[k];
    list.push_back({{"id", disks[k].id},
                    {"diameter_m", 2 * disks[k].radius_m},
                    {"saltated", r.saltated},
                    {"saltation_order", r.order},
                    {"first_saltation_time_s", r.saltated ? nlohmann::json(r.first_saltation_time_s)
                                                          : nlohmann::json(nullptr)},
                    {"max_lift_m", r.max_lift_m},
                    {"mean_vx_m_s", k < mean.size() ? mean[k] : 0.0},
                    {"final_vx_m_s", disks[k].velocity_m_s.x()}});
  }
  return list;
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
  j["dem_substeps_per_step"] = simulation.dem_substeps();
  j["particles"] = particle_summary(simulation);
  j["saltation_count"] = simulation.saltation().saltation_count();
  j["saltation_threshold_diameters"] = simulation.saltation().threshold_diameters();
  const diag::ParticleStatistics& stats = simulation.particle_statistics();
  j["mean_particle_vx_m_s"] = stats.mean_vx_m_s_overall();
  const diag::StableVelocity stable = stats.stable_velocity();
  j["stable_particle_vx_m_s"] = stable.value_m_s;
  j["stable_velocity_rule"] = {{"window", "last 20% of the output samples"},
                               {"drift_bound", 0.05},
                               {"drift_fraction", stable.drift_fraction},
                               {"steady", stable.steady}};
  return j;
}

}  // namespace pf::app
