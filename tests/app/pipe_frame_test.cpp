// The 3D pipe's spheres in its pictures (app/frame_adapter.hpp): on the
// vertical mid-plane each sphere is drawn whole where it projects, in the
// plane's frame (rows from the pipe's lowest cell, z across from the axis),
// coloured by its saltation order; the volume's particles are in the lattice's
// frame and go to a .vtp beside each .vti.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/frame_adapter.hpp"
#include "engine/sim/pipe_simulation.hpp"
#include "engine/sim/pipe_spheres.hpp"
#include "render/colour_map.hpp"
#include "render/frame_renderer.hpp"
#include "render/vtk_data_writer.hpp"

namespace pf::app {
namespace {

constexpr double kDx = 1e-3;

// 16 cells across (so the pipe's lowest point is one cell above the lattice's
// bottom), 24 along, still water; sphere 0 rests on the bottom on the
// mid-plane, sphere 1 floats 2 mm in front of it, further downstream.
sim::SimulationConfig two_sphere_pipe() {
  sim::SimulationConfig c;
  c.geometry = sim::Geometry::kPipe3d;
  c.pipe.length_m = 0.024;
  c.pipe.diameter_m = 0.016;
  c.lattice.dx_m = kDx;
  c.lattice.dt_s = 1e-3;
  c.fluid.viscosity_m2_s = 1e-4;
  c.fluid.smagorinsky_constant = 0;
  c.fluid.wall_model = lbm::WallModel::kNone;
  c.initial_flow.velocity_m_s = 0;
  c.initial_flow.perturbation = 0;
  c.particles.layout = sim::ParticleLayout::kExplicit;
  c.particles.density_kg_m3 = 2650;
  sim::DiskSpec resting;
  resting.x_m = 0.006;
  resting.y_m = 0.003;
  resting.diameter_m = 0.006;
  sim::DiskSpec in_front = resting;
  in_front.x_m = 0.018;
  in_front.y_m = 0.006;
  in_front.z_m = 0.002;
  c.particles.disks = {resting, in_front};
  return c;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(PipeFrame, SpheresAreDrawnOnTheMidPlaneInItsFrame) {
  const sim::SimulationConfig config = two_sphere_pipe();
  sim::PipeSimulation simulation(config);
  FrameAdapter adapter("spheres");
  const render::FrameData& frame = adapter.frame(simulation, simulation.whole_macroscopic());
  ASSERT_EQ(frame.particles.size(), 2u);
  const auto spheres = simulation.spheres()->spheres();
  for (std::size_t k = 0; k < 2; ++k) {
    const render::ParticleGlyph& g = frame.particles[k];
    EXPECT_EQ(g.id, spheres[k].id);
    EXPECT_DOUBLE_EQ(g.radius_m, 0.003);  // whole, not the cut
    EXPECT_DOUBLE_EQ(g.x_m, spheres[k].position_m.x());
  }
  // Its lowest point 3 mm (half a diameter) up, the floating sphere counts as saltated at the
  // start, the first to: the two are drawn in different colours.
  EXPECT_EQ(frame.particles[0].saltation_order, 0);
  EXPECT_EQ(frame.particles[1].saltation_order, 1);
  // The plane's row 0 is the pipe's lowest cell (D = 16 dx): the resting sphere touches the
  // frame's bottom edge, its lowest point at the pipe bottom, and lies in the plane; its
  // neighbour is 2 mm in front of it, its lowest point 3 mm up.
  EXPECT_NEAR(frame.particles[0].y_m - frame.particles[0].radius_m, 0.0, 1e-12);
  EXPECT_NEAR(frame.particles[0].z_m, 0.0, 1e-12);
  EXPECT_NEAR(frame.particles[1].z_m, 0.002, 1e-12);
  EXPECT_NEAR(frame.particles[1].lift_m, 0.003, 1e-12);
  EXPECT_NEAR(frame.particles[1].y_m - frame.particles[1].radius_m, 0.003, 1e-12);

  // Drawn in its saltation colour at its centre (the renderer's own test does this for 2D).
  render::FrameRenderer renderer;
  const render::Image image = renderer.render(frame);
  for (const render::ParticleGlyph& g : frame.particles) {
    const auto pixel = renderer.to_pixel(g.x_m, g.y_m);
    const std::uint8_t* c = image.pixel(int(std::lround(pixel[0])), int(std::lround(pixel[1])));
    const render::Rgb expected = render::saltation_colour(g.saltation_order);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(int(c[i]), int(std::lround(255 * expected[i]))) << g.id;
  }
}

TEST(PipeFrame, VolumeParticlesAreInTheLatticeFrameAndWrittenAsVtp) {
  sim::PipeSimulation simulation(two_sphere_pipe());
  FrameAdapter adapter("spheres");
  const render::VolumeData& volume = adapter.volume(simulation, simulation.whole_macroscopic());
  ASSERT_EQ(volume.particles.size(), 2u);
  const auto spheres = simulation.spheres()->spheres();
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_DOUBLE_EQ(volume.particles[k].x_m, spheres[k].position_m.x());
    EXPECT_DOUBLE_EQ(volume.particles[k].y_m, spheres[k].position_m.y());
    EXPECT_DOUBLE_EQ(volume.particles[k].z_m, spheres[k].position_m.z());
  }
  // 18 cells across: the axis at z = 9 dx, the pipe's bottom at y = dx.
  EXPECT_NEAR(volume.particles[1].z_m, 0.009 + 0.002, 1e-12);
  EXPECT_NEAR(volume.particles[0].y_m, 0.001 + 0.003, 1e-12);

  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "pipeflow_pipe_frame_vtp";
  std::filesystem::remove_all(dir);
  render::VolumeSeriesWriter writer(dir, "spheres");
  writer.write(volume);
  const std::string vtp = read_text(dir / "spheres_volume_particles_000000.vtp");
  EXPECT_NE(vtp.find("NumberOfPoints=\"2\""), std::string::npos) << vtp.substr(0, 400);
  const std::string pvd = read_text(writer.pvd_path());
  EXPECT_NE(pvd.find("part=\"1\" file=\"spheres_volume_particles_000000.vtp\""), std::string::npos)
      << pvd;
  std::filesystem::remove_all(dir);
}

TEST(PipeFrame, FluidOnlyVolumeWritesNoParticleFile) {
  sim::SimulationConfig config = two_sphere_pipe();
  config.particles.disks.clear();
  config.particles.layout = sim::ParticleLayout::kBedRow;
  config.particles.count = 0;
  sim::PipeSimulation simulation(config);
  FrameAdapter adapter("water");
  EXPECT_TRUE(adapter.frame(simulation, simulation.whole_macroscopic()).particles.empty());
  const render::VolumeData& volume = adapter.volume(simulation, simulation.whole_macroscopic());
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "pipeflow_pipe_frame_water";
  std::filesystem::remove_all(dir);
  render::VolumeSeriesWriter writer(dir, "water");
  writer.write(volume);
  EXPECT_FALSE(std::filesystem::exists(dir / "water_volume_particles_000000.vtp"));
  EXPECT_EQ(read_text(writer.pvd_path()).find("part=\"1\""), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pf::app
