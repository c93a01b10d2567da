// run_side_by_side: both tasks run, concurrently or in order, and a failure is rethrown only once
// both have finished, the first task's before the second's.
#include "engine/core/side_by_side.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <stdexcept>
#include <string>

namespace pf {
namespace {

TEST(SideBySide, RunsBothTasksInOrderOrAtOnce) {
  for (const bool concurrent : {false, true}) {
    std::atomic<int> first_calls = 0, second_calls = 0;
    std::string order;
    run_side_by_side(
        concurrent,
        [&] {
          ++first_calls;
          if (!concurrent) order += "1";
        },
        [&] {
          ++second_calls;
          if (!concurrent) order += "2";
        });
    EXPECT_EQ(first_calls, 1);
    EXPECT_EQ(second_calls, 1);
    if (!concurrent) {
      EXPECT_EQ(order, "12");
    }
  }
}

TEST(SideBySide, TheTasksRunOnTwoThreadsWhenConcurrent) {
  int first_thread = -1, second_thread = -1;
  run_side_by_side(
      true, [&] { first_thread = omp_get_thread_num(); },
      [&] { second_thread = omp_get_thread_num(); });
  EXPECT_NE(first_thread, second_thread);
}

TEST(SideBySide, AFailureIsRethrownAfterBothFinishedTheFirstTasksFirst) {
  for (const bool concurrent : {false, true}) {
    bool second_ran = false;
    try {
      run_side_by_side(
          concurrent, [] { throw std::runtime_error("first"); }, [&] { second_ran = true; });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "first");
    }
    EXPECT_TRUE(second_ran);
    try {
      run_side_by_side(
          concurrent, [] { throw std::runtime_error("first"); },
          [] { throw std::logic_error("second"); });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "first");
    } catch (const std::logic_error&) {
      ADD_FAILURE() << "the second task's failure came first";
    }
    EXPECT_THROW(run_side_by_side(
                     concurrent, [] {}, [] { throw std::logic_error("second"); }),
                 std::logic_error);
  }
}

}  // namespace
}  // namespace pf
