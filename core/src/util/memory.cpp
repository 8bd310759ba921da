#include "gaitdds/core/util/memory.hpp"

#include <malloc.h>

#include <climits>

namespace gaitdds::core::util {

bool keep_freed_memory_for_reuse() {
  // 32 MiB is glibc's largest mmap threshold on 64-bit; larger blocks (whole
  // data sets) are still mapped and unmapped directly, which is what they need.
  constexpr int kMmapThresholdBytes = 32 * 1024 * 1024;
  return mallopt(M_MMAP_THRESHOLD, kMmapThresholdBytes) == 1 && mallopt(M_TRIM_THRESHOLD, INT_MAX) == 1;
}

}  // namespace gaitdds::core::util
