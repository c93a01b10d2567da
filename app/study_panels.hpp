// Study figure panels (issue 15, the study's Figure 9/10 style): frames of finished study cases
// picked by simulated time and stacked in one picture, each under a label — one case at chosen
// times, or several cases at one time.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/study_cases.hpp"

namespace pf::app {

struct PanelFrame {
  std::string label;
  std::string png;  // the case's frames/frame_NNNNNN.png
};

// The case's frame nearest to t_s (frame k at frame_times_s[k]), labelled "case_label, t = T s"
// with T that frame's own time (the frame cadence need not divide t_s); nullopt when the case
// has no frames or that frame is not on disk.
std::optional<PanelFrame> case_frame_at(const CaseResult& result, double t_s,
                                        const std::string& case_label);

// The times of a run's frames from those of its samples: every samples_per_frame-th sample from
// the first (the frame cadence is a whole multiple of the sample cadence, both from step 0).
std::vector<double> frame_times(const std::vector<double>& sample_times, long samples_per_frame);

// n times evenly spread over (0, end_s]: end_s / n, 2 end_s / n, ..., end_s.
std::vector<double> panel_times(double end_s, int n);

}  // namespace pf::app
