// The tree writer of the whole builder (paper §3.2.1, §4.2: the tree is output
// during construction): collects the node and primitive-ID FIFOs of the upper
// builder and of every subtree builder, gives every node its global index (in
// order of first mention; the root is 0), and writes the tree into DRAM in the
// layout of memory/tree_layout.h, combining consecutive records into bursts.
#pragma once

#include "memory/mem_port.h"
#include "params/hw_config.h"
#include "protocol/tokens.h"
#include "sim/clock_domain.h"
#include "sim/fifo_inputs.h"
#include "sim/run_progress.h"

#include <systemc>

#include <optional>
#include <vector>

namespace bvh::hw {

class DramTreeWriter : public sc_core::sc_module {
public:
    sc_core::sc_fifo_in<NodeRec> in_upper_node{"in_upper_node"};
    sc_core::sc_vector<sc_core::sc_fifo_in<IdTok>> in_upper_ids;  // one per RAM pair
    sc_core::sc_vector<sc_core::sc_fifo_in<NodeRec>> in_node;     // one per subtree builder
    sc_core::sc_vector<sc_core::sc_fifo_in<IdTok>> in_ids;        // builder * P + partitioning unit
    mem::MemPort mem;

    struct Stats {
        uint64_t nodes = 0, ids = 0, bytes = 0, bursts = 0, subtrees = 0;
        uint64_t done_cycle = 0;
        uint64_t stall_cycles = 0;  // waiting for a free write buffer entry
    };

    DramTreeWriter(const sc_core::sc_module_name& name, const HwConfig& cfg, const sim::ClockDomain& clk,
                   unsigned initiator);

    // A build of `prims` primitives starts; its tree goes to address `base`
    // (the OUTPUT address register). May be called before simulation.
    void start(uint32_t prims, uint64_t base);
    bool done() const { return m_done; }
    const sc_core::sc_event& done_event() const { return m_done_event; }
    const Stats& stats() const { return m_stats; }
    uint64_t base() const { return m_base; }
    // Where to store the cycle and the IDs written at each write, for a progress display.
    void set_progress(sim::RunProgress* p) { m_progress = p; }

private:
    struct Source {                    // one subtree builder's current subtree
        std::vector<uint32_t> global;  // local id -> global index (kNone until mentioned)
        bool ended = false, tagged = false;
        uint32_t tag = 0;  // the upper builder's id of the subtree's root (local 0)
        uint32_t expected_ids = 0, ids = 0;
    };
    struct Leaf {
        uint32_t first = 0, filled = 0;
        bool placed = false;  // its record is in: `first` is known
    };
    struct Combiner {  // consecutive writes merged up to one burst
        uint64_t addr = 0;
        uint32_t size = 0;          // bytes held
        std::vector<uint8_t> data;  // sized once: a burst, or one record if that is more
    };

    void run();
    void write_one_tree();
    // One look at every input in a fixed order: the upper builder's nodes and
    // IDs, then each subtree builder's. Returns whether a second look at once
    // could find more.
    bool read_inputs();
    bool read_source(unsigned k, bool& completed);  // subtree builder k's inputs
    uint32_t global_of(std::vector<uint32_t>& map, uint32_t local);
    uint32_t global_of(Source* s, uint32_t local);  // nullptr: the upper builder's numbering
    void report_ids_before_nodes() const;
    void node(Source* s, const NodeRec& r);
    void ids(Source* s, const IdTok& t);
    bool take_ids(sc_core::sc_fifo_in<IdTok>& in, std::optional<IdTok>& next, Source* s);
    void reset_source(Source& s);
    bool leaf_placed(Source* s, uint32_t local) const;
    void put(Combiner& c, uint64_t addr, const uint8_t* data, uint32_t bytes);
    void flush(Combiner& c);

    const HwConfig& m_cfg;
    const sim::ClockDomain& m_clk;
    uint64_t m_base = 0;
    const uint32_t m_burst_bytes;
    uint32_t m_prims = 0, m_next_global = 0, m_next_slot = 0;
    std::vector<uint32_t> m_upper;  // upper id -> global
    std::vector<Source> m_src;
    std::vector<Leaf> m_leaf;  // by global index
    Combiner m_nodes, m_ids;
    uint64_t m_last_done = 0;
    std::vector<uint64_t> m_in_flight;  // completion cycles of the posted writes, sorted (a few)
    // One token read ahead per ID FIFO: a token of a builder's next subtree
    // waits there until the current subtree is complete.
    std::vector<std::optional<IdTok>> m_next_ids, m_next_upper_ids;
    unsigned m_held = 0;  // tokens held there
    bool m_upper_ended = false;
    uint64_t m_subtrees_expected = 0;  // from the upper builder's end record
    sim::RunProgress* m_progress = nullptr;
    bool m_waited = false;  // a write waited for the buffer in this pass
    bool m_done = false, m_pending = false;
    sc_core::sc_event m_done_event, m_start_event;
    uint64_t m_build_ids = 0, m_build_subtrees = 0;
    Stats m_stats;
};

}  // namespace bvh::hw
