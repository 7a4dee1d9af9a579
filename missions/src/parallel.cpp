#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <unistd.h>
#include <vector>

#include <auvnav/missions/parallel.hpp>

namespace auvnav::missions {

void run_parallel(std::size_t count, const ParallelSettings& s,
                  const std::function<void(std::size_t)>& job) {
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  std::string first_error;
  auto worker = [&] {
    for (std::size_t j = next++; j < count && !failed; j = next++) {
      try {
        job(j);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!failed.exchange(true)) first_error = e.what();
      }
      ++done;
    }
  };
  const bool tty = s.progress && ::isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int i = 0; i < std::max(1, s.threads); ++i)
    pool.emplace_back(worker);
  while (tty && done < count && !failed) {
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double rate = static_cast<double>(done) / std::max(secs, 1e-9);
    std::fprintf(stderr, "\r[%s] %zu/%zu %s  %.1f %s/s  ETA %.0f s   ", s.label.c_str(),
                 done.load(), count, s.unit.c_str(), rate, s.unit.c_str(),
                 rate > 0 ? static_cast<double>(count - done) / rate : 0.0);
  }
  for (std::thread& t : pool)
    t.join();
  if (tty) std::fprintf(stderr, "\n");
  if (failed) throw std::runtime_error(first_error);
}

}  // namespace auvnav::missions
