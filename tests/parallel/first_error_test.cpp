// FirstError: exceptions thrown inside an OpenMP loop come out after it, the one at the lowest
// position whatever the thread count and schedule, and never reach std::terminate (which an
// exception leaving a parallel region would).

#include "parallel/first_error.hpp"

#include <omp.h>

#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace gwsweep {
namespace {

// A loop of `count` iterations where those in `throwing` throw "at I"; returns the message of
// the exception that comes out (empty if none).
std::string loop_error(int threads, std::int64_t count, const std::vector<std::int64_t>& throwing) {
  FirstError errors;
  std::vector<int> ran(static_cast<std::size_t>(count), 0);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 3)
  for (std::int64_t i = 0; i < count; ++i) {
    run_keeping_errors(errors, static_cast<std::size_t>(i), [&] {
      ran[static_cast<std::size_t>(i)] = 1;
      for (std::int64_t t : throwing)
        if (t == i) throw std::runtime_error("at " + std::to_string(i));
    });
  }
  try {
    errors.rethrow_if_any();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(FirstError, TheLowestPositionComesOutForAnyThreadCount) {
  for (const int threads : {1, 2, 4, 8}) {
    EXPECT_EQ(loop_error(threads, 1000, {900, 17, 400}), "at 17") << threads << " threads";
    EXPECT_EQ(loop_error(threads, 1000, {999}), "at 999");
    EXPECT_EQ(loop_error(threads, 1000, {}), "");
  }
}

TEST(FirstError, AnyTellsLoopsToStop) {
  FirstError errors;
  EXPECT_FALSE(errors.any());
  run_keeping_errors(errors, 5, [] { throw std::logic_error("x"); });
  EXPECT_TRUE(errors.any());
  EXPECT_THROW(errors.rethrow_if_any(), std::logic_error);
  // A later error at a higher position does not replace it; a lower one does.
  run_keeping_errors(errors, 9, [] { throw std::runtime_error("later"); });
  EXPECT_THROW(errors.rethrow_if_any(), std::logic_error);
  run_keeping_errors(errors, 1, [] { throw std::out_of_range("lower"); });
  EXPECT_THROW(errors.rethrow_if_any(), std::out_of_range);
}

TEST(FirstError, BadAllocInsideTheRegionIsAnExceptionNotAnAbort) {
  // Thrown by hand: a real allocation of max_size() bytes would be refused by AddressSanitizer's
  // allocator (an abort, by design) in the sanitizer build instead of throwing.
  FirstError errors;
#pragma omp parallel num_threads(2)
  {
    run_keeping_errors(errors, static_cast<std::size_t>(omp_get_thread_num()),
                       [] { throw std::bad_alloc(); });
  }
  EXPECT_THROW(errors.rethrow_if_any(), std::bad_alloc);
  EXPECT_TRUE(errors.any());
}

}  // namespace
}  // namespace gwsweep
