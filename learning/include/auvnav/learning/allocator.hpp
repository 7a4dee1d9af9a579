// The process's allocator, set for training: LibTorch allocates and frees the same few hundred
// kilobyte tensors thousands of times a second, and glibc by default returns such blocks to the
// kernel (mmap above 128 kB, trimming the heap's top), so every update pays fresh page faults.
// In this project's VM that was two thirds of a SAC update (17 ms -> 6 ms, docs/learning.md).
#pragma once

namespace auvnav::learning {

// Keeps freed memory in the process for reuse (glibc's mmap and trim thresholds raised). Call
// once, early, in a process that trains or benchmarks; memory is still freed at exit.
void keep_freed_memory_for_reuse();

}  // namespace auvnav::learning
