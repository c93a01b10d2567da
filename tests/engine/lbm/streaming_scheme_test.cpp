// The AA pattern (one lattice, Bailey et al. 2009) against the pull kernel
// (two lattices): the same arithmetic on the same values in another memory
// order, so every state agrees to round-off after odd and even step counts,
// with bounce-back, slip and periodic walls, Guo forcing, the wall stress,
// per-row relaxation, the LES and covered cells (the solid term).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <ostream>
#include <vector>

#include "engine/lbm/fluid_solver.hpp"
#include "engine/lbm/initial_profile.hpp"

namespace pf::lbm {
namespace {

// Round-off: populations are O(0.1) and both schemes evaluate the same
// expressions, so anything above a few ulps would be a streaming error (a
// population in the wrong slot is off by O(1e-3) in this perturbed flow).
constexpr double kRoundOff = 1e-12;

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

struct Case {
  const char* name;
  CollisionOperator op;
  double smagorinsky_constant;
  BoundaryY boundary;
  double accel_x, accel_y;
  bool wall_stress;
  bool per_row_tau;
};

FluidSolver make_solver(const Case& c, StreamingScheme scheme, int nx, int ny) {
  CollisionParameters p;
  p.op = c.op;
  p.tau0 = 0.53;
  p.smagorinsky_constant = c.smagorinsky_constant;
  FluidSolver solver(nx, ny, p, c.boundary, scheme);
  PowerLawProfile profile;
  profile.centreline_velocity = 0.05;
  profile.perturbation = 0.05;  // strong noise: every population differs from its neighbours'
  MacroscopicFields m;
  power_law_fields(profile, nx, ny, m);
  solver.initialize_equilibrium(m.rho, m.ux, m.uy);
  solver.set_body_acceleration(c.accel_x, c.accel_y);
  if (c.per_row_tau) {
    std::vector<double> tau(ny);
    for (int y = 0; y < ny; ++y) tau[y] = 0.52 + 0.01 * y;
    solver.set_row_relaxation(tau);
  }
  return solver;
}

// Rows of the wall stress from the solver's own streamed velocity, as the
// wall model sets them every step (a function of the state each reads).
void apply_wall_stress(FluidSolver& solver) {
  std::vector<double> bottom, top;
  solver.streamed_row_velocity_x(0, bottom);
  solver.streamed_row_velocity_x(solver.ny() - 1, top);
  for (double& u : bottom) u *= -1e-2;
  for (double& u : top) u *= -1e-2;
  solver.set_wall_acceleration(bottom, top);
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class StreamingScheme_ : public ::testing::TestWithParam<Case> {};

TEST_P(StreamingScheme_, AaEqualsPullAfterOddAndEvenStepCounts) {
  const Case& c = GetParam();
  const int nx = 23, ny = 11;
  FluidSolver pull = make_solver(c, StreamingScheme::kPull, nx, ny);
  FluidSolver aa = make_solver(c, StreamingScheme::kAa, nx, ny);
  // A moving solid across the periodic seam and one against the bottom wall:
  // the kernel blends them in both schemes and both places.
  std::vector<std::uint32_t> covered;
  for (int y = 0; y < 3; ++y)
    for (int x : {0, 1, 2, 20, 21, 22}) covered.push_back(static_cast<std::uint32_t>(y * nx + x));
  for (int x = 8; x < 13; ++x) covered.push_back(static_cast<std::uint32_t>(5 * nx + x));
  std::sort(covered.begin(), covered.end());
  for (FluidSolver* s : {&pull, &aa}) {
    s->set_covered_cells(covered);
    for (std::size_t k = 0; k < covered.size(); ++k) {
      s->covered().solid_fraction()[k] = k % 3 == 0 ? 1.0 : 0.1 * static_cast<double>(k % 10);
      s->covered().solid_velocity_x()[k] = 0.01;
      s->covered().solid_velocity_y()[k] = -0.005 * static_cast<double>(k % 2);
    }
  }
  for (int step = 1; step <= 40; ++step) {
    if (c.wall_stress) {
      apply_wall_stress(pull);
      apply_wall_stress(aa);
    }
    const FluidStepTotals tp = pull.stream_collide();
    const FluidStepTotals ta = aa.stream_collide();
    EXPECT_NEAR(tp.mass, ta.mass, kRoundOff * nx * ny);
    EXPECT_NEAR(tp.momentum_x, ta.momentum_x, kRoundOff * nx * ny);
    // The momentum the solid term gave the fluid in each covered cell.
    for (std::size_t k = 0; k < covered.size(); ++k) {
      EXPECT_NEAR(pull.covered().gained_x()[k], aa.covered().gained_x()[k], kRoundOff)
          << "step " << step << " cell " << covered[k];
      EXPECT_NEAR(pull.covered().gained_y()[k], aa.covered().gained_y()[k], kRoundOff)
          << "step " << step << " cell " << covered[k];
    }
    pull.finish_step();
    aa.finish_step();
    ASSERT_LT(max_difference(pull.post_collision_populations(), aa.post_collision_populations()),
              kRoundOff)
        << c.name << ", after step " << step;
    MacroscopicFields mp, ma;
    pull.compute_macroscopic(mp);
    aa.compute_macroscopic(ma);
    ASSERT_LT(max_difference(mp.ux, ma.ux), kRoundOff) << "after step " << step;
    ASSERT_LT(max_difference(mp.rho, ma.rho), kRoundOff) << "after step " << step;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Streaming, StreamingScheme_,
    ::testing::Values(Case{"BgkBounceBack", CollisionOperator::kBgk, 0, BoundaryY::kWalls, 0, 0, false, false},
                      Case{"BgkPeriodicForced", CollisionOperator::kBgk, 0, BoundaryY::kPeriodic, 1e-5, -2e-5, false, false},
                      Case{"RegularizedLesBounceBackForced", CollisionOperator::kRegularized, 0.14, BoundaryY::kWalls, 1e-5, 0, false, true},
                      Case{"RegularizedLesSlipWallStress", CollisionOperator::kRegularized, 0.14, BoundaryY::kSlipWalls, 1e-5, 0, true, true},
                      Case{"BgkLesSlipWallStress", CollisionOperator::kBgk, 0.14, BoundaryY::kSlipWalls, 0, 0, true, false}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

// A state restored from the pull kernel's layout after an odd AA step count
// continues the run as if it had not been interrupted.
TEST(StreamingScheme, AaRestoredAfterAnOddStepCountContinuesTheRun) {
  const Case c{"", CollisionOperator::kRegularized, 0.14, BoundaryY::kSlipWalls, 1e-5, 0, true, false};
  FluidSolver straight = make_solver(c, StreamingScheme::kAa, 17, 9);
  FluidSolver resumed = make_solver(c, StreamingScheme::kAa, 17, 9);
  for (int s = 0; s < 7; ++s) {
    apply_wall_stress(straight);
    straight.step();
  }
  resumed.restore_post_collision_populations(straight.post_collision_populations());
  for (int s = 0; s < 6; ++s) {
    apply_wall_stress(straight);
    apply_wall_stress(resumed);
    straight.step();
    resumed.step();
  }
  EXPECT_LT(max_difference(straight.post_collision_populations(), resumed.post_collision_populations()),
            kRoundOff);
}

}  // namespace
}  // namespace pf::lbm
