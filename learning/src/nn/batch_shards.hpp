// A batch's rows split into contiguous shards that the update's passes run separately, on a
// persistent set of threads, each shard's gradients kept apart and summed in shard order
// afterwards. The split, not the thread count, decides the arithmetic: an update with two
// shards gives the same bits on one thread as on two. One shard is the batch itself.
#pragma once

#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace auvnav::learning {

class BatchShards {
 public:
  // @throws std::invalid_argument when shards < 1.
  explicit BatchShards(int shards);
  ~BatchShards();
  BatchShards(const BatchShards&) = delete;
  BatchShards& operator=(const BatchShards&) = delete;

  int count() const { return shards_; }
  // The threads that run the shards (the caller's and threads - 1 workers), at most count().
  // Each LibTorch operation then runs on its calling thread: the caller sets LibTorch's own
  // intra-op threads to 1 (training's set_compute_threads).
  void set_threads(int threads);
  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  // Rows [first, first + size) of shard k of a batch of n rows.
  struct Rows {
    long first = 0, size = 0;
  };
  Rows rows(int shard, long n) const;
  // Shard k's elements of a flat buffer of n (a network's parameters, for the steps that follow
  // the passes), cut at multiples of 16 floats (64 bytes).
  Rows elements(int shard, long n) const;

  // Runs work(k) for every shard k and returns when all have finished: shard k on thread
  // k mod threads(), the caller being thread 0. An exception of a shard is rethrown here.
  // Between runs a worker polls for the next one for up to kPollTime before it sleeps: an
  // update's runs follow each other within a fraction of that, and waking a sleeping thread
  // costs about 0.1 ms on a virtual machine, a few percent of a SAC update each time.
  void run(const std::function<void(int shard)>& work);
  static constexpr double kPollTime = 1e-3;  // s

 private:
  void worker_loop(int thread, long seen);
  void run_own_shards(int thread);

  int shards_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* work_ = nullptr;
  std::atomic<long> generation_{0};
  std::atomic<int> pending_{0};
  bool stop_ = false;                       // under mutex_
  std::vector<std::exception_ptr> errors_;  // one per thread
};

}  // namespace auvnav::learning
