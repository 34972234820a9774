// Partitioning unit (paper §3.1, §3.2.1-3.2.2): reads its share of the current
// node from one buffer of its pair and writes it, partitioned by the split, into
// the opposite buffer through a lower and an upper address register, feeding
// every primitive to its three binning units on the way. For a leaf it writes the
// primitive IDs to its output FIFO instead. One primitive per cycle.
#pragma once

#include "sim/clock_domain.h"
#include "subtree/buffer_pair.h"
#include "subtree/subtree_config.h"
#include "subtree/tokens.h"

#include <systemc>

namespace bvh::hw {

class PartitioningUnit : public sc_core::sc_module {
public:
    sc_core::sc_fifo_in<PuJob> in_job{"in_job"};
    sc_core::sc_fifo_out<PuDone> out_done{"out_done"};
    sc_core::sc_vector<sc_core::sc_fifo_out<PrimTok>> out_prims{"out_prims", 3};  // x, y, z binning units
    sc_core::sc_fifo_out<IdTok> out_ids{"out_ids"};

    struct Stats {
        uint64_t jobs = 0;
        uint64_t busy_cycles = 0;   // cycles producing a primitive (read + write or ID)
        uint64_t switch_cycles = 0; // thread switches and register loads
        uint64_t wait_cycles = 0;   // idle, waiting for the next thread's split
        uint64_t prims_partitioned = 0, prims_binned_only = 0, ids_written = 0;
    };

    PartitioningUnit(const sc_core::sc_module_name& name, unsigned index, const SubtreeConfig& cfg,
                     const sim::ClockDomain& clk, BufferPair& buffers);
    const Stats& stats() const { return m_stats; }

private:
    void run();
    void stream(const PuJob& j, uint8_t side, uint32_t lo, uint32_t n);  // setup / rebin
    uint32_t partition(const PuJob& j);                                   // returns the left count
    void write_ids(const PuJob& j);
    void send(const PrimTok& t);
    void work(uint64_t cycles);

    const unsigned m_index;
    const SubtreeConfig& m_cfg;
    const sim::ClockDomain& m_clk;
    BufferPair& m_buf;
    Stats m_stats;
};

}  // namespace bvh::hw
