// A film drawn beside the time loop (see background_film_recorder.hpp).
#include "app/background_film_recorder.hpp"

#include <stdexcept>
#include <utility>
#include <vector>

namespace pf::app {

// A frame that owns its fields: FrameData's spans point into the adapter's buffers (or the
// coupling's), which the next step overwrites.
struct BackgroundFilmRecorder::OwnedFrame {
  explicit OwnedFrame(const render::FrameData& source)
      : frame(source),
        ux(source.ux_m_s.begin(), source.ux_m_s.end()),
        uy(source.uy_m_s.begin(), source.uy_m_s.end()),
        density(source.density_kg_m3.begin(), source.density_kg_m3.end()),
        solid_fraction(source.solid_fraction.begin(), source.solid_fraction.end()) {
    frame.ux_m_s = ux;
    frame.uy_m_s = uy;
    frame.density_kg_m3 = density;
    frame.solid_fraction = solid_fraction;
  }
  OwnedFrame(const OwnedFrame&) = delete;
  OwnedFrame& operator=(const OwnedFrame&) = delete;

  render::FrameData frame;
  std::vector<double> ux, uy, density, solid_fraction;
};

BackgroundFilmRecorder::BackgroundFilmRecorder(Factory make_recorder)
    : thread_([this, make = std::move(make_recorder)] { draw_frames(make); }) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return startup_done_; });
  if (error_) {
    std::exception_ptr error = std::exchange(error_, nullptr);
    lock.unlock();
    thread_.join();
    std::rethrow_exception(error);
  }
}

BackgroundFilmRecorder::~BackgroundFilmRecorder() {
  try {
    finish();
  } catch (...) {  // NOLINT(bugprone-empty-catch): a destructor reports nothing; finish() does
  }
}

void BackgroundFilmRecorder::draw_frames(const Factory& make_recorder) {
  std::unique_ptr<FilmRecorder> recorder;
  try {
    recorder = make_recorder();
  } catch (...) {
    std::lock_guard lock(mutex_);
    error_ = std::current_exception();
  }
  {
    std::lock_guard lock(mutex_);
    startup_done_ = true;
    if (recorder) frames_ = recorder->frames_recorded();
  }
  changed_.notify_all();
  if (!recorder) return;
  for (;;) {
    std::unique_ptr<OwnedFrame> frame;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [this] { return handed_over_ != nullptr || closing_; });
      if (!handed_over_) break;  // closing, and every frame drawn
      frame = std::move(handed_over_);
    }
    // Moved, not copied, into error_: the exception is then released by the thread that takes
    // it, not by this one while the other may still read it.
    std::exception_ptr failure;
    try {
      recorder->record(frame->frame);
    } catch (...) {
      failure = std::current_exception();
    }
    {
      std::lock_guard lock(mutex_);
      if (failure && !error_) error_ = std::move(failure);
      frames_ = recorder->frames_recorded();
      frame_in_hand_ = false;
    }
    changed_.notify_all();
  }
  std::exception_ptr failure;
  try {
    recorder->finish();
  } catch (...) {
    failure = std::current_exception();
  }
  recorder.reset();
  std::lock_guard lock(mutex_);
  if (failure && !error_) error_ = std::move(failure);
}

void BackgroundFilmRecorder::rethrow_error() {
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void BackgroundFilmRecorder::record(const render::FrameData& frame) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return !frame_in_hand_; });
  rethrow_error();
  if (closing_) throw std::logic_error("BackgroundFilmRecorder::record after finish()");
  // Under the lock: the thread is idle until it is handed this frame.
  handed_over_ = std::make_unique<OwnedFrame>(frame);
  frame_in_hand_ = true;
  lock.unlock();
  changed_.notify_all();
}

void BackgroundFilmRecorder::throw_if_a_frame_failed() {
  std::lock_guard lock(mutex_);
  rethrow_error();
}

void BackgroundFilmRecorder::wait_for_the_frame_in_hand() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return !frame_in_hand_; });
  rethrow_error();
}

void BackgroundFilmRecorder::finish() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(mutex_);
  rethrow_error();
}

long BackgroundFilmRecorder::frames_recorded() const noexcept {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return !frame_in_hand_; });
  return frames_;
}

bool BackgroundFilmRecorder::drawing() const {
  std::lock_guard lock(mutex_);
  return frame_in_hand_;
}

}  // namespace pf::app
