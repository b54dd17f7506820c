#include "core/io/FrameHeap.h"

#include <malloc.h>

namespace coart {

void keepHeapForFrames()
{
    // glibc's DEFAULT_MMAP_THRESHOLD_MAX on 64-bit systems, and its dynamic rule's trim threshold (twice that).
    // Setting them fixes them: the dynamic adjustment stops, from the fast state on.
    constexpr int kMmapThreshold = 32 * 1024 * 1024;
    mallopt(M_MMAP_THRESHOLD, kMmapThreshold);
    mallopt(M_TRIM_THRESHOLD, 2 * kMmapThreshold);
}

} // namespace coart
