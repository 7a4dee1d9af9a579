#include <malloc.h>

#include <auvnav/learning/allocator.hpp>

namespace auvnav::learning {

void keep_freed_memory_for_reuse() {
  mallopt(M_MMAP_THRESHOLD, 256 << 20);  // blocks up to 256 MB from the heap
  mallopt(M_TRIM_THRESHOLD, 1 << 30);    // the heap's free top kept up to 1 GB
}

}  // namespace auvnav::learning
