// `pipeflow check` (see check_command.hpp).
#include "app/check_command.hpp"

#include <fmt/format.h>

#include "app/drawing.hpp"
#include "app/scene_error.hpp"
#include "app/scene_loader.hpp"
#include "engine/sim/lattice_parameters.hpp"
#include "engine/sim/pipe_simulation.hpp"
#include "engine/sim/simulation.hpp"

namespace pf::app {

int check_command(const std::string& scene_path, const std::vector<std::string>& overrides) {
  try {
    std::vector<SceneOverride> parsed;
    for (const std::string& s : overrides) parsed.push_back(parse_override(s));
    const Scene scene = load_scene(scene_path, parsed);
    const sim::SimulationConfig& c = scene.simulation;
    if (c.geometry == sim::Geometry::kPipe3d) {
      const sim::PipeLatticeSize size = sim::pipe_lattice_size(c);
      fmt::print("{}: ok — scene '{}', 3D pipe: {} x {} x {} D3Q19 lattice ({:.1f} cells across), "
                 "tau0 = {:.6f}, {:.0f} steps, {:.0f} bytes ({:.2f} GiB) of memory\n",
                 scene_path, scene.name, size.nx, size.n, size.n, size.diameter,
                 sim::collision_parameters(c, sim::pipe_units(c)).tau0,
                 scene.run.duration_s / c.lattice.dt_s, size.bytes, size.bytes / (1 << 30));
      return 0;
    }
    const int nx = sim::fluid_cells_x(c);
    const int ny = sim::lattice_cells(c.pipe.diameter_m, c.lattice.dx_m);
    const double tau0 = 3.0 * c.fluid.viscosity_m2_s * c.lattice.dt_s /
                            (c.lattice.dx_m * c.lattice.dx_m) + 0.5;
    fmt::print("{}: ok — scene '{}', {} x {} lattice, tau0 = {:.6f}, {:.0f} steps\n", scene_path,
               scene.name, nx, ny, tau0, scene.run.duration_s / c.lattice.dt_s);
    if (!drawing_available())
      fmt::print(
          "{}: frames, video and VTK data are unavailable in this build (no renderer): a run "
          "writes only the CSVs and summary.json\n",
          scene_path);
    return 0;
  } catch (const SceneError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
}

}  // namespace pf::app
