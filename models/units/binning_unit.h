// Binning unit (paper §3.1, §3.2.2), one per axis per partitioning unit: bins the
// centre of each primitive's AABB into the AABB of the child it goes to (left or
// right, multiplexed per primitive) with the shared bin-index function, and
// hands the bins to the SAH calculator pair of the primitive's thread. Pipelined:
// one primitive per cycle, binning_latency_cycles deep.
//
// Simulated without a process of its own: the partitioning unit writes each
// run through the input's export (a FIFO interface), and the unit bins it in
// the writer's process, books itself with a busy-until register (a run starts
// when it arrives or when the previous one is through) and passes the bins on
// at once with the cycle its last bin is ready (BinnedTok::ready), which is all
// the SAH calculator times from. The cycles are those of a unit that waits out
// each run; the FIFO channel and the process switches are not.
#pragma once

#include "params/subtree_config.h"
#include "protocol/tokens.h"
#include "sim/clock_domain.h"

#include <systemc>

#include <vector>

namespace bvh::hw {

class BinningUnit : public sc_core::sc_module {
public:
    sc_core::sc_export<sc_core::sc_fifo_out_if<PrimTok>> in_prims{"in_prims"};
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
    // The FIFO interface the input offers its partitioning unit; never full
    // (the unit keeps up with one primitive per cycle).
    class Input : public sc_core::sc_fifo_out_if<PrimTok> {
    public:
        explicit Input(BinningUnit& unit) : m_unit(unit) {}
        bool nb_write(const PrimTok& t) override {
            m_unit.take(t);
            return true;
        }
        void write(const PrimTok& t) override { m_unit.take(t); }
        int num_free() const override { return 1; }
        const sc_core::sc_event& data_read_event() const override { return m_unit.m_never; }

    private:
        BinningUnit& m_unit;
    };

    void take(const PrimTok& t);  // bins one run and passes it on
    // Bins one token into m_bins and books the unit; returns the ready cycle.
    uint64_t bin(const PrimTok& t);

    const unsigned m_pu, m_axis;
    const SubtreeConfig& m_cfg;
    const sim::ClockDomain& m_clk;
    // Bin of the primitive in each slot (for a subtree builder side * capacity + address): the
    // SAH calculator reads the run it was handed from here.
    std::vector<uint8_t> m_bins;
    uint64_t m_busy_until = 0;  // first cycle the unit can start another run
    Input m_input{*this};
    sc_core::sc_event m_never;
    Stats m_stats;
};

}  // namespace bvh::hw
