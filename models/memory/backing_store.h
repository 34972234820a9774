// The bytes behind one DRAM channel: one reserved, lazily zeroed region of the
// host's address space (an anonymous private mapping without swap reservation),
// so a multi-gigabyte channel costs only the host pages it touches, and an
// access is pointer arithmetic instead of a page lookup. Never-written bytes
// read as zeros (the kernel's zero page). Where the kernel allows it the region
// asks for transparent huge pages: a 2 MiB fault zeroes what 512 4 KiB faults
// would, which matters when a build streams hundreds of megabytes through DRAM.
// A host with strict overcommit (vm.overcommit_memory = 2) ignores the
// no-reserve flag and counts the whole channel: there a large dram.size_bytes
// is refused (by name) where the host's commit limit is below the channels' sum.
#pragma once

#include <cstdint>
#include <vector>

namespace bvh::mem {

class BackingStore {
public:
    // Granule of pages_touched(): what a channel reports as its footprint in pages.
    static constexpr uint64_t kPageBytes = 64 * 1024;

    // Throws std::runtime_error naming `owner` if the host cannot map `bytes`.
    BackingStore(uint64_t bytes, const char* owner);
    ~BackingStore();
    BackingStore(const BackingStore&) = delete;
    BackingStore& operator=(const BackingStore&) = delete;

    uint64_t size() const { return m_size; }
    // The caller checks [addr, addr + n) against size().
    void write(uint64_t addr, const void* data, uint64_t n);
    void read(uint64_t addr, void* data, uint64_t n) const;
    // 64 KiB pages written at least once.
    uint64_t pages_touched() const { return m_touched_count; }

private:
    uint8_t* m_base = nullptr;
    uint64_t m_size = 0, m_mapped = 0;
    std::vector<bool> m_touched;  // per kPageBytes page
    uint64_t m_touched_count = 0;
};

}  // namespace bvh::mem
