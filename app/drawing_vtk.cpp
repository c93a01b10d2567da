// The drawing seam with the renderer: VTK on OSMesa, PNG, H.264 (see drawing.hpp).
#include <chrono>
#include <filesystem>

#include "app/drawing.hpp"
#include "app/frame_adapter.hpp"
#include "engine/sim/simulation.hpp"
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
  long frames_recorded() const override { return recorder_.frames_recorded(); }

 private:
  render::RunRecorder recorder_;
};

class VtkVolumeRecorder final : public VolumeRecorder {
 public:
  VtkVolumeRecorder(const std::string& out_dir, const std::string& scene_name)
      : writer_(std::filesystem::path(out_dir) / "vtk", scene_name) {}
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
                                                     const std::string& scene_name) {
  return std::make_unique<VtkVolumeRecorder>(out_dir, scene_name);
}

bool write_stacked_png(const std::vector<std::string>& png_paths, const std::string& out_path) {
  std::vector<render::Image> panels;
  for (const std::string& path : png_paths) panels.push_back(render::read_png(path));
  if (panels.empty()) return false;
  render::write_png(render::stack_images(panels, 4), out_path);
  return true;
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
