#pragma once
/// \file process_timing.h
/// Whole processes timed for the benchmarks (`bench io`, `bench mesh`): wall time, the child's
/// CPU time and its peak memory, from `wait4`.

#include <poinsot/geometry/error.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

extern char** environ;

namespace poinsot::apps {

/// A whole process: wall time, CPU time of the child and its peak memory.
struct Process_timing {
  double wall = INFINITY;
  double cpu = INFINITY;
  double max_rss_mb = 0.0;
  int status = -1;
};

/// runs `arguments` (argv[0] is the program) with stdout to `output` (created or emptied;
/// default /dev/null) and stderr to /dev/null; throws `Error` when it cannot be started.
inline Process_timing run_process(const std::vector<std::string>& arguments, const std::string& output = "/dev/null") {
  std::vector<char*> argv;
  for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  Process_timing timing;
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw Error("cannot run " + arguments[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  timing.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  timing.cpu = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
               1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  timing.max_rss_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;
  timing.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return timing;
}

}  // namespace poinsot::apps
