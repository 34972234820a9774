#include "memory/backing_store.h"

#include <sys/mman.h>

#include <cerrno>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>

namespace bvh::mem {

BackingStore::BackingStore(uint64_t bytes, const char* owner) : m_size(bytes) {
    if (bytes == 0) return;
    const long host_page = 4096;  // mmap rounds the length up to whole host pages
    m_mapped = (bytes + host_page - 1) / host_page * host_page;
    void* p = mmap(nullptr, m_mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (p == MAP_FAILED)
        throw std::runtime_error(std::string(owner) + ": cannot reserve " + std::to_string(bytes) +
                                 " bytes of host address space for the channel's contents (" + std::strerror(errno) +
                                 "); lower dram.size_bytes");
    m_base = static_cast<uint8_t*>(p);
    try {
        m_touched.assign((bytes + kPageBytes - 1) / kPageBytes, false);  // after the mapping: it bounds the size
    } catch (const std::bad_alloc&) {
        munmap(m_base, m_mapped);  // the destructor of a half-made store does not run
        throw std::runtime_error(std::string(owner) + ": no host memory for the page map of a " +
                                 std::to_string(bytes) + "-byte channel; lower dram.size_bytes");
    }
#ifdef MADV_HUGEPAGE
    madvise(m_base, m_mapped, MADV_HUGEPAGE);  // advice only: without it the store works with small pages
#endif
}

BackingStore::~BackingStore() {
    if (m_base) munmap(m_base, m_mapped);
}

void BackingStore::write(uint64_t addr, const void* data, uint64_t n) {
    if (n == 0) return;
    std::memcpy(m_base + addr, data, n);
    for (uint64_t page = addr / kPageBytes, last = (addr + n - 1) / kPageBytes; page <= last; ++page)
        if (!m_touched[page]) {
            m_touched[page] = true;
            ++m_touched_count;
        }
}

void BackingStore::read(uint64_t addr, void* data, uint64_t n) const {
    if (n) std::memcpy(data, m_base + addr, n);
}

}  // namespace bvh::mem
