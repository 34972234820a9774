// Primitive-buffer pair (paper §3.1, Fig. 1b): two single-ported on-chip RAMs of
// `capacity` primitive words each, hard-wired to one partitioning unit. One word
// per cycle per port, one cycle latency (§4: Xilinx Block RAM, 216-bit words).
// The owning partitioning unit accounts the port timing; the pair keeps the
// storage and counts every access per port.
#pragma once

#include "core/prim_ref.h"

#include <systemc>

#include <cstdint>
#include <vector>

namespace bvh::hw {

class BufferPair : public sc_core::sc_module {
public:
    BufferPair(const sc_core::sc_module_name& name, unsigned capacity);

    unsigned capacity() const { return m_capacity; }
    const core::PrimRef& read(unsigned side, uint32_t addr) {
        ++m_reads[side];
        return m_ram[side][check(addr)];
    }
    void write(unsigned side, uint32_t addr, const core::PrimRef& p) {
        ++m_writes[side];
        m_ram[side][check(addr)] = p;
    }
    // Bulk forms for the transaction level: the same counts, one call.
    const core::PrimRef* read_run(unsigned side, uint32_t addr, uint32_t n) {
        m_reads[side] += n;
        return n ? &m_ram[side][check(addr + n - 1) - (n - 1)] : nullptr;
    }
    core::PrimRef* write_run(unsigned side, uint32_t addr, uint32_t n) {
        m_writes[side] += n;
        return n ? &m_ram[side][check(addr + n - 1) - (n - 1)] : nullptr;
    }
    const core::PrimRef* at(unsigned side, uint32_t addr) const { return &m_ram[side][addr]; }

    uint64_t reads(unsigned side) const { return m_reads[side]; }
    uint64_t writes(unsigned side) const { return m_writes[side]; }

private:
    uint32_t check(uint32_t addr) const;

    unsigned m_capacity;
    std::vector<core::PrimRef> m_ram[2];
    uint64_t m_reads[2] = {0, 0}, m_writes[2] = {0, 0};
};

}  // namespace bvh::hw
