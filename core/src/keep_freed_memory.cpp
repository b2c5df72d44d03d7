#include "pcdd/keep_freed_memory.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace pcdd {

void keep_freed_memory() {
#if defined(__GLIBC__)
  // 32 MiB is glibc's largest accepted mmap threshold on 64-bit (larger blocks are rare here);
  // keep up to 512 MiB of freed heap top instead of trimming it, grow the heap in 64 MiB steps.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
  mallopt(M_TOP_PAD, 64 * 1024 * 1024);
#endif
}

}  // namespace pcdd
