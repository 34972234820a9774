// Binning unit (paper §3.1, §3.2.2), one per axis per partitioning unit: bins the
// centre of each primitive's AABB into the AABB of the child it goes to (left or
// right, multiplexed per primitive) with the shared bin-index function, and
// hands the bins to the SAH calculator pair of the primitive's thread. Pipelined:
// one primitive per cycle, binning_latency_cycles deep.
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

    const unsigned m_pu, m_axis;
    const SubtreeConfig& m_cfg;
    const sim::ClockDomain& m_clk;
    // Bin of the primitive in each slot (for a subtree builder side * capacity + address): the
    // SAH calculator reads the run it was handed from here.
    std::vector<uint8_t> m_bins;
    Stats m_stats;
};

}  // namespace bvh::hw
