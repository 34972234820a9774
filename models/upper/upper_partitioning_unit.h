// The upper builder's partitioning unit for one RAM pair (paper §3.2.4): the
// subtree builder's unit with the RAM pair in place of the buffer pair. It reads
// its share of a node from one channel of the pair in bursts (a few bursts
// ahead), writes the partitioned primitives to the other channel through a
// lower and an upper address register, buffering the writes into bursts, and
// feeds its binning units on the way. It also streams nodes into subtree
// builders (hand-off) and, for the rare leaf too big for any subtree builder,
// writes the primitive IDs to the tree writer.
#pragma once

#include "core/prim_ref.h"
#include "memory/mem_port.h"
#include "params/hw_config.h"
#include "protocol/handoff.h"
#include "protocol/tokens.h"
#include "sim/activity.h"
#include "sim/clock_domain.h"
#include "sim/quantum_keeper.h"

#include <systemc>

#include <deque>
#include <memory>
#include <vector>

namespace bvh::hw {

class UpperPartitioningUnit : public sc_core::sc_module {
public:
    sc_core::sc_fifo_in<UpperJob> in_job{"in_job"};
    sc_core::sc_fifo_out<PuDone> out_done{"out_done"};
    sc_core::sc_vector<sc_core::sc_fifo_out<PrimTok>> out_prims{"out_prims", 3};
    sc_core::sc_fifo_out<HandoffRun> out_handoff{"out_handoff"};
    sc_core::sc_fifo_out<IdTok> out_ids{"out_ids"};
    mem::MemPort mem_a, mem_b;  // channel 2r (side 0) and 2r + 1 (side 1)

    struct Stats {
        uint64_t jobs = 0, prims = 0;
        uint64_t busy_cycles = 0;        // cycles producing a primitive
        uint64_t dram_stall_cycles = 0;  // waiting for read data
        uint64_t read_bursts = 0, write_bursts = 0;
        uint64_t write_stall_cycles = 0;  // waiting for a free write buffer entry
    };

    // `slots`: the largest share of a node this unit can hold (primitives).
    UpperPartitioningUnit(const sc_core::sc_module_name& name, unsigned pair, const HwConfig& cfg,
                          const sim::ClockDomain& clk, std::size_t slots, unsigned initiator_a, unsigned initiator_b);
    const Stats& stats() const { return m_stats; }
    void set_activity_sink(sim::ActivitySink* s) { m_activity = s; }
    // Where this pair's two RAMs are (the SCENE and SCRATCH address registers).
    void set_bases(uint64_t a, uint64_t b) {
        mem_a.set_base(a);
        mem_b.set_base(b);
    }

private:
    // One pass over the node's share: bursts read with read-ahead, `visit(prim, cycle)`
    // called for each primitive at the cycle it is processed. Returns the cycle
    // after the last one.
    template <class Visit>
    uint64_t stream(uint8_t side, uint32_t lo, uint32_t hi, uint64_t t0, Visit&& visit);
    void run();
    // What the unit does for a job: the subtree builder's four kinds, in
    // JobKind's order, and the upper builder's own hand-off.
    enum class Work : uint8_t { setup, partition, rebin, leaf, handoff };
    static_assert(int(JobKind::leaf) == int(Work::leaf) && kJobKinds == int(Work::handoff));
    // This unit's share of a job's node, [lo, hi) in its RAMs, and the cycle
    // its first primitive may be read (after the thread switch).
    struct Share {
        uint32_t lo = 0, hi = 0;
        uint64_t t0 = 0;
    };
    // One function per kind of work; each returns the cycle after its last primitive.
    uint64_t bin_only(const ThreadJob& job, const Share& share);  // setup, rebin
    // `writes_done`: raised to the last write's completion; `left_count`: primitives that went left.
    uint64_t partition(const ThreadJob& job, const Share& share, uint64_t& writes_done, uint32_t& left_count);
    uint64_t hand_off(const UpperJob& job, const Share& share);
    uint64_t write_ids(const ThreadJob& job, const Share& share);         // an oversize leaf
    void send(const PrimTok& tok);                                        // to the three binning units
    void keep(std::vector<core::PrimRef>& side, const core::PrimRef& p);  // within the reserve, or an error
    // Records on their way to or from DRAM: the data and its side-band bytes,
    // `count` records of them in use. Cleared by count alone: the bytes stay
    // allocated and zeroed where encode_prim never writes (a record's padding),
    // so the next records are encoded in place without growing the vectors.
    struct Records {
        std::vector<uint8_t> data, band;
        uint32_t count = 0;
        void clear() { count = 0; }
    };
    void append(Records& r, const core::PrimRef& p) const;
    uint64_t write_burst(uint8_t side, uint32_t first, const Records& recs, uint64_t at);
    mem::MemPort& port(uint8_t side) { return side ? mem_b : mem_a; }
    sc_core::sc_time offset(uint64_t cycle) const;
    void sync(uint64_t cycle);  // detailed level: wait for `cycle` now

    const unsigned m_pair;
    const HwConfig& m_cfg;
    const sim::ClockDomain& m_clk;
    const unsigned m_rec, m_band, m_per_burst;  // record bytes, its side-band bytes, records per burst
    const bool m_detailed;
    const std::size_t m_slots;                   // right-side tokens use slots [m_slots, 2 m_slots)
    std::vector<core::PrimRef> m_left, m_right;  // this job's primitives, for the binning units
    std::vector<uint8_t> m_burst;
    std::vector<uint64_t> m_ready, m_done_at;
    std::deque<uint64_t> m_writes;  // completion cycles of the posted write bursts
    uint64_t m_hold = 0;            // a full write buffer holds processing until this cycle
    uint64_t m_write_stall = 0;     // of the current job
    sim::QuantumKeeper m_quantum;   // transaction level: how far ahead of simulation time it may run
    Stats m_stats;
    sim::ActivitySink* m_activity = nullptr;
};

}  // namespace bvh::hw
