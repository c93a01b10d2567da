// Float32 storage in the 3D pipe (docs/method.md section 9, "Float32 storage"):
// the D3Q19 lattice stores f_i - w_i in float32 (FluidX3D's shift, Lehmann et
// al. 2022, as the 2D lattice does) and the kernel computes in float64: it
// widens each stored value (adding w_i back), streams, applies the Bouzidi
// wall with its mass correction, collides, and rounds once when it stores.
// The references are the float64 solver's own results, so the tolerances are
// zero: a float32 step must be the float64 step of the widened state with each
// population rounded once to float32 as f_i - w_i.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "engine/lbm/pipe_fluid_solver.hpp"
#include "tests/engine/lbm/pipe_test_flows.hpp"

namespace pf::lbm {
namespace {

PipeFluidSolver perturbed_pipe(PopulationPrecision precision) {
  PipeLatticeParameters lattice;
  lattice.nx = 7;
  lattice.diameter = 10.6;  // wall links at many q, under both of Bouzidi's rules
  lattice.precision = precision;
  CollisionParameters collision;
  collision.op = CollisionOperator::kRegularized;
  collision.tau0 = 0.52;
  collision.smagorinsky_constant = 0.14;
  PipeFluidSolver solver(lattice, collision);
  testing::initialize_perturbed_flow(solver, 11, 0.04, 0.01);
  solver.set_body_acceleration({3e-5, 1e-6, 0});
  return solver;
}

// stored_populations() as f_i - w_i rounded to float32 and widened back exactly.
std::vector<double> rounded_deviations(const std::vector<double>& populations, std::size_t cells) {
  std::vector<double> out(populations.size());
  for (std::size_t k = 0; k < populations.size(); ++k)
    out[k] = static_cast<float>(populations[k] - D3Q19::kWeight[k / cells]);
  return out;
}

std::vector<double> widened(const std::vector<double>& deviations, std::size_t cells) {
  std::vector<double> out(deviations.size());
  for (std::size_t k = 0; k < deviations.size(); ++k)
    out[k] = deviations[k] + D3Q19::kWeight[k / cells];
  return out;
}

std::size_t differing(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  std::size_t count = 0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) count += a[k] != b[k];
  return count;
}

TEST(PipeFloat32Storage, StoresTheEquilibriumAsItsFloat32DeviationFromRest) {
  PipeFluidSolver f64 = perturbed_pipe(PopulationPrecision::kFloat64);
  PipeFluidSolver f32 = perturbed_pipe(PopulationPrecision::kFloat32);
  EXPECT_EQ(f32.precision(), PopulationPrecision::kFloat32);
  const std::vector<double> stored = f32.stored_populations();
  EXPECT_EQ(differing(stored, rounded_deviations(f64.stored_populations(), f32.cells())), 0u);
  // Solid cells rest at f_i = w_i: a stored 0.
  for (int i = 0; i < D3Q19::kQ; ++i) EXPECT_EQ(stored[i * f32.cells()], 0.0) << i;
}

TEST(PipeFloat32Storage, AStepIsTheFloat64StepOfTheWidenedStateRoundedOnce) {
  PipeFluidSolver f32 = perturbed_pipe(PopulationPrecision::kFloat32);
  for (int s = 0; s < 5; ++s) f32.step();  // a state the float32 rounding has shaped
  const std::size_t cells = f32.cells();
  PipeFluidSolver f64 = perturbed_pipe(PopulationPrecision::kFloat64);
  f64.restore_stored_populations(widened(f32.stored_populations(), cells));
  for (int s = 0; s < 3; ++s) {
    const PipeStepTotals t32 = f32.step(), t64 = f64.step();
    // The totals are sums of the collided moments, computed in float64 from the same values.
    EXPECT_EQ(t32.mass, t64.mass);
    EXPECT_EQ(t32.momentum[0], t64.momentum[0]);
    const std::vector<double> expected = rounded_deviations(f64.stored_populations(), cells);
    ASSERT_EQ(differing(f32.stored_populations(), expected), 0u) << "step " << s;
    f64.restore_stored_populations(widened(expected, cells));
  }
  PipeMacroscopic m32, m64;
  f32.compute_macroscopic(m32);
  f64.compute_macroscopic(m64);
  EXPECT_EQ(differing(m32.ux, m64.ux), 0u);
  EXPECT_EQ(differing(m32.rho, m64.rho), 0u);
}

TEST(PipeFloat32Storage, StoredStateRestoresBitForBit) {
  PipeFluidSolver a = perturbed_pipe(PopulationPrecision::kFloat32);
  for (int s = 0; s < 4; ++s) a.step();
  const std::vector<double> saved = a.stored_populations();
  for (double v : saved) ASSERT_EQ(static_cast<double>(static_cast<float>(v)), v) << "not a float32";
  PipeFluidSolver b = perturbed_pipe(PopulationPrecision::kFloat32);
  b.restore_stored_populations(saved);
  EXPECT_EQ(differing(saved, b.stored_populations()), 0u);
  a.step();
  b.step();
  EXPECT_EQ(differing(a.stored_populations(), b.stored_populations()), 0u);
}

TEST(PipeFloat32Storage, TheFloat64LatticeAccessorRefusesFloat32) {
  PipeFluidSolver f32 = perturbed_pipe(PopulationPrecision::kFloat32);
  EXPECT_THROW((void)f32.current(), std::logic_error);
  PipeFluidSolver f64 = perturbed_pipe(PopulationPrecision::kFloat64);
  EXPECT_EQ(f64.current().unpadded(), f64.stored_populations());
}

// The single-cell accessors of the 3D IMB: a cell reads as its stored values
// widened (f_i = stored + w_i under float32, the stored value under float64),
// and a write rounds once: written back unchanged, every stored bit stays;
// written as f_i + delta, the float32 cell holds float(f_i + delta - w_i).
// Reference: the storage rule itself; tolerance zero.
TEST(PipeFloat32Storage, CellAccessorsWidenAndRoundOnce) {
  for (const PopulationPrecision precision : {PopulationPrecision::kFloat64, PopulationPrecision::kFloat32}) {
    SCOPED_TRACE(precision_name(precision));
    PipeFluidSolver solver = perturbed_pipe(precision);
    solver.step();
    const std::vector<double> stored = solver.stored_populations();
    const std::size_t cells = solver.cells();
    const std::size_t cell = solver.index(3, 5, 5);
    double f[D3Q19::kQ];
    solver.cell_populations(cell, f);
    for (int i = 0; i < D3Q19::kQ; ++i) {
      const double expected = precision == PopulationPrecision::kFloat32
                                  ? stored[i * cells + cell] + D3Q19::kWeight[i]
                                  : stored[i * cells + cell];
      EXPECT_EQ(f[i], expected) << i;
    }
    solver.set_cell_populations(cell, f);
    EXPECT_EQ(differing(solver.stored_populations(), stored), 0u);
    constexpr double kDelta = 1e-5;
    for (double& v : f) v += kDelta;
    solver.set_cell_populations(cell, f);
    const std::vector<double> changed = solver.stored_populations();
    for (int i = 0; i < D3Q19::kQ; ++i) {
      const double expected = precision == PopulationPrecision::kFloat32
                                  ? static_cast<double>(static_cast<float>(f[i] - D3Q19::kWeight[i]))
                                  : f[i];
      EXPECT_EQ(changed[i * cells + cell], expected) << i;
    }
  }
}

}  // namespace
}  // namespace pf::lbm
