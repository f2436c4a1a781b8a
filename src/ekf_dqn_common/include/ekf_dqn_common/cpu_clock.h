// CPU time for the benchmarks. On cores shared with other jobs the wall-clock time also counts
// the waits for a core; CPU time does not, so the benchmarks print both.
#pragma once

#include <time.h>

namespace ekf_dqn_common {

inline double cpuSeconds(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// This thread's CPU time, s: a single-threaded loop's own cost.
inline double threadCpuSeconds() { return cpuSeconds(CLOCK_THREAD_CPUTIME_ID); }

// The whole process's CPU time (every thread, e.g. OpenCV's pool), s.
inline double processCpuSeconds() { return cpuSeconds(CLOCK_PROCESS_CPUTIME_ID); }

}  // namespace ekf_dqn_common
