// RunRecorder: render once per record, then hand the same image to the PNG and MP4 writers.
#include "render/run_recorder.hpp"

#include <cstdio>
#include <stdexcept>

namespace pf::render {

RunRecorder::RunRecorder(std::filesystem::path output_dir, std::string scene_name,
                         RenderOptions render, VideoOptions video, bool write_png_frames,
                         bool write_vtk_data)
    : RunRecorder(std::move(output_dir), std::move(scene_name), std::move(render), std::move(video),
                  RecorderOutputs{write_png_frames, true, write_vtk_data, 0, ""}) {}

RunRecorder::RunRecorder(std::filesystem::path output_dir, std::string scene_name,
                         RenderOptions render, VideoOptions video, const RecorderOutputs& outputs)
    : output_dir_(std::move(output_dir)), scene_name_(std::move(scene_name)),
      video_options_(std::move(video)), write_png_(outputs.png_frames),
      write_video_(outputs.video),
      video_stem_(outputs.video_stem.empty() ? scene_name_ : outputs.video_stem),
      renderer_(std::move(render)), frames_(outputs.first_frame) {
  if (scene_name_.empty()) throw std::invalid_argument("RunRecorder: empty scene name");
  const bool write_vtk_data = outputs.vtk;
  std::error_code ec;
  std::filesystem::create_directories(output_dir_, ec);
  if (!ec && write_png_) std::filesystem::create_directories(output_dir_ / "frames", ec);
  if (ec) throw std::runtime_error("cannot create output folder " + output_dir_.string() + ": " + ec.message());
  if (write_vtk_data) vtk_.emplace(output_dir_ / "vtk", scene_name_, outputs.first_frame);
}

RunRecorder::~RunRecorder() {
  try {
    finish();
  } catch (...) {  // the VideoWriter destructor still releases what is left
  }
}

std::filesystem::path RunRecorder::frame_path(long index) const {
  return output_dir_ / "frames" / frame_file_name(index);
}

void RunRecorder::record(const FrameData& frame) {
  if (finished_) throw std::runtime_error("RunRecorder: record after finish for " + video_path().string());
  last_ = renderer_.render(frame);
  if (write_png_) write_png(last_, frame_path(frames_).string());
  if (write_video_) {
    if (!video_) video_.emplace(video_path().string(), last_.width, last_.height, video_options_);
    video_->write(last_);
  }
  if (vtk_) vtk_->write(frame);
  ++frames_;
}

void RunRecorder::finish() {
  if (finished_) return;
  finished_ = true;
  if (video_) video_->close();
}

}  // namespace pf::render
