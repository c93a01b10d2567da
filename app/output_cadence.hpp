// OutputCadence: at which steps a run writes its CSV samples (output.interval_s) and renders its
// frames (output.frame_interval_s, a whole multiple of it), shared by the 2D and 3D loops.
#pragma once

#include "app/scene.hpp"

namespace pf::app {

// How far output.frame_interval_s / output.interval_s may lie from a whole number and still be
// taken for it: 0.1 / 0.02 is 5 only to round-off.
constexpr double kFrameRatioTolerance = 1e-9;

// Whether frame_interval_s is a whole multiple (1, 2, 3, ...) of interval_s, within
// kFrameRatioTolerance of the ratio.
bool is_whole_multiple(double frame_interval_s, double interval_s);

// The output samples from one frame to the next: frame_interval_s / interval_s rounded to a
// whole number, at least 1 (1 for the intervals of a run folder from before frame_interval_s).
long samples_per_frame(double interval_s, double frame_interval_s);

struct OutputCadence {
  long sample_every = 1;  // steps between CSV samples
  long frame_every = 1;   // steps between frames: a multiple of sample_every
  bool is_sample_step(long step) const { return step % sample_every == 0; }
  bool is_frame_step(long step) const { return step % frame_every == 0; }
};

// The steps of a run with time step dt_s. The frame cadence is the sample cadence times the
// whole ratio, not frame_interval_s / dt_s rounded on its own: an interval that is no whole
// number of steps rounds once, so every frame still falls on a sample step. Both count from step
// 0, so a resumed run keeps them.
OutputCadence output_cadence(const OutputSettings& output, double dt_s);

}  // namespace pf::app
