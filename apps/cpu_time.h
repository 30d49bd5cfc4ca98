#pragma once
/// \file cpu_time.h
/// CPU-time clocks for the benchmarks: on a shared machine a thread's CPU time is robust where
/// elapsed time is not.

#include <sys/resource.h>
#include <time.h>

namespace poinsot::apps {

/// returns the CPU time consumed by the calling thread, in seconds.
inline double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

/// returns the CPU time (user and system) consumed by the whole process, in seconds.
inline double process_cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

}  // namespace poinsot::apps
