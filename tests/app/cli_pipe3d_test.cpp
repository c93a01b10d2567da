// `pipeflow check` and `pipeflow run` of a 3D pipe scene (geometry: pipe3d):
// the run writes flow.csv and summary.json with the D3Q19 lattice's size;
// check states the memory a scene needs and refuses one that would not fit
// (the bytes are 19 + 4 doubles per lattice cell under the default AA
// streaming, 2 x 19 + 4 under fluid.streaming: pull, and floats for the
// populations under fluid.precision: float32: pipe_simulation.hpp),
// what pipe3d does not carry is refused with the key named, spheres write
// the particle outputs of 2D disks, and frames follow output.frame_interval_s.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "render/image.hpp"
#include "tests/app/cli_runner.hpp"
#include "tests/app/small_pipe3d_scene.hpp"

namespace pf::app {
namespace {

using testing::read_text;
using testing::run_pipeflow;
using testing::write_temp_file;
using testing::kSmallPipe;

TEST(CliPipe3d, RunWritesFlowCsvAndSummary) {
  const std::string scene = write_temp_file("small_pipe3d.yaml", kSmallPipe);
  const std::string out = scene + ".run";
  const auto r = run_pipeflow("run " + scene + " --quiet --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto summary = nlohmann::json::parse(read_text(out + "/summary.json"));
  EXPECT_EQ(summary["status"], "completed");
  EXPECT_EQ(summary["scene"]["geometry"], "pipe3d");
  EXPECT_EQ(summary["lattice"]["velocity_set"], "D3Q19");
  EXPECT_EQ(summary["lattice"]["nx"], 10);
  EXPECT_EQ(summary["lattice"]["ny"], 10);
  EXPECT_EQ(summary["steps"], 20);
  EXPECT_GT(summary["flow"]["bulk_velocity_m_s"].get<double>(), 0.0);
  EXPECT_EQ(testing::count_lines(out + "/flow.csv"), 6);  // t = 0, 0.5, 1, 1.5, 2 ms and the header
}

TEST(CliPipe3d, VtkOutputHoldsTheWholePipe) {
  const std::string scene = write_temp_file("vtk_pipe3d.yaml", kSmallPipe);
  const std::string out = scene + ".run";
  const auto r = run_pipeflow("run " + scene + " --quiet --set output.vtk=true --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string vti = read_text(out + "/vtk/small-pipe3d_volume_000004.vti");
  // A 10 x 10 x 10 cell image: WholeExtent counts points, 0..10 on each axis.
  EXPECT_NE(vti.find("WholeExtent=\"0 10 0 10 0 10\""), std::string::npos) << vti.substr(0, 400);
  EXPECT_NE(read_text(out + "/vtk/small-pipe3d_volume.pvd").find("small-pipe3d_volume_000004.vti"),
            std::string::npos);
}

TEST(CliPipe3d, PerspectiveViewAddsItsStripToEveryFrame) {
  const std::string scene = write_temp_file("perspective_pipe3d.yaml", kSmallPipe);
  const std::string out = scene + ".run";
  const auto r = run_pipeflow("run " + scene +
                              " --quiet --set output.png_frames=true --set output.width=600"
                              " --set output.height=120 --set output.perspective_view=true"
                              " --set output.perspective_height=100 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const render::Image frame = render::read_png(out + "/frames/frame_000004.png");
  EXPECT_EQ(frame.width, 600);
  EXPECT_EQ(frame.height, 220);
}

// output.frame_interval_s in 3D: the mid-plane frames, their VTK files and the whole field's
// .vti every 1 ms (steps 0, 10, 20), the CSV rows every 0.5 ms.
TEST(CliPipe3d, FramesAndVolumesFollowTheFrameInterval) {
  const std::string scene = write_temp_file("frames_pipe3d.yaml", kSmallPipe);
  const std::string out = scene + ".run";
  std::filesystem::remove_all(out);
  const auto r = run_pipeflow("run " + scene +
                              " --quiet --set output.png_frames=true --set output.vtk=true"
                              " --set output.width=200 --set output.height=40"
                              " --set output.frame_interval_s=0.001 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(testing::count_lines(out + "/flow.csv"), 6);  // t = 0, 0.5, 1, 1.5, 2 ms and the header
  for (const char* file : {"/frames/frame_000002.png", "/vtk/small-pipe3d_fluid_000002.vti",
                           "/vtk/small-pipe3d_volume_000002.vti"})
    EXPECT_TRUE(std::filesystem::exists(out + file)) << file;
  for (const char* file : {"/frames/frame_000003.png", "/vtk/small-pipe3d_fluid_000003.vti",
                           "/vtk/small-pipe3d_volume_000003.vti"})
    EXPECT_FALSE(std::filesystem::exists(out + file)) << file;
  EXPECT_EQ(nlohmann::json::parse(read_text(out + "/summary.json"))["frames"], 3);
}

TEST(CliPipe3d, CheckStatesTheMemoryNeeded) {
  const std::string scene = write_temp_file("check_pipe3d.yaml", kSmallPipe);
  const auto r = run_pipeflow("check " + scene);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // 10^3 cells x 23 doubles x 8 bytes: one lattice (AA, the default).
  EXPECT_NE(r.output.find("10 x 10 x 10 D3Q19 lattice"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("184000 bytes"), std::string::npos) << r.output;
  // 10^3 cells x 42 doubles x 8 bytes: the pull kernel's two lattices.
  const auto pull = run_pipeflow("check " + scene + " --set fluid.streaming=pull");
  ASSERT_EQ(pull.exit_code, 0) << pull.output;
  EXPECT_NE(pull.output.find("336000 bytes"), std::string::npos) << pull.output;
}

TEST(CliPipe3d, CheckRefusesALatticeThatDoesNotFitInMemory) {
  // dx = 20 um: 1000 x 802 x 802 cells need 1.18e11 bytes, beyond the machines this runs
  // on; dt is lowered with dx so that only the memory is wrong.
  const std::string scene = write_temp_file("huge_pipe3d.yaml", kSmallPipe);
  const auto r = run_pipeflow("check " + scene + " --set lattice.dx_m=2e-5 --set lattice.dt_s=1e-6");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("lattice: dx_m = 2e-05 gives a 1000 x 802 x 802 D3Q19 lattice"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("118349536000 bytes"), std::string::npos) << r.output;
}

// Float32 storage halves the populations' bytes: 10^3 cells x (19 x 4 + 4 x 8) bytes. A
// water-only run takes it, and so does a scene with spheres.
TEST(CliPipe3d, TakesFloat32Storage) {
  const std::string scene = write_temp_file("float32_pipe3d.yaml", kSmallPipe);
  const auto check = run_pipeflow("check " + scene + " --set fluid.precision=float32");
  ASSERT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("108000 bytes"), std::string::npos) << check.output;
  const std::string out = scene + ".run";
  const auto run = run_pipeflow("run " + scene + " --quiet --set fluid.precision=float32 --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(nlohmann::json::parse(read_text(out + "/summary.json"))["status"], "completed");
  const std::string spheres = write_temp_file("float32_spheres_pipe3d.yaml", testing::kSmallPipeWithSpheres);
  const auto with_spheres = run_pipeflow("check " + spheres + " --set fluid.precision=float32");
  EXPECT_EQ(with_spheres.exit_code, 0) << with_spheres.output;
}

TEST(CliPipe3d, TakesTheWallModel) {
  const std::string scene = write_temp_file("wall_model_pipe3d.yaml", kSmallPipe);
  const auto r = run_pipeflow("check " + scene + " --set fluid.wall_model=mixing_length");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// Spheres in the 3D pipe write what 2D disks write: particles.csv (the 2D columns, y from
// the pipe's bottom, then z_m, vz_m_s, fz_N and the other spin components) and summary.json's
// particle and saltation results, in the keys sweeps and studies read.
TEST(CliPipe3d, RunWithSpheresWritesTheParticleOutputs) {
  const std::string scene = write_temp_file("spheres_pipe3d.yaml", testing::kSmallPipeWithSpheres);
  const std::string out = scene + ".run";
  const auto r = run_pipeflow("run " + scene + " --quiet --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = read_text(out + "/particles.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "time_s,id,x_m,y_m,vx_m_s,vy_m_s,omega_rad_s,fx_N,fy_N,lift_m,saltated,z_m,vz_m_s,"
            "fz_N,omega_x_rad_s,omega_y_rad_s");
  EXPECT_EQ(testing::count_lines(out + "/particles.csv"), 1 + 5 * 2);  // 5 samples of 2 spheres
  EXPECT_NE(csv.find("\n0,1,0.004,0.004,"), std::string::npos) << csv.substr(0, 400);
  const auto summary = nlohmann::json::parse(read_text(out + "/summary.json"));
  ASSERT_EQ(summary["particles"].size(), 2u);
  EXPECT_EQ(summary["particles"][1]["id"], 2);
  EXPECT_DOUBLE_EQ(summary["particles"][1]["diameter_m"].get<double>(), 0.008);
  EXPECT_EQ(summary["saltation_count"], 0);
  EXPECT_GT(summary["dem_substeps_per_step"].get<int>(), 1);
  // Carried downstream by the pumped flow from rest.
  EXPECT_GT(summary["mean_particle_vx_m_s"].get<double>(), 0.0);
  EXPECT_TRUE(summary.contains("stable_particle_vx_m_s"));
}

// A sweep of a sphere scene reads the 3D summaries as the 2D ones: lighter spheres are
// carried faster (reference: the drag is the same, the inertia less; no tolerance, an order).
TEST(CliPipe3d, SweepOfASphereSceneWritesItsParticleResults) {
  const std::string scene = write_temp_file("sweep_spheres_pipe3d.yaml", testing::kSmallPipeWithSpheres);
  const std::string out = scene + ".sweep";
  const auto r = run_pipeflow("sweep " + scene +
                              " --vary particles.density_kg_m3=2000,2650 --jobs 2 --quiet --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream csv(read_text(out + "/sweep.csv"));
  std::string header, light, heavy;
  std::getline(csv, header);
  std::getline(csv, light);
  std::getline(csv, heavy);
  const auto column = [](const std::string& row, int k) {
    std::istringstream cells(row);
    std::string cell;
    for (int i = 0; i <= k; ++i) std::getline(cells, cell, ',');
    return cell;
  };
  ASSERT_EQ(column(header, 6), "mean_particle_vx_m_s");
  EXPECT_EQ(column(light, 2), "completed");
  EXPECT_GT(std::stod(column(light, 6)), std::stod(column(heavy, 6)));
  EXPECT_GT(std::stod(column(heavy, 6)), 0.0);
}

TEST(CliPipe3d, TheLabSceneInThreeDimensionsPassesCheck) {
  const auto r = run_pipeflow(std::string("check ") + PIPEFLOW_SOURCE_DIR + "/scenes/pipe3d-lab.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("250 x 52 x 52 D3Q19 lattice"), std::string::npos) << r.output;
}

TEST(CliPipe3d, CheckRefusesASphereThroughTheWallWithItsKey) {
  const std::string scene = write_temp_file("wall_sphere_pipe3d.yaml", kSmallPipe);
  const auto r = run_pipeflow(
      "check " + scene +
      " --set 'particles={layout: list, diameter_m: 0.008, disks: [{x_m: 0.01, y_m: 0.004, "
      "diameter_m: 0.008, z_m: 0.005}]}'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("particles: sphere 1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cuts the pipe wall"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace pf::app
