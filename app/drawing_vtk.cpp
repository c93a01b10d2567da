// The drawing seam with the renderer: VTK on OSMesa, PNG, H.264 (see drawing.hpp).
#include <chrono>
#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "app/drawing.hpp"
#include "app/frame_adapter.hpp"
#include "engine/sim/simulation.hpp"
#include "render/comparison_layout.hpp"
#include "render/frame_renderer.hpp"
#include "render/image.hpp"
#include "render/image_compare.hpp"
#include "render/stacked_layout.hpp"
#include "render/video_writer.hpp"
#include "render/vtk_data_writer.hpp"

namespace pf::app {

namespace {

class VtkFilmRecorder final : public FilmRecorder {
 public:
  VtkFilmRecorder(const std::string& out_dir, const std::string& scene_name,
                  const OutputSettings& output, const render::RecorderOutputs& files)
      : recorder_(out_dir, scene_name, output.render, output.video_options, files) {}
  void record(const render::FrameData& frame) override { recorder_.record(frame); }
  void finish() override { recorder_.finish(); }
  long frames_recorded() const noexcept override { return recorder_.frames_recorded(); }

 private:
  render::RunRecorder recorder_;
};

class VtkVolumeRecorder final : public VolumeRecorder {
 public:
  VtkVolumeRecorder(const std::string& out_dir, const std::string& scene_name, long first_record)
      : writer_(std::filesystem::path(out_dir) / "vtk", scene_name, first_record) {}
  void record(const render::VolumeData& volume) override { writer_.write(volume); }

 private:
  render::VolumeSeriesWriter writer_;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

bool drawing_available() { return true; }

std::unique_ptr<FilmRecorder> make_film_recorder(const std::string& out_dir,
                                                 const std::string& scene_name,
                                                 const OutputSettings& output,
                                                 const render::RecorderOutputs& files) {
  return std::make_unique<VtkFilmRecorder>(out_dir, scene_name, output, files);
}

std::unique_ptr<VolumeRecorder> make_volume_recorder(const std::string& out_dir,
                                                     const std::string& scene_name,
                                                     long first_record) {
  return std::make_unique<VtkVolumeRecorder>(out_dir, scene_name, first_record);
}

bool write_stacked_png(const std::vector<std::string>& png_paths, const std::string& out_path) {
  std::vector<render::Image> panels;
  for (const std::string& path : png_paths) panels.push_back(render::read_png(path));
  if (panels.empty()) return false;
  render::write_png(render::stack_images(panels, 4), out_path);
  return true;
}

bool write_labelled_stack_png(const std::vector<std::string>& png_paths,
                              const std::vector<std::string>& labels, const std::string& out_path) {
  if (png_paths.empty()) return false;
  std::vector<render::Image> panels;
  for (const std::string& path : png_paths) panels.push_back(render::read_png(path));
  render::ComparisonLayout layout(labels);
  render::write_png(layout.compose(panels), out_path);
  return true;
}

namespace {

// How many frames run_dir/frames holds: frame_000000.png, frame_000001.png, ... without a hole.
long count_frames(const std::filesystem::path& run_dir) {
  long n = 0;
  while (std::filesystem::exists(run_dir / "frames" / render::RunRecorder::frame_file_name(n))) ++n;
  return n;
}

}  // namespace

std::optional<long> write_comparison_film(const std::vector<std::string>& run_dirs,
                                          const std::vector<std::string>& labels,
                                          const std::string& mp4_path, const std::string& still_png,
                                          const std::string& png_dir,
                                          const render::VideoOptions& video) {
  std::vector<long> counts;
  long frames = 0;
  for (const std::string& dir : run_dirs) {
    counts.push_back(count_frames(dir));
    if (counts.back() == 0)
      throw std::runtime_error(dir + "/frames holds no frame_000000.png: run it with "
                               "output.png_frames: true");
    frames = std::max(frames, counts.back());
  }
  render::ComparisonLayout layout(labels);
  std::optional<render::VideoWriter> writer;
  std::vector<render::Image> panels(run_dirs.size());
  for (long k = 0; k < frames; ++k) {
    for (std::size_t r = 0; r < run_dirs.size(); ++r) {
      const long index = std::min(k, counts[r] - 1);
      if (index == k || panels[r].empty())  // a finished run's last frame is read once
        panels[r] = render::read_png(
            (std::filesystem::path(run_dirs[r]) / "frames" / render::RunRecorder::frame_file_name(index))
                .string());
    }
    const render::Image frame = layout.compose(panels);
    if (!writer) writer.emplace(mp4_path, frame.width, frame.height, video);
    writer->write(frame);
    if (k == frames / 2) render::write_png(frame, still_png);
    if (!png_dir.empty()) {
      std::filesystem::create_directories(png_dir);
      render::write_png(frame,
                        (std::filesystem::path(png_dir) / render::RunRecorder::frame_file_name(k)).string());
    }
  }
  writer->close();
  return frames;
}

bool write_chart_png(const render::ChartSpec& spec, const std::string& out_path) {
  render::write_line_chart_png(spec, out_path);
  return true;
}

int compare_images_command(const std::string& a_path, const std::string& b_path, double tolerance,
                           const std::string& diff_path) {
  return render::run_compare_command(a_path, b_path, tolerance, diff_path);
}

std::optional<FrameCost> measure_frame_cost(sim::Simulation& simulation, const Scene& scene,
                                            int frames) {
  namespace fs = std::filesystem;
  FrameAdapter adapter(scene.name);
  render::FrameRenderer renderer(scene.output.render);
  const std::string video_path = (fs::temp_directory_path() / "pipeflow-bench.mp4").string();
  const std::string png_path = (fs::temp_directory_path() / "pipeflow-bench.png").string();
  FrameCost total;
  render::Image image = renderer.render(adapter.frame(simulation));  // warm-up
  render::VideoWriter video(video_path, image.width, image.height, scene.output.video_options);
  for (int f = 0; f < frames; ++f) {
    simulation.step();
    auto t = std::chrono::steady_clock::now();
    image = renderer.render(adapter.frame(simulation));
    total.render_s += seconds_since(t);
    t = std::chrono::steady_clock::now();
    render::write_png(image, png_path);
    total.png_s += seconds_since(t);
    t = std::chrono::steady_clock::now();
    video.write(image);
    total.encode_s += seconds_since(t);
  }
  const auto t = std::chrono::steady_clock::now();
  video.close();
  total.encode_s += seconds_since(t);
  return FrameCost{total.render_s / frames, total.png_s / frames, total.encode_s / frames};
}

}  // namespace pf::app
