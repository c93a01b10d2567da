// The 3D pipe's AA pattern (one lattice, Bailey et al. 2009; docs/method.md
// section 9) against its pull kernel (two lattices). Both evaluate the same
// expressions on the same float64 values in the same order - only the memory
// slots differ - so the tolerance is zero: after odd and even step counts the
// populations (stored_populations(), in the pull layout either way), the
// streamed moments, the streamed and collided populations the IMB reads and
// the step totals must be equal bit for bit (EXPECT_EQ on doubles). A
// population in a wrong slot would be off by O(1e-3) in this perturbed flow.
// Cases: Bouzidi walls with q on both sides of 1/2 and the mass correction,
// the LES, a Guo force, float64 and float32 storage; the staircase wall; the
// periodic box; the closed square box (end walls); the near-wall model's
// moving wall, per-row relaxation and radial bins; two threads; a restart at
// an odd step.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstddef>
#include <memory>
#include <ostream>
#include <vector>

#include "engine/lbm/pipe_fluid_solver.hpp"
#include "engine/lbm/pipe_wall_model.hpp"
#include "tests/engine/lbm/pipe_test_flows.hpp"

namespace pf::lbm {
namespace {

struct Case {
  const char* name;
  CrossSectionBoundary boundary;
  WallRule wall;
  bool closed_ends;
  double smagorinsky_constant;
  double accel_x;
  PopulationPrecision precision;
  bool wall_model;
};

std::ostream& operator<<(std::ostream& os, const Case& c) { return os << c.name; }

// Everything a reader outside the solver sees after a number of steps.
struct Observed {
  std::vector<double> populations;
  PipeMacroscopic fields;
  std::vector<double> streamed, collided;  // of every fluid cell
  std::vector<PipeStepTotals> totals;
  std::vector<double> bin_mass, bin_momentum_x;
};

class PipeAaRun {
 public:
  PipeAaRun(const Case& c, StreamingScheme streaming) {
    PipeLatticeParameters lattice;
    lattice.nx = 9;
    lattice.boundary = c.boundary;
    lattice.diameter = 9.4;  // an off-lattice circle: q on both sides of 1/2
    lattice.box_cells = 6;
    lattice.closed_ends = c.closed_ends;
    lattice.wall = c.wall;
    lattice.precision = c.precision;
    lattice.streaming = streaming;
    CollisionParameters collision;
    collision.tau0 = 0.56;
    collision.smagorinsky_constant = c.smagorinsky_constant;
    solver_ = std::make_unique<PipeFluidSolver>(lattice, collision);
    testing::initialize_perturbed_flow(*solver_, 11, 0.04, 0.01);
    solver_->set_body_acceleration({c.accel_x, 2e-6, 0});
    if (c.wall_model) {
      model_ = std::make_unique<PipeMixingLengthModel>(solver_->cross_section(), (0.56 - 0.5) / 3);
      solver_->set_radial_bins(model_->bin_of_cell(), model_->bins());
      std::vector<double> tau(std::size_t(solver_->n()) * solver_->n(), 0.56);
      for (std::size_t r = 0; r < tau.size(); ++r) tau[r] += 0.01 * double(r % 7);
      solver_->set_cell_relaxation(tau);
      solver_->set_wall_function(&model_->wall_function());
    }
  }
  PipeFluidSolver& solver() { return *solver_; }

  Observed run(int steps) {
    Observed o;
    for (int s = 0; s < steps; ++s) o.totals.push_back(solver_->step());
    o.populations = solver_->stored_populations();
    solver_->compute_macroscopic(o.fields);
    for (std::size_t cell = 0; cell < solver_->cells(); ++cell) {
      if (o.fields.rho[cell] == 0) continue;  // solid
      double f[D3Q19::kQ];
      solver_->streamed_populations(cell, f);
      o.streamed.insert(o.streamed.end(), f, f + D3Q19::kQ);
      solver_->cell_populations(cell, f);
      o.collided.insert(o.collided.end(), f, f + D3Q19::kQ);
    }
    o.bin_mass.assign(solver_->bin_mass().begin(), solver_->bin_mass().end());
    o.bin_momentum_x.assign(solver_->bin_momentum_x().begin(), solver_->bin_momentum_x().end());
    return o;
  }

 private:
  std::unique_ptr<PipeFluidSolver> solver_;
  std::unique_ptr<PipeMixingLengthModel> model_;
};

using testing::differing;

void expect_same_bits(const Observed& pull, const Observed& aa) {
  EXPECT_EQ(differing(pull.populations, aa.populations), 0u);
  EXPECT_EQ(differing(pull.fields.rho, aa.fields.rho), 0u);
  EXPECT_EQ(differing(pull.fields.ux, aa.fields.ux), 0u);
  EXPECT_EQ(differing(pull.fields.uz, aa.fields.uz), 0u);
  EXPECT_EQ(differing(pull.streamed, aa.streamed), 0u);
  EXPECT_EQ(differing(pull.collided, aa.collided), 0u);
  EXPECT_EQ(differing(pull.bin_mass, aa.bin_mass), 0u);
  EXPECT_EQ(differing(pull.bin_momentum_x, aa.bin_momentum_x), 0u);
  ASSERT_EQ(pull.totals.size(), aa.totals.size());
  for (std::size_t s = 0; s < pull.totals.size(); ++s) {
    EXPECT_EQ(pull.totals[s].mass, aa.totals[s].mass) << "step " << s;
    EXPECT_EQ(pull.totals[s].momentum[0], aa.totals[s].momentum[0]) << "step " << s;
    EXPECT_EQ(pull.totals[s].momentum[1], aa.totals[s].momentum[1]) << "step " << s;
    EXPECT_EQ(pull.totals[s].max_speed2, aa.totals[s].max_speed2) << "step " << s;
  }
}

class PipeAaStreaming : public ::testing::TestWithParam<Case> {};

TEST_P(PipeAaStreaming, AgreesWithPullBitForBitAfterOddAndEvenSteps) {
  for (const int steps : {1, 2, 5, 12}) {
    SCOPED_TRACE(steps);
    PipeAaRun pull(GetParam(), StreamingScheme::kPull), aa(GetParam(), StreamingScheme::kAa);
    const Observed p = pull.run(steps), a = aa.run(steps);
    EXPECT_EQ(aa.solver().streamed_in_place(), steps % 2 == 1);
    // The flow must have moved off its start, or equal bits would prove nothing.
    PipeAaRun start(GetParam(), StreamingScheme::kPull);
    EXPECT_NE(differing(p.populations, start.run(0).populations), 0u);
    expect_same_bits(p, a);
  }
}

TEST_P(PipeAaStreaming, ARestartAtAnOddStepContinuesBitForBit) {
  PipeAaRun straight(GetParam(), StreamingScheme::kAa);
  const Observed through = straight.run(8);
  PipeAaRun first(GetParam(), StreamingScheme::kAa), second(GetParam(), StreamingScheme::kAa);
  first.run(5);
  ASSERT_TRUE(first.solver().streamed_in_place());
  // A checkpoint stores the pull layout; the resumed run starts with a neighbour pass.
  second.solver().restore_stored_populations(first.solver().stored_populations());
  EXPECT_FALSE(second.solver().streamed_in_place());
  Observed resumed = second.run(3);
  resumed.totals.insert(resumed.totals.begin(), through.totals.begin(), through.totals.begin() + 5);
  expect_same_bits(through, resumed);
}

TEST_P(PipeAaStreaming, OneAndTwoThreadsAreBitIdentical) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const Observed one = PipeAaRun(GetParam(), StreamingScheme::kAa).run(7);
  omp_set_num_threads(2);
  const Observed two = PipeAaRun(GetParam(), StreamingScheme::kAa).run(7);
  omp_set_num_threads(before);
  expect_same_bits(one, two);
}

constexpr PopulationPrecision kF64 = PopulationPrecision::kFloat64;
constexpr PopulationPrecision kF32 = PopulationPrecision::kFloat32;
constexpr CrossSectionBoundary kRound = CrossSectionBoundary::kRoundPipe;

INSTANTIATE_TEST_SUITE_P(
    Cases, PipeAaStreaming,
    ::testing::Values(
        Case{"Bouzidi", kRound, WallRule::kInterpolated, false, 0.0, 0.0, kF64, false},
        Case{"BouzidiLesForce", kRound, WallRule::kInterpolated, false, 0.14, 1e-5, kF64, false},
        Case{"BouzidiLesForceFloat32", kRound, WallRule::kInterpolated, false, 0.14, 1e-5, kF32, false},
        Case{"Staircase", kRound, WallRule::kStaircase, false, 0.14, 1e-5, kF64, false},
        Case{"PeriodicBox", CrossSectionBoundary::kPeriodic, WallRule::kInterpolated, false, 0.14, 1e-5,
             kF64, false},
        Case{"ClosedSquareBox", CrossSectionBoundary::kSquareDuct, WallRule::kInterpolated, true, 0.14,
             1e-5, kF64, false},
        Case{"WallModel", kRound, WallRule::kInterpolated, false, 0.14, 1e-5, kF64, true},
        Case{"WallModelFloat32", kRound, WallRule::kInterpolated, false, 0.14, 1e-5, kF32, true}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

// Mass as the pull kernel keeps it (docs/method.md section 9: to round-off with
// the mass correction): 400 AA steps of the forced LES flow in the Bouzidi
// pipe, float64, within 1e-12 of the start (the pull kernel's conservation
// test allows 1e-10 over 10 000 steps). On one thread: on a busy machine two
// threads' barriers cost this small lattice seconds.
TEST(PipeAaStreamingMass, IsConservedToRoundOff) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  PipeAaRun aa(Case{"", kRound, WallRule::kInterpolated, false, 0.14, 1e-5, kF64, false},
               StreamingScheme::kAa);
  const Observed start = aa.run(1);
  const Observed end = aa.run(399);
  omp_set_num_threads(before);
  EXPECT_NEAR(end.totals.back().mass / start.totals.front().mass, 1.0, 1e-12);
}

}  // namespace
}  // namespace pf::lbm
