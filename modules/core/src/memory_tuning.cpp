#include "recto/core/memory_tuning.h"

#include <cstdlib>  // defines __GLIBC__ on glibc systems

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace recto {

void keepFreedMemoryForReuse() {
#if defined(__GLIBC__)
  // 32 MB is the largest mmap threshold glibc accepts on 64-bit systems; larger blocks (the
  // factors of 500k-triangle systems) still come from mmap. Setting it fixes the threshold,
  // which also stops glibc's own adaptation (which would only raise it on the first free).
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
#endif
}

}  // namespace recto
