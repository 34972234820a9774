#include "subtree/node_collector.h"

#include "sim/fifo_inputs.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace bvh::hw {

NodeCollector::NodeCollector(const sc_core::sc_module_name& name, const SubtreeConfig& cfg, const sim::ClockDomain& clk)
    : sc_core::sc_module(name),
      in_ids("in_ids", cfg.partitioning_units),
      m_clk(clk),
      m_bytes_per_cycle(cfg.collector_bytes_per_cycle) {
    SC_HAS_PROCESS(NodeCollector);
    SC_THREAD(run);
}

void NodeCollector::run() {
    sim::InputWait inputs;
    inputs << in_node << in_ids;
    bool ended = false;
    uint64_t expected_ids = 0, free_at = 0;
    const uint64_t width = m_bytes_per_cycle;
    auto words = [width](uint64_t bytes) { return (bytes + width - 1) / width; };
    auto account = [&](uint64_t bytes, uint64_t cycles) {
        m_stats.bytes += bytes;
        m_stats.busy_cycles += cycles;
        free_at = std::max(free_at, m_clk.now()) + cycles;
    };
    while (!ended || m_stats.ids < expected_ids) {
        bool got = sim::drain(in_node, [&](const NodeRec& r) {
            if (r.id == NodeRec::kEnd) {
                ended = true;
                expected_ids = r.count;
                return;
            }
            if (r.id >= m_nodes.size()) {
                m_nodes.resize(r.id + 1);
                m_leaf_ids.resize(r.id + 1);
            }
            core::BvhNode& n = m_nodes[r.id];
            n.box = r.box;
            if (r.count == 0) {
                n.left = r.left;
                n.right = r.right;
            } else {
                n.count = r.count;
            }
            ++m_stats.nodes;
            account(kNodeBytes, words(kNodeBytes));
        });
        for (auto& in : in_ids) {
            got |= sim::drain(in, [&](const IdTok& t) {
                if (t.node >= m_leaf_ids.size()) {
                    m_nodes.resize(t.node + 1);
                    m_leaf_ids.resize(t.node + 1);
                }
                // A leaf's IDs are contiguous in the tree, so they pack into the
                // writer's words (six to a word), whatever tokens they came in:
                // a token pays only for the words it starts.
                const uint64_t before = m_leaf_ids[t.node].size();
                for (uint32_t k = 0; k < t.count; ++k) m_leaf_ids[t.node].push_back(t.ids[k]);
                m_stats.ids += t.count;
                account(uint64_t(t.count) * kIdBytes, words((before + t.count) * kIdBytes) - words(before * kIdBytes));
            });
        }
        if (!got && (!ended || m_stats.ids < expected_ids)) inputs.wait();
    }
    m_clk.wait_until(free_at);
    m_stats.done_cycle = m_clk.now();
    m_finished = true;
    m_done.notify(sc_core::SC_ZERO_TIME);
}

core::Bvh NodeCollector::take_tree() {
    core::Bvh bvh;
    bvh.root = 0;
    bvh.nodes = std::move(m_nodes);
    for (std::size_t i = 0; i < bvh.nodes.size(); ++i) {
        core::BvhNode& n = bvh.nodes[i];
        if (!n.is_leaf()) continue;
        std::vector<uint32_t>& ids = m_leaf_ids[i];
        std::sort(ids.begin(), ids.end());
        if (ids.size() != n.count)
            throw std::runtime_error(std::string(name()) + ": leaf " + std::to_string(i) + " announced " +
                                     std::to_string(n.count) + " primitives, " + std::to_string(ids.size()) +
                                     " IDs arrived");
        n.first = static_cast<uint32_t>(bvh.prim_ids.size());
        bvh.prim_ids.insert(bvh.prim_ids.end(), ids.begin(), ids.end());
    }
    return bvh;
}

}  // namespace bvh::hw
