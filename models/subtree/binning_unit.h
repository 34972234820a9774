// Binning unit (paper §3.1, §3.2.2), one per axis per partitioning unit: bins the
// centre of each primitive's AABB into the AABB of the child it goes to (left or
// right, multiplexed per primitive) with the shared bin-index function, and
// hands the bins to the SAH calculator pair of the primitive's thread. Pipelined:
// one primitive per cycle, binning_latency_cycles deep.
//
// Simulated as an SC_METHOD with a busy-until register instead of a thread that
// waits out each run: a run starts when it arrives or when the previous one is
// through, and its token leaves at once carrying the cycle its last bin is
// ready (BinnedTok::ready), which is all the SAH calculator times from. The
// cycles are those of the waiting thread; the process switches are not.
#pragma once

#include "sim/clock_domain.h"
#include "subtree/subtree_config.h"
#include "subtree/tokens.h"

#include <systemc>

#include <vector>

namespace bvh::hw {

class BinningUnit : public sc_core::sc_module {
public:
    sc_core::sc_fifo_in<PrimTok> in_prims{"in_prims"};
    // One channel to each SAH calculator: index 2 * thread + (0 left, 1 right).
    sc_core::sc_vector<sc_core::sc_fifo_out<BinnedTok>> out_binned;

    struct Stats {
        uint64_t prims = 0;
        uint64_t busy_cycles = 0;
    };

    // `slots`: primitive slots the feeding unit addresses (PrimTok::slot).
    BinningUnit(const sc_core::sc_module_name& name, unsigned pu, unsigned axis, const SubtreeConfig& cfg,
                const sim::ClockDomain& clk, std::size_t slots);
    const Stats& stats() const { return m_stats; }

private:
    void run();
    // Bins one token into m_bins and books the unit; returns the ready cycle.
    uint64_t bin(const PrimTok& t);
    bool forward();  // the pending outputs; false while an output FIFO is full

    const unsigned m_pu, m_axis;
    const SubtreeConfig& m_cfg;
    const sim::ClockDomain& m_clk;
    // Bin of the primitive in each slot (for a subtree builder side * capacity + address): the
    // SAH calculator reads the run it was handed from here.
    std::vector<uint8_t> m_bins;
    uint64_t m_busy_until = 0;  // first cycle the unit can start another run
    // The token being forwarded and its sides still to write (a full FIFO holds it).
    PrimTok m_pending;
    uint64_t m_pending_ready = 0;
    int m_pending_side = 2;  // 2: nothing pending
    Stats m_stats;
};

}  // namespace bvh::hw
