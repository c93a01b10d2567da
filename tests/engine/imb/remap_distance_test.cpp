// coupling.remap_distance_cells (ImbParameters::remap_distance, docs/method.md section 5): a body
// keeps its last trace's cells and fractions until it has moved that far. The single-disk check:
// a disk of radius 4 cells (an 8 mm bead at dx = 1 mm) translating at a constant speed through a
// periodic box of fluid, its drag history with the lag against the exact map's, at a bed bead's
// speeds. The lag is a position error of at most the distance, so the force error grows with it
// (asserted). At 0.05 cells: the mean drag within 1e-4 and the step-by-step force within 0.5% rms
// of the mean drag, a tenth of the exact run's own step-to-step fluctuation about its 51-step
// mean (about 4.5%: the box's sound waves and the cell crossings; printed, and asserted above
// 2%). A bed's shear is more sensitive (method.md): this check alone does not license a lag.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "engine/imb/imb_coupling.hpp"
#include "engine/lbm/fluid_solver.hpp"
#include "tests/engine/imb/quiescent_box.hpp"

namespace pf::imb {
namespace {

constexpr int kBoxCells = 48;
constexpr double kDiskRadius = 4.0;
constexpr int kDragSteps = 2000;
constexpr int kCompareFrom = 500;  // the start-up transient left out of the comparison

// fx on the disk at every step, moving at speed (cells/step) along x from x = 20.3.
std::vector<double> drag_history(double speed, double remap_distance) {
  lbm::FluidSolver fluid = testing::quiescent_periodic_square(kBoxCells, 0.8);
  ImbParameters ip;
  ip.remap_distance = remap_distance;
  ImbCoupling imb(kBoxCells, kBoxCells, ip, lbm::BoundaryY::kPeriodic);
  std::vector<SolidBody> body = {{20.3, 24.1, speed, 0.0, 0.0, kDiskRadius}};
  std::vector<BodyLoad> loads;
  std::vector<double> fx;
  for (int s = 0; s < kDragSteps; ++s) {
    imb.map(body, fluid);
    fluid.stream_collide();
    imb.collide(fluid, body, loads);
    fluid.finish_step();
    fx.push_back(loads[0].fx);
    body[0].x += speed;
  }
  return fx;
}

struct Deviation {
  double mean_error;  // relative, of the mean drag over [kCompareFrom, kDragSteps)
  double rms_error;   // of fx - fx_exact, relative to the exact mean drag
};

Deviation deviation(const std::vector<double>& exact, const std::vector<double>& lagged) {
  double mean_exact = 0, mean_lagged = 0, square = 0;
  for (int s = kCompareFrom; s < kDragSteps; ++s) {
    mean_exact += exact[s];
    mean_lagged += lagged[s];
    square += (lagged[s] - exact[s]) * (lagged[s] - exact[s]);
  }
  const double count = kDragSteps - kCompareFrom;
  return {std::abs(mean_lagged / mean_exact - 1.0),
          std::sqrt(square / count) / std::abs(mean_exact / count)};
}

// The exact map's own step-to-step variation about its trend (a centred 51-step mean), relative
// to its mean drag.
double own_fluctuation(const std::vector<double>& exact) {
  constexpr int kHalf = 25;
  double mean = 0, square = 0;
  int count = 0;
  for (int s = kCompareFrom; s < kDragSteps - kHalf; ++s) {
    double trend = 0;
    for (int k = s - kHalf; k <= s + kHalf; ++k) trend += exact[k] / (2 * kHalf + 1);
    square += (exact[s] - trend) * (exact[s] - trend);
    mean += exact[s];
    ++count;
  }
  return std::sqrt(square / count) / std::abs(mean / count);
}

// The threshold itself: a distance just under one step's move (2e-3 cells) still traces every
// step, so the run is the exact map's bit for bit; just over it, every other step keeps the
// last trace, and the forces differ.
TEST(RemapDistance, ADistanceUnderOneStepsMoveTracesEveryStepBitForBit) {
  constexpr double kSpeed = 2e-3;
  const std::vector<double> exact = drag_history(kSpeed, 0.0);
  EXPECT_EQ(drag_history(kSpeed, 0.999 * kSpeed), exact) << "every move is at least the distance";
  EXPECT_NE(drag_history(kSpeed, 1.001 * kSpeed), exact) << "every other move is under it";
}

// A bed bead's speeds: the bed's lowest layer (0.05 m/s: 5e-4 cells/step at dx = 1 mm,
// dt = 1e-5 s) to a saltating bead (1 m/s: 1e-2).
TEST(RemapDistance, FiveHundredthsOfACellChangeTheDragByATenthOfItsOwnFluctuation) {
  for (double speed : {5e-4, 2e-3, 1e-2}) {
    const std::vector<double> exact = drag_history(speed, 0.0);
    const double fluctuation = own_fluctuation(exact);
    EXPECT_GT(fluctuation, 2e-2) << speed;
    double previous_rms = 0;
    for (double distance : {0.01, 0.05, 0.25}) {
      const Deviation d = deviation(exact, drag_history(speed, distance));
      std::printf(
          "speed %.0e cells/step, remap %.2f cells: mean drag %+.2e, rms %.2e "
          "(the exact run's own fluctuation %.2e)\n",
          speed, distance, d.mean_error, d.rms_error, fluctuation);
      EXPECT_GT(d.rms_error, previous_rms) << "a longer lag must cost accuracy";
      previous_rms = d.rms_error;
      if (distance <= 0.05) {
        EXPECT_LT(d.mean_error, 1e-4) << speed << " " << distance;
        EXPECT_LT(d.rms_error, 5e-3) << speed << " " << distance;
      }
    }
  }
}

}  // namespace
}  // namespace pf::imb
