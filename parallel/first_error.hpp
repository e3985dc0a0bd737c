#pragma once
// Exceptions inside OpenMP regions. An exception that leaves a parallel region calls
// std::terminate (the program aborts with SIGABRT and leaves its outputs half written), so every
// parallel loop of the project catches inside each iteration, keeps the error here and rethrows
// it once the region has ended. Of several errors the one at the lowest position (iteration,
// chunk, resample) is kept, so the error reported does not depend on which thread met its error
// first; once one is kept, loops skip their remaining iterations (any() is cheap to test).

#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>

namespace gwsweep {

class FirstError {
 public:
  /// Keeps std::current_exception() (call it from a catch block) if it is the first kept, or
  /// comes from a lower position than the one kept. Thread-safe.
  void keep(std::size_t position) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!error_ || position < position_) {
      error_ = std::current_exception();
      position_ = position;
    }
    any_.store(true, std::memory_order_relaxed);
  }
  /// Whether an error was kept: loops test this to stop early.
  bool any() const { return any_.load(std::memory_order_relaxed); }
  /// Rethrows the kept error, if any (call it after the parallel region).
  void rethrow_if_any() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::mutex mutex_;
  std::atomic<bool> any_{false};
  std::exception_ptr error_;
  std::size_t position_ = 0;
};

/// Runs `body()` and keeps any exception it throws in `errors` at `position`: the one-line form
/// of the try/catch that every iteration of a parallel loop needs.
template <typename Body>
void run_keeping_errors(FirstError& errors, std::size_t position, Body&& body) noexcept {
  try {
    body();
  } catch (...) {
    errors.keep(position);
  }
}

}  // namespace gwsweep
