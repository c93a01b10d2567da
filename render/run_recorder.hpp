// RunRecorder: the observer the app's time loop calls every frame interval (like Catalyst's
// Execute): PNG frame, MP4 frame, VTK data.
#pragma once

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "render/frame_data.hpp"
#include "render/frame_renderer.hpp"
#include "render/render_options.hpp"
#include "render/video_writer.hpp"
#include "render/vtk_data_writer.hpp"

namespace pf::render {

// Writes, per record():
//   <output_dir>/frames/frame_000123.png   (if write_png_frames)
//   <output_dir>/<scene_name>.mp4          (one frame appended; opened at the first record)
//   <output_dir>/vtk/<scene>_fluid_000123.vti, <scene>_particles_000123.vtp, <scene>.pvd
//                                          (if write_vtk_data)
// finish() closes the video (idempotent); the destructor calls it, so an exception unwinding the
// loop still leaves a playable MP4. For SIGINT/SIGTERM the app sets a flag in its handler, leaves
// the loop and lets the recorder finish (never call finish() from a signal handler).
// Errors throw std::runtime_error naming the file.
// Which files a recorder writes, and where a resumed run's recording continues.
struct RecorderOutputs {
  bool png_frames = true;
  bool video = true;
  bool vtk = false;
  long first_frame = 0;    // index of the first frame (a resumed run continues the numbering)
  std::string video_stem;  // video file name without ".mp4"; empty: the scene name
};

class RunRecorder {
 public:
  RunRecorder(std::filesystem::path output_dir, std::string scene_name, RenderOptions render = {},
              VideoOptions video = {}, bool write_png_frames = true, bool write_vtk_data = false);
  RunRecorder(std::filesystem::path output_dir, std::string scene_name, RenderOptions render,
              VideoOptions video, const RecorderOutputs& outputs);
  ~RunRecorder();
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;

  void record(const FrameData& frame);
  void finish();

  // Frames recorded so far, counting those of the run this one continues.
  long frames_recorded() const { return frames_; }
  std::filesystem::path video_path() const { return output_dir_ / (video_stem_ + ".mp4"); }
  std::filesystem::path frame_path(long index) const;
  // frame_000123.png: the name of frame `index` under <output_dir>/frames. Inline: the app names
  // frames in a build without the renderer too.
  static std::string frame_file_name(long index) {
    char name[64];
    std::snprintf(name, sizeof name, "frame_%06ld.png", index);
    return name;
  }
  // The last frame drawn (empty before the first record), e.g. for a README picture.
  const Image& last_image() const { return last_; }

 private:
  std::filesystem::path output_dir_;
  std::string scene_name_;
  VideoOptions video_options_;
  bool write_png_;
  bool write_video_ = true;
  std::string video_stem_;
  FrameRenderer renderer_;
  std::optional<VideoWriter> video_;
  std::optional<VtkDataWriter> vtk_;
  Image last_;
  long frames_ = 0;
  bool finished_ = false;
};

}  // namespace pf::render
