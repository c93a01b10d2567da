// BackgroundFilmRecorder: a run's film drawn on a thread of its own while the time loop steps on
// (asynchronous in-situ output, as ParaView Catalyst's asynchronous mode and FluidX3D's
// background image writing do it). Rendering a frame on OSMesa, writing its PNG and encoding it
// takes tens of milliseconds on one core; a 2D run on two or more threads lends that core to
// the drawing while a frame is drawn (app/drawing_core_loan.hpp), and its results stay the same
// bit for bit, as they do for any thread count.
//
// One caller: the time loop's thread calls every member.
#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "app/drawing.hpp"

namespace pf::app {

class BackgroundFilmRecorder final : public FilmRecorder {
 public:
  using Factory = std::function<std::unique_ptr<FilmRecorder>()>;
  // Makes the recorder on the drawing thread (an OpenGL context is used by the thread that made
  // it current, and VTK's state stays with one thread); an error making it is thrown here.
  explicit BackgroundFilmRecorder(Factory make_recorder);
  // Draws what was handed over and closes the video, errors swallowed: a run that unwinds keeps
  // a playable film. finish() reports them.
  ~BackgroundFilmRecorder() override;
  BackgroundFilmRecorder(const BackgroundFilmRecorder&) = delete;
  BackgroundFilmRecorder& operator=(const BackgroundFilmRecorder&) = delete;

  // Waits until the frame before is drawn, then copies this one (the adapter's buffers and the
  // coupling's fractions change with the next step) and returns. Throws, once, the error that
  // an earlier frame met.
  void record(const render::FrameData& frame) override;
  // Throws, once, the error that a frame met, without waiting: the time loop stops at the step
  // after a frame failed, as it would have at that frame.
  void throw_if_a_frame_failed();
  // Waits for the frame in hand, then throws as throw_if_a_frame_failed(): before a checkpoint,
  // which must not count a frame that failed, and before the run calls itself completed.
  void wait_for_the_frame_in_hand();
  // Draws the frame still in hand, closes the video and ends the thread; throws the error that
  // a frame or the closing met and nothing has thrown yet. Idempotent.
  void finish() override;
  // The frames on disk, counting those of the run this one continues: it waits for the frame
  // being drawn, so that a checkpoint never counts a frame that is not written.
  long frames_recorded() const noexcept override;
  // Whether a frame is handed over or being drawn (the time loop then lends its core).
  bool drawing() const;

 private:
  struct OwnedFrame;
  void draw_frames(const Factory& make_recorder);  // the drawing thread's loop
  // Under the lock: throws the stored error, once (it is cleared), if there is one.
  void rethrow_error();

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::unique_ptr<OwnedFrame> handed_over_;  // copied by record(), not yet taken by the thread
  bool frame_in_hand_ = false;               // handed over or being drawn
  bool startup_done_ = false;                // the thread has made its recorder, or failed to
  bool closing_ = false;                     // finish(): no more frames
  long frames_ = 0;
  std::exception_ptr error_;
  // Last: the thread starts in the constructor and uses every member above.
  std::thread thread_;
};

}  // namespace pf::app
