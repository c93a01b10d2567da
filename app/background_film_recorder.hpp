// BackgroundFilmRecorder: a run's film drawn on a thread of its own while the time loop steps on
// (asynchronous in-situ output, as ParaView Catalyst's asynchronous mode and FluidX3D's
// background image writing do it). Rendering a frame on OSMesa, writing its PNG and encoding it
// takes tens of milliseconds on one core; with two or more threads the time loop lends that core
// to the drawing while a frame is drawn (RunOutputs), and the results stay the same bit for bit,
// as they do for any thread count.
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

  // Waits until the frame before is drawn, then copies this one (the adapter's buffers change
  // with the next step) and returns. Throws, once, the error that an earlier frame met.
  void record(const render::FrameData& frame) override;
  // Draws the frame still in hand, closes the video and ends the thread; throws the error that
  // a frame or the closing met and no record() has thrown yet. Idempotent.
  void finish() override;
  // The frames on disk, counting those of the run this one continues: it waits for the frame
  // being drawn, so that a checkpoint never counts a frame that is not written.
  long frames_recorded() const override;
  // Whether a frame is being drawn now (the time loop then lends its core).
  bool drawing() const;

 private:
  struct OwnedFrame;
  void draw_frames(const Factory& make_recorder);  // the drawing thread's loop
  // Under the lock: the stored error, cleared (null if none).
  std::exception_ptr take_error();

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::unique_ptr<OwnedFrame> handed_over_;  // copied by record(), not yet taken by the thread
  bool drawing_ = false;                     // a frame handed over or being drawn
  bool made_ = false;                        // the thread has tried to make its recorder
  bool closing_ = false;                     // finish(): no more frames
  long frames_ = 0;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace pf::app
