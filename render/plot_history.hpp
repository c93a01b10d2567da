// PlotHistory: what the live plots have drawn so far — each bead's vx and lift, and the bulk
// velocity, against time, one point per recorded frame.
#pragma once

#include <map>
#include <vector>

#include "render/frame_data.hpp"

namespace pf::render {

class PlotHistory {
 public:
  struct BeadSeries {
    int saltation_order = 0;              // the latest: the curve's colour
    double first_saltation_time_s = -1;   // the latest; -1 not saltated
    std::vector<double> t_s, vx_m_s, lift_m;
  };

  // Appends the frame's values. Going back in time (a new run in the same renderer) starts over;
  // a frame at the same time as the last replaces nothing and is skipped.
  void record(const FrameData& frame);
  void clear();

  const std::map<int, BeadSeries>& beads() const { return beads_; }  // by bead id
  const std::vector<double>& bulk_t_s() const { return bulk_t_s_; }
  const std::vector<double>& bulk_velocity_m_s() const { return bulk_m_s_; }
  double last_time_s() const { return last_time_s_; }

  // The bead's vx at time t, linearly interpolated between recorded frames (clamped at the
  // ends), e.g. to put the saltation marker on its curve.
  static double vx_at(const BeadSeries& bead, double t_s);

 private:
  std::map<int, BeadSeries> beads_;
  std::vector<double> bulk_t_s_, bulk_m_s_;
  double last_time_s_ = -1e300;
};

}  // namespace pf::render
