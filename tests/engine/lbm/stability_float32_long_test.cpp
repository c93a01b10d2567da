// The stability table's float32 column (fluid.precision: float32, issue 11): the same cases and
// bound as stability_slow_test.cpp (study_stability.hpp), about 90 s each, under the long label
// that CI leaves out (ctest -L long).
#include "tests/engine/lbm/study_stability.hpp"

namespace pf::lbm {
namespace {

using testing::StabilityCase;

class LongStudyStabilityFloat32 : public ::testing::TestWithParam<StabilityCase> {};

TEST_P(LongStudyStabilityFloat32, HoldsWithinFivePercentOfTheInitialPeak) {
  testing::expect_stable(GetParam());
}

const sim::FluidConfig kDefault{};
constexpr PopulationPrecision kFloat32 = PopulationPrecision::kFloat32;
INSTANTIATE_TEST_SUITE_P(
    StudyVelocities, LongStudyStabilityFloat32,
    ::testing::Values(StabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 1.0, kFloat32},
                      StabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 2.0, kFloat32},
                      StabilityCase{kDefault.collision, kDefault.smagorinsky_constant, 3.0, kFloat32},
                      StabilityCase{CollisionOperator::kBgk, 0.2, 3.0, kFloat32}),
    testing::stability_case_name);

}  // namespace
}  // namespace pf::lbm
