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
#include "sim/run_progress.h"
#include "traversal/ray_query.h"
#include "traversal/traversal_config.h"

#include <systemc>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace bvh::vp {

// The stub's rays for a scene box, in order: the camera's, then the random ones
// (deterministic: the same rays for the same box and configuration).
void for_each_traversal_ray(const TraversalConfig& cfg, const core::Aabb& scene,
                            const std::function<void(const Ray&)>& visit);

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
    // The first pass's figures (a single pass: the whole traversal).
    const TraversalReport& report() const { return m_passes.empty() ? m_report : m_passes.front(); }
    bool finished() const { return m_finished; }
    // Fires when a pass's last ray is traced (its tree buffer is free again).
    const sc_core::sc_event& done_event() const { return m_done; }

    // Several passes, one per frame (a tree and the geometry it was built
    // from, which must live until the pass is done): queued, traced in order;
    // finished() when `passes` are done. Without it, one pass on start_on().
    void expect_passes(unsigned passes) { m_expected = passes; }
    void enqueue(uint64_t tree_address, const std::vector<glm::vec3>* vertices, const std::vector<uint32_t>* indices);
    const std::vector<TraversalReport>& passes() const { return m_passes; }
    // While a build runs (START to its interrupt), the stub syncs after every
    // read, whatever its quantum: at the transaction level the channels serve
    // in arrival order, so a read booked ahead of simulation time would hold
    // the build's requests of earlier cycles up (the bound: at most one read
    // ahead of simulation time). At the detailed level the channels are time
    // ordered and this changes only host time.
    void set_build_running(bool running) { m_build_running = running; }
    // Where to store the reads so far, for a progress display.
    void set_progress(sim::RunProgress* p) { m_progress = p; }

private:
    void run();
    Hit trace(const Ray& r);  // through the tree in DRAM
    Hit brute_force(const Ray& r) const;
    void fetch(uint64_t offset, void* data, uint32_t bytes);

    const TraversalConfig m_cfg;
    const sim::ClockDomain& m_clk;
    uint64_t m_base;
    const uint32_t m_max_read;  // longest read the memory takes (a DRAM burst), bytes
    void trace_pass();
    const std::vector<glm::vec3>* m_vertices;
    const std::vector<uint32_t>* m_indices;
    const sc_core::sc_event* m_start = nullptr;
    struct Pending {
        uint64_t tree;
        const std::vector<glm::vec3>* vertices;
        const std::vector<uint32_t>* indices;
    };
    std::vector<Pending> m_queue;  // passes waiting, oldest first
    sc_core::sc_event m_queued;
    unsigned m_expected = 0;  // 0: one pass on m_start
    std::vector<TraversalReport> m_passes;
    sim::QuantumKeeper m_quantum;  // its local time ahead of simulation (temporal decoupling)
    uint32_t m_nodes = 0, m_prims = 0, m_ids_offset = 0;
    TraversalReport m_report;
    bool m_finished = false;
    sc_core::sc_event m_done;
    sim::RunProgress* m_progress = nullptr;
    bool m_build_running = false;
};

}  // namespace bvh::vp
