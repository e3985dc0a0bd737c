#pragma once
// Counts heap allocations, for tests that prove a hot path does not allocate. Linking
// allocation_counter.cpp (pulled in by calling heap_allocations()) replaces the global operator
// new of that test executable with a counting one.

namespace gwsweep::test {

/// Number of operator new calls in this process so far (all threads).
long heap_allocations();

}  // namespace gwsweep::test
