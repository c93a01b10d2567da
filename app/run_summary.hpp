// summary.json of a run: the scene echo, lattice, timing, flow and particle results.
#pragma once

#include <exception>
#include <nlohmann/json.hpp>
#include <string>

#include "app/scene.hpp"
#include "engine/sim/pipe_simulation.hpp"
#include "engine/sim/simulation.hpp"

namespace pf::app {

enum class RunStatus { kCompleted, kInterrupted, kFailed };
const char* status_name(RunStatus status);

// A run that threw: failed with exit code 1 and the message, printed on stderr.
void mark_failed(const std::exception& e, RunStatus& status, std::string& error, int& exit_code);

// The particle line of a run's closing report, from its summary (nothing without particles).
void print_particle_results(const nlohmann::json& summary);

nlohmann::json run_summary(const Scene& scene, sim::Simulation& simulation, double wall_s,
                           RunStatus status, const std::string& error,
                           const sim::FlowSample& flow, long frames);

// A 3D pipe run (geometry: pipe3d): the same keys, the spheres' results as the
// disks', with the D3Q19 lattice's size and MLUPS over its fluid cells.
nlohmann::json pipe_run_summary(const Scene& scene, sim::PipeSimulation& simulation, double wall_s,
                                RunStatus status, const std::string& error,
                                const sim::FlowSample& flow, long frames);

}  // namespace pf::app
