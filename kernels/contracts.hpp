#pragma once
// Preconditions of the kernels' entry points, checked in debug builds only. The kernels run a
// few microseconds per grasp, so release builds do not pay for the checks; a violated
// precondition there is undefined behaviour, as documented at each function.
//
//   GWSWEEP_EXPECTS(q_w.size() == disturbances.size());
//
// In a debug build (NDEBUG not defined) a false condition prints the condition, file and line to
// stderr and aborts.

#include <cstdio>
#include <cstdlib>

#ifdef NDEBUG
#define GWSWEEP_EXPECTS(condition) static_cast<void>(0)
#else
#define GWSWEEP_EXPECTS(condition)                                                             \
  ((condition) ? static_cast<void>(0)                                                          \
               : (std::fprintf(stderr, "%s:%d: precondition failed: %s\n", __FILE__, __LINE__, \
                               #condition),                                                    \
                  std::abort()))
#endif
