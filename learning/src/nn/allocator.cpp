#include <malloc.h>

#include <auvnav/learning/training/training.hpp>

namespace auvnav::learning {

void keep_freed_memory_for_reuse() {
  // Blocks up to 32 MB (glibc's largest allowed threshold) from the heap, not fresh mmaps; the
  // heap's free top kept up to 1 GB.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

}  // namespace auvnav::learning
