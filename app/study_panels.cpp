// case_frame_at, frame_times and panel_times (see study_panels.hpp).
#include "app/study_panels.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "render/run_recorder.hpp"

namespace pf::app {

std::optional<PanelFrame> case_frame_at(const CaseResult& result, double t_s,
                                        const std::string& case_label) {
  const std::vector<double>& t = result.frame_times_s;
  if (t.empty()) return std::nullopt;
  std::size_t best = 0;
  for (std::size_t k = 1; k < t.size(); ++k)
    if (std::abs(t[k] - t_s) < std::abs(t[best] - t_s)) best = k;
  const std::filesystem::path png = std::filesystem::path(result.folder) / "frames" /
                                    render::RunRecorder::frame_file_name(static_cast<long>(best));
  if (!std::filesystem::exists(png)) return std::nullopt;
  return PanelFrame{fmt::format("{}, t = {:.2f} s", case_label, t[best]), png.string()};
}

std::vector<double> frame_times(const std::vector<double>& sample_times, long samples_per_frame) {
  std::vector<double> times;
  const std::size_t every = static_cast<std::size_t>(std::max(1L, samples_per_frame));
  for (std::size_t k = 0; k < sample_times.size(); k += every) times.push_back(sample_times[k]);
  return times;
}

std::vector<double> panel_times(double end_s, int n) {
  std::vector<double> times;
  for (int k = 1; k <= n; ++k) times.push_back(end_s * k / n);
  return times;
}

}  // namespace pf::app
