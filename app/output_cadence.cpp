// The output cadence of a run (see output_cadence.hpp).
#include "app/output_cadence.hpp"

#include <algorithm>
#include <cmath>

namespace pf::app {

bool is_whole_multiple(double frame_interval_s, double interval_s) {
  const double ratio = frame_interval_s / interval_s;
  return std::isfinite(ratio) && ratio >= 1 - kFrameRatioTolerance &&
         std::abs(ratio - std::round(ratio)) <= kFrameRatioTolerance;
}

long samples_per_frame(double interval_s, double frame_interval_s) {
  const double ratio = frame_interval_s / interval_s;
  return std::isfinite(ratio) ? std::max(1L, std::lround(ratio)) : 1L;
}

OutputCadence output_cadence(const OutputSettings& output, double dt_s) {
  OutputCadence cadence;
  cadence.sample_every = std::max(1L, std::lround(output.interval_s / dt_s));
  cadence.frame_every =
      cadence.sample_every * samples_per_frame(output.interval_s, output.frame_interval_s);
  return cadence;
}

}  // namespace pf::app
