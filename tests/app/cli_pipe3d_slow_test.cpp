// `mpirun -np 2 pipeflow run` and `pipeflow resume` of a 3D pipe scene (slow
// label: a few runs and MPI starts, 3-10 s each on a loaded 2-core machine and
// more under the sanitizers; the same bit-identities are checked in the quick
// set without MPI by tests/engine/sim/pipe_decomposition_test.cpp and
// pipe_checkpoint_test.cpp).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/app/cli_runner.hpp"
#include "tests/app/small_pipe3d_scene.hpp"

namespace pf::app {
namespace {

using testing::kSmallPipe;
using testing::read_text;
using testing::run_pipeflow;
using testing::write_temp_file;

// `mpirun -np 2 pipeflow run` splits the pipe's 10 planes over two ranks (5 +
// 5) and rank 0 writes the outputs: they must be those of the one-process run,
// byte for byte. Reference: the one-process run; tolerance zero. The .vti
// files hold the fields as doubles, so equal files are equal fields; the
// scene is perturbed and pumped, so that the bulk-velocity reduction and the
// halo exchange both shape the result. `extra` adds settings, and the summary
// must name the storage `precision` they ask for.
void expect_two_ranks_write_the_same_outputs(const std::string& name, const std::string& extra,
                                             const std::string& precision) {
  const std::string scene = write_temp_file(name + ".yaml", kSmallPipe);
  const std::string one = scene + ".one", two = scene + ".two";
  const std::string settings = " --quiet --set initial_flow.perturbation=0.05 --set output.vtk=true "
                               "--set run.threads=1" + extra;
  std::filesystem::remove_all(one);
  std::filesystem::remove_all(two);
  const auto r = run_pipeflow("run " + scene + settings + " --out " + one);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string mpirun = "mpirun --allow-run-as-root --oversubscribe -np 2 " + testing::pipeflow_binary();
  const std::string command = mpirun + " run " + scene + settings + " --out " + two + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const auto summary = nlohmann::json::parse(read_text(two + "/summary.json"));
  EXPECT_EQ(summary["lattice"]["ranks"], 2);
  EXPECT_EQ(summary["lattice"]["nx"], 10);
  EXPECT_EQ(summary["scene"]["fluid"]["precision"], precision);
  for (const std::string file : {"flow.csv", "vtk/small-pipe3d_volume_000004.vti",
                                 "vtk/small-pipe3d_fluid_000004.vti"}) {
    const std::string a = read_text(one + "/" + file), b = read_text(two + "/" + file);
    EXPECT_FALSE(a.empty()) << file;
    EXPECT_TRUE(a == b) << file << " differs between 1 and 2 ranks";
  }
}

TEST(CliPipe3d, MpirunTwoRanksWritesTheSameOutputs) {
  expect_two_ranks_write_the_same_outputs("mpi_pipe3d", "", "float64");
}

// The same under float32 storage: the ghost planes carry the stored floats.
TEST(CliPipe3d, MpirunTwoRanksWritesTheSameOutputsUnderFloat32Storage) {
  expect_two_ranks_write_the_same_outputs("mpi_pipe3d_float32", " --set fluid.precision=float32",
                                          "float32");
}

// A run on 2 ranks stopped by SIGINT leaves a checkpoint that one process
// resumes to the end: flow.csv is then the uninterrupted one-process run's, byte
// for byte (reference: that run; tolerance zero).
TEST(CliPipe3d, RunInterruptedOnTwoRanksResumesOnOneToTheSameFlowCsv) {
  const std::string scene = write_temp_file("resume_pipe3d.yaml", kSmallPipe);
  const std::string straight = scene + ".straight", stopped = scene + ".stopped";
  // 30 000 steps (a few seconds), so that the interrupt after the first rows always comes
  // mid-run: with 3000 the run could end before mpirun passed the signal on.
  const std::string settings =
      " --quiet --set initial_flow.perturbation=0.05 --set run.threads=1 --set run.duration_s=3";
  std::filesystem::remove_all(straight);
  std::filesystem::remove_all(stopped);
  ASSERT_EQ(run_pipeflow("run " + scene + settings + " --out " + straight).exit_code, 0);
  const int stop = testing::run_and_interrupt(
      "mpirun",
      {"--allow-run-as-root", "--oversubscribe", "-np", "2", testing::pipeflow_binary(), "run",
       scene, "--quiet", "--set", "initial_flow.perturbation=0.05", "--set", "run.threads=1",
       "--set", "run.duration_s=3", "--out", stopped},
      stopped + "/flow.csv", 20);
  EXPECT_NE(stop, 0);
  ASSERT_TRUE(std::filesystem::exists(stopped + "/checkpoint.pfck"));
  EXPECT_EQ(nlohmann::json::parse(read_text(stopped + "/summary.json"))["status"], "interrupted");
  const auto resumed = run_pipeflow("resume " + stopped + " --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_TRUE(read_text(stopped + "/flow.csv") == read_text(straight + "/flow.csv"));
  const auto summary = nlohmann::json::parse(read_text(stopped + "/summary.json"));
  EXPECT_EQ(summary["status"], "completed");
  EXPECT_EQ(summary["steps"], 30000);
  EXPECT_FALSE(std::filesystem::exists(stopped + "/checkpoint.pfck"));
}

// With spheres: a run stopped by SIGINT resumes to the uninterrupted run's particles.csv,
// flow.csv and particle results, byte for byte (reference: that run; tolerance zero): the
// checkpoint carries the spheres, their springs, saltation and statistics.
TEST(CliPipe3d, RunWithSpheresInterruptedResumesToTheSameOutputs) {
  const std::string scene = write_temp_file("resume_spheres_pipe3d.yaml", testing::kSmallPipeWithSpheres);
  const std::string straight = scene + ".straight", stopped = scene + ".stopped";
  // 10 000 steps (about 7 s on one core), so that the interrupt after the first rows comes mid-run.
  const std::vector<std::string> settings = {"--quiet", "--set", "run.duration_s=1",
                                             "--set", "output.interval_s=0.01"};
  std::filesystem::remove_all(straight);
  std::filesystem::remove_all(stopped);
  std::string joined;
  for (const std::string& s : settings) joined += " " + s;
  ASSERT_EQ(run_pipeflow("run " + scene + joined + " --out " + straight).exit_code, 0);
  std::vector<std::string> arguments = {"run", scene, "--out", stopped};
  arguments.insert(arguments.end(), settings.begin(), settings.end());
  EXPECT_EQ(testing::run_and_interrupt(testing::pipeflow_binary(), arguments,
                                       stopped + "/particles.csv", 6),
            130);
  ASSERT_TRUE(std::filesystem::exists(stopped + "/checkpoint.pfck"));
  const auto resumed = run_pipeflow("resume " + stopped + " --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  for (const char* file : {"particles.csv", "flow.csv"})
    EXPECT_TRUE(read_text(stopped + "/" + file) == read_text(straight + "/" + file)) << file;
  const auto a = nlohmann::json::parse(read_text(stopped + "/summary.json"));
  const auto b = nlohmann::json::parse(read_text(straight + "/summary.json"));
  EXPECT_EQ(a["status"], "completed");
  for (const char* key : {"particles", "saltation_count", "mean_particle_vx_m_s",
                          "stable_particle_vx_m_s", "stable_velocity_rule"})
    EXPECT_EQ(a[key], b[key]) << key;
}

// A 2D scene under mpirun would be run whole by every rank, each writing the same files: it is
// refused with one line, and nothing is written.
TEST(CliPipe3d, MpirunOfAChannelSceneIsRefused) {
  const std::string scene =
      write_temp_file("mpi_channel.yaml", "pipe: {length_m: 0.06, diameter_m: 0.02}\n");
  const std::string out = scene + ".run";
  std::filesystem::remove_all(out);
  const std::string command = "mpirun --allow-run-as-root --oversubscribe -np 2 " +
                              testing::pipeflow_binary() + " run " + scene + " --quiet --out " +
                              out + " > " + scene + ".log 2>&1";
  EXPECT_NE(std::system(command.c_str()), 0) << command;
  const std::string log = read_text(scene + ".log");
  EXPECT_NE(log.find("a channel2d scene runs in one process"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(out + "/summary.json"));
}

}  // namespace
}  // namespace pf::app
