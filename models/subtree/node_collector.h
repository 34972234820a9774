// Node collector (paper §3.2.1: "Nodes and primitive IDs are then collected from
// these FIFOs and written out to RAM"): the subtree builder's end of its output
// FIFOs when it runs alone. It drains the node FIFO of the main control and the
// primitive-ID FIFOs of the partitioning units and assembles the subtree. Bytes
// are counted in the layout of the DRAM tree (node record kNodeBytes, ID
// kIdBytes); writing them into DRAM is builder/dram_tree_writer's job.
#pragma once

#include "core/bvh.h"
#include "params/subtree_config.h"
#include "protocol/tokens.h"
#include "sim/clock_domain.h"

#include <systemc>

#include <vector>

namespace bvh::hw {

class NodeCollector : public sc_core::sc_module {
public:
    sc_core::sc_fifo_in<NodeRec> in_node{"in_node"};
    sc_core::sc_vector<sc_core::sc_fifo_in<IdTok>> in_ids;  // one per partitioning unit

    // A node record is 32 bytes (six float32 bounds, two 32-bit words:
    // children or first/count) and an ID 4 (memory/tree_layout.h); the writer
    // moves subtree.collector_bytes_per_cycle a cycle (an assumption, 24 by
    // default: SubtreeConfig). A record takes whole words (two at 24); a
    // leaf's IDs are packed into words (six to a word at 24).
    static constexpr unsigned kNodeBytes = 32, kIdBytes = 4;

    struct Stats {
        uint64_t nodes = 0, ids = 0, bytes = 0, busy_cycles = 0;
        uint64_t done_cycle = 0;
    };

    NodeCollector(const sc_core::sc_module_name& name, const SubtreeConfig& cfg, const sim::ClockDomain& clk);

    const sc_core::sc_event& done_event() const { return m_done; }
    bool done() const { return m_finished; }
    // The subtree, nodes indexed by id, root 0. Valid once done().
    core::Bvh take_tree();
    const Stats& stats() const { return m_stats; }

private:
    void run();

    const sim::ClockDomain& m_clk;
    const unsigned m_bytes_per_cycle;
    std::vector<core::BvhNode> m_nodes;
    std::vector<std::vector<uint32_t>> m_leaf_ids;  // by node id
    sc_core::sc_event m_done;
    bool m_finished = false;
    Stats m_stats;
};

}  // namespace bvh::hw
