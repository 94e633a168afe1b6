#pragma once
// Clocks the execution benchmarks share: this thread's CPU time, the wall clock, MuJoCo's
// timer callback and the time its timers measured inside one mjData's step functions.

#include <time.h>

#include <chrono>

#include <mujoco/mujoco.h>

namespace octamp::bench {

inline double cpuNow() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

inline double wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// For mjcb_time: with it set, every mjData's timers accumulate microseconds.
inline mjtNum microseconds() { return static_cast<mjtNum>(1e6 * wallNow()); }

/// Seconds MuJoCo's timers measured in `d`'s step functions (they leave out the integrator and
/// part of collision sorting: a lower bound of the step's cost).
inline double mujocoSeconds(const mjData* d) {
  double us = 0.0;
  for (int t : {mjTIMER_POSITION, mjTIMER_VELOCITY, mjTIMER_ACTUATION, mjTIMER_ACCELERATION, mjTIMER_CONSTRAINT})
    us += d->timer[t].duration;
  return 1e-6 * us;
}

}  // namespace octamp::bench
