// Stability at the study's real parameters (study_stability.hpp has the run and the bound):
// the default operator at the study's three velocities, and the study's BGK + LES at the C_s it
// needs at 3 m/s (measured table in README). Without the perturbation the flow stays
// one-dimensional and every operator passes, which would prove nothing. The same cases under
// float32 storage are in stability_float32_long_test.cpp.
#include "tests/engine/lbm/study_stability.hpp"

namespace pf::lbm {
namespace {

using testing::StabilityCase;

class SlowStudyStability : public ::testing::TestWithParam<StabilityCase> {};

TEST_P(SlowStudyStability, HoldsWithinFivePercentOfTheInitialPeak) {
  testing::expect_stable(GetParam());
}

const sim::FluidConfig kDefault{};
INSTANTIATE_TEST_SUITE_P(
    StudyVelocities, SlowStudyStability,
    ::testing::Values(StabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 1.0},
                      StabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 2.0},
                      StabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 3.0},
                      StabilityCase{CollisionOperator::kBgk, 0.2, 3.0}),
    testing::stability_case_name);

}  // namespace
}  // namespace pf::lbm
