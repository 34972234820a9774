// The upper builder's control (paper §3, §3.2.4): one thread context and its
// stack, no multithreading. Builds the top of the tree in DRAM until a node
// fits a subtree builder (the hand-off threshold), then has that node streamed
// into an idle subtree builder and goes on; stalls when none is idle.
#pragma once

#include "core/aabb.h"
#include "params/hw_config.h"
#include "protocol/handoff.h"
#include "protocol/tokens.h"
#include "sim/activity.h"
#include "sim/clock_domain.h"
#include "sim/fifo_inputs.h"
#include "units/node_schedule.h"

#include <systemc>

#include <string>
#include <vector>

namespace bvh::hw {

class UpperControl : public sc_core::sc_module {
public:
    sc_core::sc_vector<sc_core::sc_fifo_out<UpperJob>> out_job;  // one per RAM pair
    sc_core::sc_vector<sc_core::sc_fifo_in<PuDone>> in_done;
    sc_core::sc_vector<sc_core::sc_fifo_in<SplitTok>> in_split;  // the SAH calculator pair: left, right
    sc_core::sc_vector<sc_core::sc_fifo_in<uint32_t>> in_idle;   // one per subtree builder
    sc_core::sc_fifo_out<NodeRec> out_node{"out_node"};          // upper nodes, upper numbering

    struct Stats {
        uint64_t jobs[kJobKinds] = {};  // by JobKind; hand-offs are `handoffs`
        uint64_t inner_nodes = 0, handoffs = 0, oversize_leaves = 0, centre_fallbacks = 0;
        uint64_t idle_wait_cycles = 0;  // stalled: no subtree builder idle
        uint64_t sah_wait_cycles = 0;   // between the partition's end and its split results
        unsigned max_stack_depth = 0;
        uint64_t finish_cycle = 0;  // last hand-off issued and every subtree builder idle again
        // The phases of the last build (DESIGN.md: the report names what limits
        // each): upper levels alone until the first hand-off starts, the
        // parallel phase until the last hand-off ends, then the tail.
        uint64_t start_cycle = 0, first_handoff_cycle = 0, last_handoff_cycle = 0;
        // Cycles of the last build by what held the upper builder up: its own
        // units (streaming, SAH, control), a DRAM channel's read data (indexed by
        // channel; the pair that finished a job last decides), or the subtree
        // builders (none idle for a hand-off, and the tail).
        uint64_t limited_by_upper = 0, limited_by_subtrees = 0;
        std::vector<uint64_t> limited_by_channel;
    };

    UpperControl(const sc_core::sc_module_name& name, const HwConfig& cfg, const sim::ClockDomain& clk);

    // Starts a build (the START register): how many primitives each pair's
    // first RAM holds, and the scene's AABB. May be called before simulation.
    void start(const std::vector<uint32_t>& per_pair, const core::Aabb& box);
    const Stats& stats() const { return m_stats; }
    void set_activity_sink(sim::ActivitySink* s) { m_activity = s; }
    bool finished() const { return m_finished; }
    std::string state() const;

private:
    // A small node (at most the threshold) is handed off; an oversize one is
    // a leaf the upper builder writes itself.
    using State = NodeStep;
    using Node = ControlNode;

    void run();
    void build();
    // Issues node n's job to every pair and waits for them (and for the SAH
    // pair, for the kinds that bin); a hand-off feeds subtree builder `builder`.
    void run_job(const Node& n, JobKind kind, bool handoff = false, unsigned builder = 0);
    // One step of node n (its state): true when n is done and the next node
    // comes off the stack.
    bool advance(Node& n, bool first_handoff);
    void hand_off(const Node& n, bool first);  // to an idle subtree builder
    void split(Node& n);                       // partition; n becomes its left child
    unsigned wait_for_idle_builder();
    void take_idle();  // every idle tag waiting, without blocking

    const HwConfig& m_cfg;
    const sim::ClockDomain& m_clk;
    Node m_root;
    uint32_t m_prims = 0, m_next_id = 0;
    ThreadJob m_job;
    SplitTok m_result[2];
    uint32_t m_left_count[kMaxNodeRanges] = {};
    std::vector<bool> m_idle;
    unsigned m_busy_builders = 0;
    std::vector<Node> m_stack;
    bool m_stack_overflow = false;  // the build stopped: a split's right child did not fit the stack
    bool m_finished = false, m_pending = false;
    uint64_t m_last_job_end = 0;
    sc_core::sc_event m_start_event;
    sim::InputWait m_any_idle;  // in_idle: a subtree builder became idle
    std::string m_waiting = "not started";
    Stats m_stats;
    sim::ActivitySink* m_activity = nullptr;
};

}  // namespace bvh::hw
