#pragma once

namespace gaitdds::core::util {

// Makes glibc keep freed memory for reuse instead of handing it back to the
// kernel. Eigen's matrix products allocate a workspace of several MB per call;
// when glibc returns it, the next call page-faults it in again (about 10 µs
// per 4 KiB page on the development VMs), which cut batched inference to a
// fifth. Process-wide: call once at the start of a program. Returns false if
// the C library refused (then nothing changed).
bool keep_freed_memory_for_reuse();

}  // namespace gaitdds::core::util
