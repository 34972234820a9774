// Main control logic (paper §3.2, §3.2.1, §3.2.3): loads the primitives round-robin
// into one buffer of each pair, runs the initial setup phase, then keeps the
// thread contexts and their wide stacks: one thread at first, a new thread for
// each split's right child until T exist, the partitioning units switched to the
// next thread round-robin instead of stalling for a split.
#pragma once

#include "params/subtree_config.h"
#include "protocol/load_run.h"
#include "protocol/tokens.h"
#include "sim/activity.h"
#include "sim/clock_domain.h"
#include "sim/fifo_inputs.h"
#include "subtree/buffer_pair.h"
#include "subtree/control_timing.h"
#include "units/node_schedule.h"

#include <systemc>

#include <memory>
#include <string>
#include <vector>

namespace bvh::hw {

class MainControl : public sc_core::sc_module {
public:
    sc_core::sc_fifo_in<LoadRun> in_load{"in_load"};
    sc_core::sc_vector<sc_core::sc_fifo_out<PuJob>> out_job;     // one per partitioning unit
    sc_core::sc_vector<sc_core::sc_fifo_in<PuDone>> in_done;     // one per partitioning unit
    sc_core::sc_vector<sc_core::sc_fifo_in<SplitTok>> in_split;  // 2 * thread + side
    sc_core::sc_fifo_out<NodeRec> out_node{"out_node"};
    sc_core::sc_fifo_out<uint32_t> out_idle{"out_idle"};  // the tag of each finished subtree

    struct Stats {
        uint64_t subtrees = 0;
        uint64_t load_cycles = 0;
        uint64_t setup_done_cycle = 0;  // of the last subtree
        uint64_t finish_cycle = 0;      // of the last subtree
        uint64_t busy_cycles = 0;       // from the start of each load to the end of its build
        uint64_t jobs[kJobKinds] = {};  // by JobKind
        uint64_t inner_nodes = 0, leaves = 0, oversize_leaves = 0, centre_fallbacks = 0;
        uint64_t threads_spawned = 0, stack_pushes = 0, stack_pops = 0;
        uint64_t control_busy_cycles = 0;  // the sequencer moving contexts, stack elements, results, nodes
        uint64_t control_wait_cycles = 0;  // a job ready but the sequencer still busy
        unsigned max_stack_depth = 0;
        // (cycle, active threads) at every change: the thread occupancy over time.
        std::vector<std::pair<uint64_t, unsigned>> occupancy;
    };

    MainControl(const sc_core::sc_module_name& name, const SubtreeConfig& cfg, const sim::ClockDomain& clk,
                std::vector<std::unique_ptr<BufferPair>>& buffers);

    const Stats& stats() const { return m_stats; }
    // Spans: each subtree's load and build, under the builder's name.
    void set_activity_sink(sim::ActivitySink* s) { m_activity = s; }
    bool finished() const { return m_finished; }  // idle: no subtree in progress
    uint32_t primitives() const { return m_prims; }
    std::string state() const;  // for a stuck simulation: what each thread waits for

private:
    using NodeState = NodeStep;
    using Node = ControlNode;
    struct Thread {  // a thread context (§3.2.3)
        bool active = false, issued = false;
        Node cur;
        std::vector<Node> stack;  // the wide stack (§3.2.1)
        ThreadJob job;
        unsigned dones = 0, splits = 0;
        uint32_t left_count[kMaxNodeRanges] = {};
        SplitTok result[2];
    };

    void run();
    void build_one();  // one subtree: load, setup, main loop
    void load();
    void issue(unsigned t);
    Thread& thread_of(unsigned t);  // a thread named by a token: checked, an error if out of range
    void bad_token(const char* what, unsigned value, std::size_t count) const;
    void complete(unsigned t);
    bool next_node(Thread& th);  // pops the stack; false when it is empty
    void set_active(unsigned t, bool on);
    void occupy(unsigned cycles);  // books the control sequencer for `cycles`
    void wait_for_control();       // until the sequencer is free

    const ControlTiming m_ct;
    uint64_t m_ctrl_free = 0;        // first cycle the sequencer is free
    unsigned m_threads_created = 0;  // in this subtree (the root's thread counts)

    const SubtreeConfig& m_cfg;
    const sim::ClockDomain& m_clk;
    std::vector<std::unique_ptr<BufferPair>>& m_buffers;
    std::vector<Thread> m_threads;
    unsigned m_active = 0;
    uint32_t m_next_id = 0, m_prims = 0;
    bool m_finished = true;
    uint32_t m_tag = 0;
    uint64_t m_build_start = 0, m_load_start = 0;
    Stats m_stats;
    sim::ActivitySink* m_activity = nullptr;
};

}  // namespace bvh::hw
