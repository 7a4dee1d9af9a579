#include "nn/batch_shards.hpp"

#include <chrono>
#include <stdexcept>
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#include <torch/torch.h>

namespace auvnav::learning {
namespace {

// Polls `ready` for up to `seconds`; whether it became true.
template <class Ready>
bool poll_for(double seconds, Ready&& ready) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (int i = 0;; ++i) {
    if (ready()) return true;
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#endif
    if (i % 256 == 255 && std::chrono::steady_clock::now() > until) return false;
  }
}

}  // namespace

BatchShards::BatchShards(int shards) : shards_(shards), errors_(1) {
  if (shards < 1) throw std::invalid_argument("BatchShards: shards must be >= 1");
}

BatchShards::~BatchShards() {
  set_threads(1);
}

void BatchShards::set_threads(int threads) {
  threads = std::max(1, std::min(threads, shards_));
  if (threads == this->threads()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    generation_.fetch_add(1);  // what a polling worker watches
  }
  start_.notify_all();
  for (std::thread& t : workers_)
    t.join();
  workers_.clear();
  stop_ = false;
  errors_.assign(static_cast<std::size_t>(threads), nullptr);
  for (int t = 1; t < threads; ++t)
    workers_.emplace_back([this, t, seen = generation_.load()] { worker_loop(t, seen); });
}

BatchShards::Rows BatchShards::rows(int shard, long n) const {
  const long first = n * shard / shards_, end = n * (shard + 1) / shards_;
  return {first, end - first};
}

BatchShards::Rows BatchShards::elements(int shard, long n) const {
  const auto cut = [&](int k) { return k == shards_ ? n : std::min(n, n * k / shards_ / 16 * 16); };
  return {cut(shard), cut(shard + 1) - cut(shard)};
}

void BatchShards::run_own_shards(int thread) {
  try {
    // The passes build no autograd graph; the guard is per thread.
    torch::NoGradGuard guard;
    for (int k = thread; k < shards_; k += threads())
      (*work_)(k);
  } catch (...) {
    errors_[static_cast<std::size_t>(thread)] = std::current_exception();
  }
}

void BatchShards::run(const std::function<void(int)>& work) {
  work_ = &work;
  if (!workers_.empty()) {
    pending_.store(static_cast<int>(workers_.size()));
    {
      std::lock_guard<std::mutex> lock(mutex_);
      generation_.fetch_add(1);
    }
    start_.notify_all();
  }
  run_own_shards(0);
  if (!workers_.empty() && !poll_for(kPollTime, [this] { return pending_.load() == 0; })) {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return pending_.load() == 0; });
  }
  work_ = nullptr;
  for (std::exception_ptr& e : errors_)
    if (e) std::rethrow_exception(std::exchange(e, nullptr));
}

void BatchShards::worker_loop(int thread, long seen) {
  // LibTorch's OpenMP thread count is per thread: a new thread would start with one a core, its
  // every operation then waiting on the other shard's thread.
  at::init_num_threads();
  for (;;) {
    if (!poll_for(kPollTime, [&] { return generation_.load() != seen; })) {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_.load() != seen; });
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stop_) return;
    }
    seen = generation_.load();
    run_own_shards(thread);
    if (pending_.fetch_sub(1) == 1) {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.notify_one();
    }
  }
}

}  // namespace auvnav::learning
