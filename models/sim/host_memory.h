// Advice to the host's kernel about the simulator's own large buffers. On a
// virtual machine memory the process touches for the first time is expensive
// (a fault per 4 KiB page, each the hypervisor's too), and a build streams tens
// of megabytes once through buffers such as the upper partitioning units'
// staging vectors and the tree read back from DRAM: transparent huge pages
// make that one fault per 2 MiB. Advice only: without it nothing changes but
// the time. (The DRAM channels' store asks for the same: memory/backing_store.h.)
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace bvh::sim {

// Huge pages under [data, data + bytes) where whole 2 MiB ones fit.
inline void advise_huge_pages(const void* data, std::size_t bytes) {
#ifdef MADV_HUGEPAGE
    constexpr uintptr_t kHuge = uintptr_t(2) << 20;
    const uintptr_t at = reinterpret_cast<uintptr_t>(data);
    const uintptr_t lo = (at + kHuge - 1) & ~(kHuge - 1), hi = (at + bytes) & ~(kHuge - 1);
    if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
#else
    (void)data;
    (void)bytes;
#endif
}

// The same under a vector's capacity (call after reserve()).
template <class T>
void advise_huge_pages(const std::vector<T>& v) {
    advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

}  // namespace bvh::sim
