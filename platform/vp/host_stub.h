// The host of the virtual platform: writes the scene's primitive records into
// DRAM over TLM (timed, in bursts, so its traffic is counted as the host's),
// programs the builder's registers through the same memory map, writes START,
// and waits for the done interrupt; `frames` times (a rebuild per frame, each
// tree to its own output buffer, so a traversal of one frame's tree can run
// while the next frame builds).
#pragma once

#include "builder/builder_component.h"
#include "core/prim_ref.h"
#include "memory/mem_port.h"
#include "sim/clock_domain.h"
#include "sim/quantum_keeper.h"

#include <systemc>

#include <exception>
#include <functional>
#include <vector>

namespace bvh::vp {

struct MemoryMap {
    uint64_t channel_bytes = 0;              // channel c is at [c * channel_bytes, (c + 1) * channel_bytes)
    uint64_t registers = uint64_t(1) << 40;  // the builder's register block
    uint64_t channel(unsigned c) const { return uint64_t(c) * channel_bytes; }
};

class HostStub : public sc_core::sc_module {
public:
    mem::MemPort mem;  // to the memory map (DRAM and registers)

    struct Frame {
        uint64_t start_cycle = 0, done_cycle = 0, tree_address = 0;
    };

    HostStub(const sc_core::sc_module_name& name, const hw::HwConfig& cfg, const MemoryMap& map,
             const std::vector<core::PrimRef>& prims, unsigned frames, const sim::ClockDomain& clk);

    // Where frame k's tree goes (two buffers, alternating) and how far the
    // scene region reaches in each channel.
    uint64_t tree_address(unsigned frame) const;
    uint64_t tree_offset(unsigned frame) const;  // channel-local
    // Called just before frame k's START is written.
    std::function<void(unsigned frame)> on_frame_start;
    // Called when frame k's tree is complete, before the next frame starts.
    std::function<void(unsigned frame, uint64_t tree_address)> on_frame_done;
    // Called in the host's thread before frame k's START, with its tree buffer;
    // it may wait (until that buffer's earlier tree is no longer read).
    std::function<void(unsigned frame)> before_start;
    // Frame k's primitives (an animation: same count, new positions), asked
    // for before its upload; unset, every frame uploads the constructor's.
    std::function<const std::vector<core::PrimRef>&(unsigned frame)> prims_for_frame;

    void irq_from(sc_core::sc_signal_in_if<bool>& irq) { m_irq = &irq; }
    const std::vector<Frame>& frames() const { return m_frames; }
    bool finished() const { return m_finished; }
    // What stopped the host's thread, if anything did: an exception of its
    // own or of a callback (a frame that cannot be evaluated, a tree that
    // cannot be read or checked). It is caught in the thread, the simulation
    // is stopped, and the platform rethrows it after sc_start returns with its
    // own type: SystemC would wrap it as an "uncaught exception" report, and
    // the command could not tell a bad frame (exit 2) from a model error.
    std::exception_ptr failure() const { return m_failure; }

private:
    void run();
    void run_frames();
    void upload(const std::vector<core::PrimRef>& prims);
    void write_reg(uint32_t reg, uint32_t v);
    uint32_t read_reg(uint32_t reg);

    const hw::HwConfig& m_cfg;
    const MemoryMap m_map;
    const std::vector<core::PrimRef>& m_prims;
    const unsigned m_frame_count;
    const sim::ClockDomain& m_clk;
    sc_core::sc_signal_in_if<bool>* m_irq = nullptr;
    sim::QuantumKeeper m_quantum;  // its local time ahead of simulation (temporal decoupling)
    std::vector<Frame> m_frames;
    bool m_finished = false;
    std::exception_ptr m_failure;
};

}  // namespace bvh::vp
