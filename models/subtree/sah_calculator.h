// SAH calculator (paper §3.2.5, Fig. 2): one buffer/accumulator block per
// binning-unit group, three accumulators (x, y, z) per block; after the last
// primitive of a node the blocks dump their bins in order into the per-axis merge
// units (2), three SAH evaluators sweep the B-1 boundaries (3), and the global
// minimum is the split, with the children's AABBs and counts. Calculators come in
// left/right pairs, one pair per thread (§3.2.2-3.2.3).
//
// Simulated as an SC_METHOD statically sensitive to its inputs (no dynamic
// or-list per wait): it accumulates what has arrived, and once every binning
// unit has closed the node it sleeps until the result is due and writes it.
#pragma once

#include "core/bins.h"
#include "sim/clock_domain.h"
#include "subtree/subtree_config.h"
#include "subtree/tokens.h"

#include <systemc>

#include <vector>

namespace bvh::hw {

class SahCalculator : public sc_core::sc_module {
public:
    // One channel from each binning unit: index 3 * partitioning unit + axis.
    sc_core::sc_vector<sc_core::sc_fifo_in<BinnedTok>> in_binned;
    sc_core::sc_fifo_out<SplitTok> out_split{"out_split"};

    struct Stats {
        uint64_t prims = 0;
        uint64_t evaluations = 0;
        uint64_t busy_cycles = 0;  // accumulating, dumping and evaluating
    };

    SahCalculator(const sc_core::sc_module_name& name, unsigned thread, bool right,
                  const SubtreeConfig& cfg, const sim::ClockDomain& clk);
    const Stats& stats() const { return m_stats; }

private:
    void run();
    void start_node();
    bool accumulate();  // reads every input; true when all of them closed the node
    void evaluate();    // the split of the node accumulated, into m_out at m_due


    const unsigned m_thread;
    const bool m_right;
    const SubtreeConfig& m_cfg;
    const sim::ClockDomain& m_clk;
    core::BinSet m_acc;
    std::vector<uint64_t> m_block_free;  // cycle at which each accumulator is free
    unsigned m_closed = 0;               // inputs that closed the current node
    const ThreadJob* m_job = nullptr;
    bool m_evaluated = false;  // m_out holds the node's result, due at m_due
    SplitTok m_out;
    uint64_t m_due = 0;
    Stats m_stats;
};

}  // namespace bvh::hw
