// RenderOptions and VideoOptions: what a frame and a video look like (scene parameters, defaults).
#pragma once

#include <string>
#include <vector>

namespace pf::render {

// What a particle's colour says: the saltation order (the study's figures; past a dozen beads its
// colours cycle), the saltation state now (for beds of hundreds), the diameter, or the velocity
// along the pipe. particle_colouring.hpp holds the colours.
enum class ParticleColouring { kSaltationOrder, kSaltationState, kSize, kVelocity };

// The scene's names (output.particle_colour), in the order of the enum.
inline const std::vector<std::string>& particle_colouring_names() {
  static const std::vector<std::string> names = {"saltation_order", "saltation_state", "size",
                                                 "velocity"};
  return names;
}

struct RenderOptions {
  // Frame size in pixels. The default fits the study's 0.5 m x 0.1 m pipe section; the pipe keeps
  // its aspect inside the frame (letterboxed), with a title strip on top and the colour bar right.
  int width = 1500;
  int height = 300;
  // Number of filled colour bands between velocity_min and velocity_max (the study's figures show
  // about 16). The iso-lines, when on, are drawn at the band boundaries.
  int contour_levels = 16;
  // "jet" (default, close to the study's figures), "rainbow" (blue to red in HSV), "viridis",
  // "coolwarm" or "grey".
  std::string colour_map = "jet";
  // Velocity-magnitude range of the colours, m/s. Fixed by default so that colours mean the same in
  // every frame and every run of a sweep: velocity_max_m_s > 0 is used as given; otherwise
  // max = velocity_max_factor x the frame's flow_velocity_m_s (1.25 V by default: the
  // centre-line speed of a turbulent 1/7-power-law profile is 1.14 V in a channel and 1.22 V in
  // a round pipe, so the core stays unsaturated). auto_range = true
  // takes the range from each frame instead (colours then change between frames). Speeds above
  // the maximum get the top colour.
  bool auto_range = false;
  double velocity_max_m_s = 0;
  double velocity_max_factor = 1.25;
  bool isolines = true;
  // Velocity arrows on every vector_stride-th cell in x and y (0 or false: none).
  bool velocity_vectors = false;
  int vector_stride = 10;
  // Particle trails: the path of each particle over the last trail_seconds of simulated time
  // (0 = off), drawn in the particle's saltation colour.
  double trail_seconds = 0;
  bool title = true;
  bool colour_bar = true;
  bool particle_outline = true;  // thin white ring so that a red disk shows on the red core
  // Particle colours; size and velocity use particle_colour_map and get a key, a second colour
  // bar beside the velocity bar.
  ParticleColouring particle_colouring = ParticleColouring::kSaltationOrder;
  std::string particle_colour_map = "viridis";

  // Teaching overlays (issue 15), all off by default; scenes/SCHEMA.md `output` documents them.
  // Live plots in a strip of plot_height pixels added under the picture (the frame is then
  // width x (height + plot_height)), growing with each frame: every bead's vx(t) in its
  // saltation colour, the bulk velocity(t) on the same axes, each bead's lift(t) beside them.
  bool plot_bead_velocity = false;
  bool plot_bulk_velocity = false;
  bool plot_lift = false;
  int plot_height = 240;
  // Time axis of the plots: [0, plot_time_max_s] so that the curves grow left to right (the app
  // sets the run's duration); 0 or a time beyond it: the axis follows the latest time.
  double plot_time_max_s = 0;
  // The velocity profile u(y) at x = profile_x_m (negative: mid-length) against the frame's
  // reference profile, as an inset at the right end of the plot strip; a dashed line in the pipe
  // marks where it is taken.
  bool profile_inset = false;
  double profile_x_m = -1;
  // Labels in the picture: each bead's number; a saltated bead's label in its saltation colour
  // with the time it first saltated (and a marker on its velocity curve); a scale bar in mm; the
  // simulated time in the pipe's corner.
  bool bead_numbers = false;
  bool saltation_markers = false;
  bool scale_bar = false;
  bool time_label = false;

  // A 3D run's cross-section beside the mid-plane, at cross_section_x_m along the pipe
  // (negative: mid-length), in the bands' colours; frames without one (2D runs) ignore it.
  bool cross_section_inset = false;
  double cross_section_x_m = -1;

  // A 3D run's spheres in a translucent pipe, seen from the front and above, in a strip of
  // perspective_height pixels under the picture (above the plot strip); frames of a 2D channel
  // leave the strip blank, so the scene loader allows it for pipe3d only.
  bool perspective_view = false;
  int perspective_height = 200;

  bool any_plot() const { return plot_bead_velocity || plot_bulk_velocity || plot_lift || profile_inset; }
  int plot_strip_height() const { return any_plot() ? plot_height : 0; }
  int perspective_strip_height() const { return perspective_view ? perspective_height : 0; }
  int frame_height() const { return height + perspective_strip_height() + plot_strip_height(); }
};

// The `teaching` preset (output.preset): every plot and label above on, trails of 0.05 s (a
// bead at 2 m/s draws 10 cm).
inline RenderOptions teaching_preset(RenderOptions o) {
  o.plot_bead_velocity = o.plot_bulk_velocity = o.plot_lift = true;
  o.profile_inset = true;
  o.bead_numbers = o.saltation_markers = o.scale_bar = o.time_label = true;
  o.trail_seconds = 0.05;
  return o;
}

struct VideoOptions {
  int fps = 25;
  double bit_rate = 4e6;          // bits per second
  std::string codec = "h264";     // libavcodec encoder name or codec name (h264 -> libx264)
  std::string preset = "veryfast";  // x264 preset: speed against size at the given bit rate
  // Fragmented MP4 (moov first, a fragment per key frame): even a killed run leaves a playable file
  // up to the last fragment. Off by default: a normal close or SIGINT writes the index anyway.
  bool fragmented = false;
};

}  // namespace pf::render
