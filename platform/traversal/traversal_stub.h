// The traversal stub of the virtual platform (DESIGN.md "Platform"): a TLM
// initiator that, once started, reads the finished tree from DRAM in the
// documented layout (memory/tree_layout.h) node by node as rays need them,
// traces primary rays of a camera framing the scene and random rays, checks the
// closest hit of a sample against brute force, and counts its own traffic.
// Each node or ID fetch is one dependent DRAM read (a leaf's IDs several, none
// longer than the channel's burst): the traversal's time is the chain of their
// latencies.
#pragma once

#include "core/aabb.h"
#include "memory/mem_port.h"
#include "sim/clock_domain.h"
#include "sim/quantum_keeper.h"
#include "traversal/ray_query.h"
#include "traversal/traversal_config.h"

#include <systemc>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace bvh::vp {

class TraversalStub : public sc_core::sc_module {
public:
    mem::MemPort mem;  // to the channel that holds the tree

    // `max_read_bytes`: the longest transaction the memory accepts (the DRAM
    // channel's burst); longer fetches are cut into reads of at most this.
    TraversalStub(const sc_core::sc_module_name& name, const TraversalConfig& cfg, const sim::ClockDomain& clk,
                  unsigned initiator, uint64_t tree_base, const std::vector<glm::vec3>& vertices,
                  const std::vector<uint32_t>& indices, uint32_t max_read_bytes);

    // Traversal starts when this event fires (the builder's done interrupt).
    void start_on(const sc_core::sc_event& e) { m_start = &e; }
    // Where the tree is, in the stub's memory map (set before the start event).
    void set_tree_address(uint64_t a) { m_base = a; }
    const TraversalReport& report() const { return m_report; }
    bool finished() const { return m_finished; }
    // Fires when the last ray is traced (the tree buffer is free again).
    const sc_core::sc_event& done_event() const { return m_done; }

private:
    void run();
    Hit trace(const Ray& r);  // through the tree in DRAM
    Hit brute_force(const Ray& r) const;
    void fetch(uint64_t offset, void* data, uint32_t bytes);
    // The camera rays, then the random rays, in order.
    void for_each_ray(const core::Aabb& scene, const std::function<void(const Ray&)>& visit) const;

    const TraversalConfig m_cfg;
    const sim::ClockDomain& m_clk;
    uint64_t m_base;
    const uint32_t m_max_read;  // longest read the memory takes (a DRAM burst), bytes
    const std::vector<glm::vec3>& m_vertices;
    const std::vector<uint32_t>& m_indices;
    const sc_core::sc_event* m_start = nullptr;
    sim::QuantumKeeper m_quantum;  // its local time ahead of simulation (temporal decoupling)
    uint32_t m_nodes = 0, m_prims = 0, m_ids_offset = 0;
    TraversalReport m_report;
    bool m_finished = false;
    sc_core::sc_event m_done;
};

}  // namespace bvh::vp
