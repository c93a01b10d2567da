// BackgroundFilmRecorder (app/background_film_recorder.hpp): every frame reaches the recorder it
// wraps, in order, on the drawing thread, as a copy that the next step's buffers cannot change;
// a checkpoint's frame count waits for the frame being drawn; errors surface once, in the time
// loop (at the next frame, at the loop's check of a later step, before a checkpoint or at the
// film's close); and the film is closed whatever happened.
#include "app/background_film_recorder.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <stdexcept>
#include <thread>
#include <vector>

namespace pf::app {
namespace {

using std::chrono::milliseconds;

// What the wrapped recorder saw, shared with the test (the recorder lives on the drawing thread).
struct Seen {
  std::vector<double> times_s;
  std::vector<double> first_ux;  // ux_m_s[0] as drawn
  std::vector<std::thread::id> threads;
  std::thread::id made_on;
  std::atomic<int> finishes{0};
  std::atomic<bool> in_record{false};
};

struct Behaviour {
  long frames_before = 0;     // a resumed run's earlier frames
  milliseconds draw_time{0};  // each record() takes this long
  int fail_on_frame = -1;     // record() of this frame (0-based) throws
  bool fail_on_finish = false;
  std::shared_future<void> gate;  // when valid, record() first waits for it
};

class FakeRecorder final : public FilmRecorder {
 public:
  FakeRecorder(Seen& seen, Behaviour behaviour) : seen_(seen), behaviour_(behaviour) {
    seen_.made_on = std::this_thread::get_id();
  }
  ~FakeRecorder() override { finish(); }
  void record(const render::FrameData& frame) override {
    seen_.in_record = true;
    if (behaviour_.gate.valid()) behaviour_.gate.wait();
    std::this_thread::sleep_for(behaviour_.draw_time);
    const int index = static_cast<int>(seen_.times_s.size());
    seen_.times_s.push_back(frame.time_s);
    seen_.first_ux.push_back(frame.ux_m_s.empty() ? -1.0 : frame.ux_m_s[0]);
    seen_.threads.push_back(std::this_thread::get_id());
    seen_.in_record = false;
    if (index == behaviour_.fail_on_frame) throw std::runtime_error("disk full writing frame");
    ++written_;
  }
  void finish() override {
    if (finished_) return;
    finished_ = true;
    ++seen_.finishes;
    if (behaviour_.fail_on_finish) throw std::runtime_error("cannot close the video");
  }
  long frames_recorded() const noexcept override { return behaviour_.frames_before + written_; }

 private:
  Seen& seen_;
  Behaviour behaviour_;
  long written_ = 0;
  bool finished_ = false;
};

Behaviour drawing_for(milliseconds draw_time) {
  Behaviour b;
  b.draw_time = draw_time;
  return b;
}
Behaviour failing_on_frame(int frame) {
  Behaviour b;
  b.fail_on_frame = frame;
  return b;
}

BackgroundFilmRecorder::Factory fake(Seen& seen, Behaviour behaviour = {}) {
  return [&seen, behaviour] { return std::make_unique<FakeRecorder>(seen, behaviour); };
}

render::FrameData frame_at(double time_s, std::vector<double>& ux) {
  render::FrameData frame;
  frame.time_s = time_s;
  frame.nx = static_cast<int>(ux.size());
  frame.ny = 1;
  frame.ux_m_s = ux;
  frame.uy_m_s = ux;
  return frame;
}

TEST(BackgroundFilmRecorder, DrawsEveryFrameInOrderOnItsOwnThreadFromACopy) {
  Seen seen;
  {
    BackgroundFilmRecorder recorder(fake(seen, drawing_for(milliseconds(5))));
    std::vector<double> ux(16);
    for (int k = 0; k < 5; ++k) {
      ux.assign(16, 10.0 * k);
      recorder.record(frame_at(0.1 * k, ux));
      ux.assign(16, -1.0);  // the next step overwrites the adapter's buffers at once
    }
    recorder.finish();
    EXPECT_EQ(recorder.frames_recorded(), 5);
  }
  ASSERT_EQ(seen.times_s.size(), 5u);
  for (int k = 0; k < 5; ++k) {
    EXPECT_DOUBLE_EQ(seen.times_s[k], 0.1 * k);
    EXPECT_DOUBLE_EQ(seen.first_ux[k], 10.0 * k) << "frame " << k << " was not copied";
    EXPECT_EQ(seen.threads[k], seen.made_on) << "drawn on a thread other than the one that made it";
    EXPECT_NE(seen.threads[k], std::this_thread::get_id());
  }
  EXPECT_EQ(seen.finishes, 1);
}

TEST(BackgroundFilmRecorder, RecordReturnsWhileTheFrameIsDrawnAndTheCountWaitsForIt) {
  Seen seen;
  std::promise<void> open_gate;
  Behaviour resumed_and_held;
  resumed_and_held.frames_before = 7;
  resumed_and_held.gate = open_gate.get_future().share();
  BackgroundFilmRecorder recorder(fake(seen, resumed_and_held));
  EXPECT_EQ(recorder.frames_recorded(), 7);  // a resumed run counts its earlier frames
  std::vector<double> ux(4, 1.0);
  // The drawing cannot end before the gate opens: a record() that waited for it would hang here.
  recorder.record(frame_at(0.0, ux));
  EXPECT_TRUE(recorder.drawing());
  std::thread opener([&open_gate] {
    std::this_thread::sleep_for(milliseconds(50));
    open_gate.set_value();
  });
  // A checkpoint taken now must not count a frame that is not on disk yet.
  EXPECT_EQ(recorder.frames_recorded(), 8);
  EXPECT_FALSE(recorder.drawing());
  EXPECT_FALSE(seen.in_record);
  opener.join();
}

TEST(BackgroundFilmRecorder, AnErrorMakingTheRecorderIsThrownByTheConstructor) {
  const auto failing = []() -> std::unique_ptr<FilmRecorder> {
    throw std::runtime_error("cannot create frames/");
  };
  EXPECT_THROW(BackgroundFilmRecorder{failing}, std::runtime_error);
}

TEST(BackgroundFilmRecorder, AFrameThatFailsIsReportedOnceByTheNextRecordAndTheFilmIsClosed) {
  Seen seen;
  BackgroundFilmRecorder recorder(fake(seen, failing_on_frame(1)));
  std::vector<double> ux(4, 1.0);
  recorder.record(frame_at(0.0, ux));
  recorder.record(frame_at(0.1, ux));  // fails on the drawing thread
  try {
    recorder.record(frame_at(0.2, ux));
    FAIL() << "the failed frame was not reported";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "disk full writing frame");
  }
  EXPECT_NO_THROW(recorder.finish()) << "the same error reported twice";
  EXPECT_EQ(recorder.frames_recorded(), 1);
  EXPECT_EQ(seen.finishes, 1);
}

TEST(BackgroundFilmRecorder, AFailedFrameIsThrownOnceByTheLoopsChecksBeforeAnyLaterFrame) {
  Seen seen;
  BackgroundFilmRecorder recorder(fake(seen, failing_on_frame(0)));
  std::vector<double> ux(4, 1.0);
  recorder.record(frame_at(0.0, ux));
  EXPECT_EQ(recorder.frames_recorded(), 0);  // waits for the drawing, which failed
  EXPECT_THROW(recorder.throw_if_a_frame_failed(), std::runtime_error);
  EXPECT_NO_THROW(recorder.throw_if_a_frame_failed());
  EXPECT_NO_THROW(recorder.wait_for_the_frame_in_hand());
  EXPECT_NO_THROW(recorder.finish());
}

TEST(BackgroundFilmRecorder, WaitingForTheFrameInHandThrowsItsErrorOnce) {
  Seen seen;
  BackgroundFilmRecorder recorder(fake(seen, failing_on_frame(1)));
  std::vector<double> ux(4, 1.0);
  recorder.record(frame_at(0.0, ux));
  EXPECT_NO_THROW(recorder.wait_for_the_frame_in_hand());
  recorder.record(frame_at(0.1, ux));
  EXPECT_THROW(recorder.wait_for_the_frame_in_hand(), std::runtime_error);
  EXPECT_NO_THROW(recorder.finish());
  EXPECT_EQ(recorder.frames_recorded(), 1);
}

TEST(BackgroundFilmRecorder, ALastFrameThatFailsIsThrownByFinishOnce) {
  Seen seen;
  BackgroundFilmRecorder recorder(fake(seen, failing_on_frame(0)));
  std::vector<double> ux(4, 1.0);
  recorder.record(frame_at(0.0, ux));
  EXPECT_THROW(recorder.finish(), std::runtime_error);
  EXPECT_NO_THROW(recorder.finish());
  EXPECT_EQ(seen.finishes, 1);
}

TEST(BackgroundFilmRecorder, AnErrorClosingTheVideoIsThrownByFinishOnce) {
  Seen seen;
  Behaviour failing_to_close;
  failing_to_close.fail_on_finish = true;
  BackgroundFilmRecorder recorder(fake(seen, failing_to_close));
  std::vector<double> ux(4, 1.0);
  recorder.record(frame_at(0.0, ux));
  EXPECT_THROW(recorder.finish(), std::runtime_error);
  EXPECT_NO_THROW(recorder.finish());
  EXPECT_EQ(recorder.frames_recorded(), 1);
  EXPECT_THROW(recorder.record(frame_at(0.1, ux)), std::logic_error);
}

TEST(BackgroundFilmRecorder, TheDestructorDrawsTheFrameInHandAndClosesTheFilm) {
  Seen seen;
  {
    BackgroundFilmRecorder recorder(fake(seen, drawing_for(milliseconds(50))));
    std::vector<double> ux(4, 1.0);
    recorder.record(frame_at(0.0, ux));
    recorder.record(frame_at(0.1, ux));
  }  // unwinding, as a failed run does: no finish() called
  EXPECT_EQ(seen.times_s.size(), 2u);
  EXPECT_EQ(seen.finishes, 1);
}

}  // namespace
}  // namespace pf::app
