// Everything the app draws — a run's film (PNG frames, MP4, VTK data), stacked pictures, charts,
// image comparison and the benchmark's frame cost — behind one seam. drawing_vtk.cpp implements
// it with the renderer; drawing_null.cpp in a build without VTK, OSMesa and FFmpeg
// (PIPEFLOW_WITH_RENDER=OFF), where runs, sweeps and studies go on with pictures off.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/scene.hpp"
#include "render/frame_data.hpp"
#include "render/volume_data.hpp"
#include "render/line_chart.hpp"
#include "render/run_recorder.hpp"

namespace pf::sim {
class Simulation;
}

namespace pf::app {

// False in a build without the renderer: nothing is drawn, and commands say so.
bool drawing_available();

// Receives one frame per frame interval (the Catalyst-like observer of the time loop).
class FilmRecorder {
 public:
  virtual ~FilmRecorder() = default;
  virtual void record(const render::FrameData& frame) = 0;
  // Closes the video; the run's files stay playable whatever happened before.
  virtual void finish() = 0;
  // Counting those of the run this one continues.
  virtual long frames_recorded() const noexcept = 0;
};

// In a build without the renderer, a recorder that records nothing (and counts no frames).
std::unique_ptr<FilmRecorder> make_film_recorder(const std::string& out_dir,
                                                 const std::string& scene_name,
                                                 const OutputSettings& output,
                                                 const render::RecorderOutputs& files);

// Receives the whole 3D fluid of a pipe3d run each frame interval: DIR/vtk/<scene>_volume_*.vti
// and <scene>_volume.pvd for ParaView, numbered from first_record (a resumed run continues
// them). Null in a build without the renderer.
class VolumeRecorder {
 public:
  virtual ~VolumeRecorder() = default;
  virtual void record(const render::VolumeData& volume) = 0;
};
std::unique_ptr<VolumeRecorder> make_volume_recorder(const std::string& out_dir,
                                                     const std::string& scene_name,
                                                     long first_record = 0);

// The PNGs stacked top to bottom into one picture. False when nothing could be drawn.
bool write_stacked_png(const std::vector<std::string>& png_paths, const std::string& out_path);

// The PNGs stacked top to bottom, each under its label (ComparisonLayout), into one picture.
// False when nothing could be drawn.
bool write_labelled_stack_png(const std::vector<std::string>& png_paths,
                              const std::vector<std::string>& labels, const std::string& out_path);

// A comparison film: frame k of every run (run_dirs[i]/frames/frame_00000k.png) stacked top to
// bottom under its label, for every k up to the longest run (a shorter run holds its last
// frame), into mp4_path, and the middle frame as still_png; with png_dir, every film frame as
// png_dir/frame_00000k.png too (lossless, unlike the MP4). Returns the frames written; nullopt
// without the renderer. Throws std::runtime_error naming a run without frames.
std::optional<long> write_comparison_film(const std::vector<std::string>& run_dirs,
                                          const std::vector<std::string>& labels,
                                          const std::string& mp4_path, const std::string& still_png,
                                          const std::string& png_dir,
                                          const render::VideoOptions& video);

// A line chart as PNG. False when nothing could be drawn.
bool write_chart_png(const render::ChartSpec& spec, const std::string& out_path);

// `pipeflow compare`: exit 0 match, 1 mismatch, 2 unreadable (or no renderer in this build).
int compare_images_command(const std::string& a_path, const std::string& b_path, double tolerance,
                           const std::string& diff_path);

// Seconds per frame for each part of drawing one frame of the simulation's current state.
struct FrameCost {
  double render_s = 0;
  double png_s = 0;
  double encode_s = 0;
};

// Draws `frames` frames, stepping the simulation between them; none without the renderer.
std::optional<FrameCost> measure_frame_cost(sim::Simulation& simulation, const Scene& scene,
                                            int frames);

}  // namespace pf::app
