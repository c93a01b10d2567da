// Scene: a run described in SI units, as loaded and validated from YAML.
#pragma once

#include <string>

#include "engine/sim/simulation_config.hpp"
#include "render/render_options.hpp"

namespace pf::app {

struct RunSettings {
  double duration_s = 0.05;
  int threads = 0;  // 0: OpenMP's default (all cores)
};

struct OutputSettings {
  double interval_s = 0.02;  // CSV rows (flow.csv, particles.csv, ...), simulated seconds
  // Frames (PNG, MP4, VTK data), simulated seconds: a whole multiple of interval_s, which the
  // loader gives it when the scene leaves it out (a frame at every sample).
  double frame_interval_s = 0.02;
  bool png_frames = true;    // DIR/frames/frame_000123.png
  bool video = true;         // DIR/<scene>.mp4
  bool vtk = false;          // DIR/vtk/*.vti, *.vtp, <scene>.pvd for ParaView
  render::RenderOptions render;
  render::VideoOptions video_options;
};

struct Scene {
  std::string name;
  std::string file;  // where it was loaded from
  sim::SimulationConfig simulation;
  RunSettings run;
  OutputSettings output;
};

}  // namespace pf::app
