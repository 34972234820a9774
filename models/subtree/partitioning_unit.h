// Partitioning unit (paper §3.1, §3.2.1-3.2.2): reads its share of the current
// node from one buffer of its pair and writes it, partitioned by the split, into
// the opposite buffer through a lower and an upper address register, feeding
// every primitive to its three binning units on the way. For a leaf it writes the
// primitive IDs to its output FIFO instead. One primitive per cycle.
//
// At the detailed level an SC_THREAD streams one primitive per cycle. At the
// transaction level a job is one token per binning unit, so the unit is an
// SC_METHOD stepping through the same waits with next_trigger (job arrival,
// the thread switch and the job's cycles in one, a full ID FIFO): the same
// cycles without a thread's context switch at each of them.
#pragma once

#include "params/subtree_config.h"
#include "protocol/tokens.h"
#include "sim/clock_domain.h"
#include "subtree/buffer_pair.h"

#include <systemc>

#include <vector>

namespace bvh::hw {

class PartitioningUnit : public sc_core::sc_module {
public:
    sc_core::sc_fifo_in<PuJob> in_job{"in_job"};
    sc_core::sc_fifo_out<PuDone> out_done{"out_done"};
    sc_core::sc_vector<sc_core::sc_fifo_out<PrimTok>> out_prims{"out_prims", 3};  // x, y, z binning units
    sc_core::sc_fifo_out<IdTok> out_ids{"out_ids"};

    struct Stats {
        uint64_t jobs = 0;
        uint64_t busy_cycles = 0;    // cycles producing a primitive (read + write or ID)
        uint64_t switch_cycles = 0;  // thread switches and register loads
        uint64_t wait_cycles = 0;    // idle, waiting for the next thread's split
        uint64_t prims_partitioned = 0, prims_binned_only = 0, ids_written = 0;
    };

    PartitioningUnit(const sc_core::sc_module_name& name, unsigned index, const SubtreeConfig& cfg,
                     const sim::ClockDomain& clk, BufferPair& buffers);
    const Stats& stats() const { return m_stats; }

private:
    // Where the transaction-level method is in its job (the thread's waits).
    enum class Step : uint8_t { idle, ids, finishing };

    void run();   // the detailed-level thread
    void step();  // the transaction-level method
    // Setup / rebin and partition: the detailed level streams the primitives
    // one per cycle and returns 0; the transaction level sends each binning
    // unit one token, stamped with the cycle `at` it enters the unit, and
    // returns the cycles the job takes from then.
    uint64_t stream(const PuJob& j, uint8_t side, uint32_t lo, uint32_t n, uint64_t at);
    uint64_t partition(const PuJob& j, uint32_t* left_count, uint64_t at);
    void write_ids(const PuJob& j);  // detailed level: one ID per cycle
    bool write_ids_step();           // transaction level: true once every ID is in the FIFO
    void send(const PrimTok& t);
    void work(uint64_t cycles);

    const unsigned m_index;
    const SubtreeConfig& m_cfg;
    const sim::ClockDomain& m_clk;
    BufferPair& m_buf;
    Stats m_stats;
    // Transaction-level method state: the job in progress and its done token.
    Step m_step = Step::idle;
    PuJob m_job;
    PuDone m_done;
    uint64_t m_idle_from = 0, m_ids_from = 0;
    uint32_t m_ids_next = 0;  // next ID of a leaf job to write
    IdTok m_ids_tok;          // its token, held while the ID FIFO is full
    bool m_ids_held = false;
    std::vector<uint8_t> m_split_bins;  // transaction level: a job's bins on the split axis
};

}  // namespace bvh::hw
