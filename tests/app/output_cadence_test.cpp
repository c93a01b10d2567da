// The output cadence (app/output_cadence.hpp): samples every interval_s in steps as before, frames
// on every n-th sample step, and the whole-multiple test the loader holds frame_interval_s to.
#include "app/output_cadence.hpp"

#include <gtest/gtest.h>

namespace pf::app {
namespace {

OutputSettings intervals(double interval_s, double frame_interval_s) {
  OutputSettings o;
  o.interval_s = interval_s;
  o.frame_interval_s = frame_interval_s;
  return o;
}

TEST(OutputCadence, FramesEveryNthSampleStep) {
  // The full study: samples every 0.02 s, frames every 0.1 s, dt = 1e-5 s.
  const OutputCadence c = output_cadence(intervals(0.02, 0.1), 1e-5);
  EXPECT_EQ(c.sample_every, 2000);
  EXPECT_EQ(c.frame_every, 10000);
  EXPECT_TRUE(c.is_frame_step(0));
  EXPECT_TRUE(c.is_sample_step(4000));
  EXPECT_FALSE(c.is_frame_step(4000));
  EXPECT_TRUE(c.is_frame_step(20000));
}

TEST(OutputCadence, TheSameIntervalGivesAFrameAtEverySample) {
  const OutputCadence c = output_cadence(intervals(0.0005, 0.0005), 1e-5);
  EXPECT_EQ(c.sample_every, 50);
  EXPECT_EQ(c.frame_every, 50);
}

TEST(OutputCadence, AnIntervalOffTheStepGridStillPutsEveryFrameOnASample) {
  // 0.015 s on dt = 0.01 s rounds to 2 steps; 0.03 s alone would round to 3, off the samples.
  const OutputCadence c = output_cadence(intervals(0.015, 0.03), 0.01);
  EXPECT_EQ(c.sample_every, 2);
  EXPECT_EQ(c.frame_every, 4);
  // An interval shorter than a step is one step (the loader refuses it anyway).
  EXPECT_EQ(output_cadence(intervals(1e-6, 3e-6), 1e-5).frame_every, 3);
}

TEST(OutputCadence, WholeMultiplesWithinRoundOff) {
  EXPECT_TRUE(is_whole_multiple(0.1, 0.02));
  EXPECT_TRUE(is_whole_multiple(0.3, 0.1));  // 2.9999999999999996
  EXPECT_TRUE(is_whole_multiple(0.02, 0.02));
  EXPECT_FALSE(is_whole_multiple(0.05, 0.02));
  EXPECT_FALSE(is_whole_multiple(0.01, 0.02));  // shorter than the samples' interval
  EXPECT_FALSE(is_whole_multiple(0.0200001, 0.02));
  EXPECT_FALSE(is_whole_multiple(0.1, 0.0));
  EXPECT_EQ(samples_per_frame(0.02, 0.1), 5);
  EXPECT_EQ(samples_per_frame(0.02, 0.02), 1);
  EXPECT_EQ(samples_per_frame(0.0, 0.0), 1);  // a summary without intervals: one per sample
}

}  // namespace
}  // namespace pf::app
