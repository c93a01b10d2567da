// PlotHistory: appended per frame, reset when time goes back.
#include "render/plot_history.hpp"

#include <algorithm>
#include <cmath>

namespace pf::render {

void PlotHistory::record(const FrameData& frame) {
  if (frame.time_s < last_time_s_) clear();
  if (frame.time_s == last_time_s_) return;
  last_time_s_ = frame.time_s;
  for (const ParticleGlyph& p : frame.particles) {
    BeadSeries& b = beads_[p.id];
    b.saltation_order = p.saltation_order;
    b.first_saltation_time_s = p.first_saltation_time_s;
    b.t_s.push_back(frame.time_s);
    b.vx_m_s.push_back(p.vx_m_s);
    b.lift_m.push_back(p.lift_m);
  }
  if (std::isfinite(frame.bulk_velocity_m_s)) {
    bulk_t_s_.push_back(frame.time_s);
    bulk_m_s_.push_back(frame.bulk_velocity_m_s);
  }
}

void PlotHistory::clear() {
  beads_.clear();
  bulk_t_s_.clear();
  bulk_m_s_.clear();
  last_time_s_ = -1e300;
}

double PlotHistory::vx_at(const BeadSeries& bead, double t_s) {
  if (bead.t_s.empty()) return 0;
  const auto it = std::lower_bound(bead.t_s.begin(), bead.t_s.end(), t_s);
  if (it == bead.t_s.begin()) return bead.vx_m_s.front();
  if (it == bead.t_s.end()) return bead.vx_m_s.back();
  const std::size_t k = std::size_t(it - bead.t_s.begin());
  const double f = (t_s - bead.t_s[k - 1]) / (bead.t_s[k] - bead.t_s[k - 1]);
  return bead.vx_m_s[k - 1] + f * (bead.vx_m_s[k] - bead.vx_m_s[k - 1]);
}

}  // namespace pf::render
