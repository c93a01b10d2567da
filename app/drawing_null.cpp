// The drawing seam in a build without the renderer (PIPEFLOW_WITH_RENDER=OFF): nothing is drawn
// and the commands carry on without pictures (see drawing.hpp).
#include <fmt/format.h>

#include "app/drawing.hpp"
#include "app/scene_error.hpp"

namespace pf::app {

namespace {

// Keeps the frame numbering of a resumed run and records nothing.
class NullFilmRecorder final : public FilmRecorder {
 public:
  explicit NullFilmRecorder(long first_frame) : frames_(first_frame) {}
  void record(const render::FrameData&) override {}
  void finish() override {}
  long frames_recorded() const noexcept override { return frames_; }

 private:
  long frames_;
};

}  // namespace

bool drawing_available() { return false; }

std::unique_ptr<FilmRecorder> make_film_recorder(const std::string&, const std::string&,
                                                 const OutputSettings&,
                                                 const render::RecorderOutputs& files) {
  return std::make_unique<NullFilmRecorder>(files.first_frame);
}

std::unique_ptr<VolumeRecorder> make_volume_recorder(const std::string&, const std::string&, long) {
  return nullptr;
}

bool write_stacked_png(const std::vector<std::string>&, const std::string&) { return false; }

bool write_labelled_stack_png(const std::vector<std::string>&, const std::vector<std::string>&,
                              const std::string&) {
  return false;
}

std::optional<long> write_comparison_film(const std::vector<std::string>&,
                                          const std::vector<std::string>&, const std::string&,
                                          const std::string&, const std::string&,
                                          const render::VideoOptions&) {
  return std::nullopt;
}

bool write_chart_png(const render::ChartSpec&, const std::string&) { return false; }

int compare_images_command(const std::string&, const std::string&, double, const std::string&) {
  fmt::print(stderr,
             "error: compare needs the renderer, and this build has none "
             "(configured with PIPEFLOW_WITH_RENDER=OFF)\n");
  return kExitBadInput;
}

std::optional<FrameCost> measure_frame_cost(sim::Simulation&, const Scene&, int) {
  return std::nullopt;
}

}  // namespace pf::app
