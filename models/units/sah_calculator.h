// SAH calculator (paper §3.2.5, Fig. 2): one buffer/accumulator block per
// binning-unit group, three accumulators (x, y, z) per block; after the last
// primitive of a node the blocks dump their bins in order into the per-axis merge
// units (2), three SAH evaluators sweep the B-1 boundaries (3), and the global
// minimum is the split, with the children's AABBs and counts. Calculators come in
// left/right pairs, one pair per thread (§3.2.2-3.2.3).
//
// Simulated as an SC_METHOD: the binning units write their tokens straight into
// the accumulators through the inputs' exports (a FIFO interface that is never
// full: the accumulators take a run as it streams in, and a thread has one job
// in flight, so the next node's tokens come only after the result has left).
// Once every binning unit has closed the node the result is computed, and the
// method wakes when it is due (the last bin's ready cycle + dump + evaluation)
// to write it. No FIFO channel and no process switch per token.
#pragma once

#include "core/bins.h"
#include "params/subtree_config.h"
#include "protocol/tokens.h"
#include "sim/clock_domain.h"

#include <systemc>

#include <memory>
#include <vector>

namespace bvh::hw {

class SahCalculator : public sc_core::sc_module {
public:
    // One input from each binning unit: index 3 * partitioning unit + axis.
    sc_core::sc_vector<sc_core::sc_export<sc_core::sc_fifo_out_if<BinnedTok>>> in_binned;
    sc_core::sc_fifo_out<SplitTok> out_split{"out_split"};

    struct Stats {
        uint64_t prims = 0;
        uint64_t evaluations = 0;
        uint64_t busy_cycles = 0;  // accumulating, dumping and evaluating
    };

    SahCalculator(const sc_core::sc_module_name& name, unsigned thread, bool right, const SubtreeConfig& cfg,
                  const sim::ClockDomain& clk);
    const Stats& stats() const { return m_stats; }

private:
    // The FIFO interface an input offers its binning unit.
    class Input : public sc_core::sc_fifo_out_if<BinnedTok> {
    public:
        Input(SahCalculator& calc, unsigned index) : m_calc(calc), m_index(index) {}
        bool nb_write(const BinnedTok& t) override {
            m_calc.take(m_index, t);
            return true;
        }
        void write(const BinnedTok& t) override { m_calc.take(m_index, t); }
        int num_free() const override { return 1; }  // never full
        const sc_core::sc_event& data_read_event() const override { return m_calc.m_never; }

    private:
        SahCalculator& m_calc;
        const unsigned m_index;
    };

    void run();
    void start_node();
    void take(unsigned input, const BinnedTok& t);  // accumulates one token
    void evaluate();                                // the split of the node accumulated, into m_out at m_due

    const unsigned m_thread;
    const bool m_right;
    const SubtreeConfig& m_cfg;
    const sim::ClockDomain& m_clk;
    core::BinSet m_acc;
    std::vector<uint64_t> m_block_free;  // cycle at which each accumulator is free
    std::vector<std::unique_ptr<Input>> m_inputs;
    sc_core::sc_event m_result_due, m_never;
    unsigned m_closed = 0;  // inputs that closed the current node
    const ThreadJob* m_job = nullptr;
    bool m_evaluated = false;  // m_out holds the node's result, due at m_due
    SplitTok m_out;
    uint64_t m_due = 0;
    Stats m_stats;
};

}  // namespace bvh::hw
