// Runs independent jobs on a few threads. Results go by job index, never by finishing order, so
// a parallel run gives exactly what a serial one gives.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace auvnav::missions {

struct ParallelSettings {
  int threads = 2;
  std::string label;     // for the progress line, e.g. "compare"
  std::string unit;      // e.g. "episodes"
  bool progress = true;  // a progress line (rate, ETA) on a terminal, never when piped
};

// Calls job(i) for i in [0, count), each exactly once, from `threads` threads. The first
// exception a job throws is rethrown (as std::runtime_error with its message) after every
// thread has stopped; jobs not yet started are skipped once one has failed.
void run_parallel(std::size_t count, const ParallelSettings& settings,
                  const std::function<void(std::size_t)>& job);

}  // namespace auvnav::missions
