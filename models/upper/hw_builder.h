// The whole builder of paper Fig. 1a: R RAM pairs of DRAM channels (TLM-2.0
// targets), the upper builder (a partitioning unit per pair with its three
// binning units, one SAH calculator pair, one-thread control), the work
// dispatcher, S subtree builders, and the tree writer that puts the tree into
// DRAM. Elaborates only what the configuration asks for.
#pragma once

#include "core/bvh.h"
#include "core/prim_ref.h"
#include "memory/dram_channel.h"
#include "sim/activity.h"
#include "sim/clock_domain.h"
#include "subtree/binning_unit.h"
#include "subtree/sah_calculator.h"
#include "subtree/subtree_builder.h"
#include "upper/dram_tree_writer.h"
#include "upper/hw_config.h"
#include "upper/upper_control.h"
#include "upper/upper_partitioning_unit.h"
#include "upper/work_dispatcher.h"

#include <systemc>

#include <memory>
#include <string>
#include <vector>

namespace bvh::hw {

// Names of the DRAM initiators, indexed by their InitiatorTag id.
std::vector<std::string> initiator_names(const HwConfig& cfg);

class HwBuilder : public sc_core::sc_module {
public:
    // `prims`: the scene size, which sizes the staging of the upper builder and
    // places the tree. Throws std::invalid_argument naming the parameter.
    HwBuilder(const sc_core::sc_module_name& name, const HwConfig& cfg, uint32_t prims);

    // The host's part, before sc_start(): primitive records into the first
    // channel of each pair (contiguous shares), the registers programmed.
    void load_scene(const std::vector<core::PrimRef>& prims);
    // After the run: the tree as the tree writer left it in DRAM.
    core::Bvh read_tree() const;

    bool done() const { return m_writer->done(); }
    // Fires when the whole tree is in DRAM (the builder's interrupt).
    const sc_core::sc_event& done_event() const { return m_writer->done_event(); }
    mem::DramChannel& channel(unsigned c) { return *m_channels[c]; }
    std::string state() const;  // what each part waits for, for a stuck simulation
    void set_activity_sink(sim::ActivitySink* s);

    const HwConfig& config() const { return m_cfg; }
    // What the configuration asked for but the scene cannot use, and why.
    const std::vector<std::string>& left_out() const { return m_left_out; }
    const sim::ClockDomain& clock() const { return m_clk; }
    const std::vector<std::unique_ptr<mem::DramChannel>>& channels() const { return m_channels; }
    const std::vector<std::unique_ptr<UpperPartitioningUnit>>& upper_units() const { return m_upper_pus; }
    const std::vector<std::unique_ptr<BinningUnit>>& upper_binning() const { return m_upper_binning; }
    const std::vector<std::unique_ptr<SahCalculator>>& upper_sah() const { return m_upper_sah; }
    const UpperControl& upper_control() const { return *m_upper; }
    const std::vector<std::unique_ptr<SubtreeBuilder>>& subtree_builders() const { return m_subtrees; }
    const DramTreeWriter& writer() const { return *m_writer; }
    const std::vector<std::string>& initiator_names() const { return m_initiators; }
    uint64_t tree_base() const { return m_tree_base; }
    uint64_t scene_bytes() const { return m_scene_bytes; }

private:
    template <class T>
    using Fifos = std::vector<std::unique_ptr<sc_core::sc_fifo<T>>>;
    template <class T>
    sc_core::sc_fifo<T>& fifo(Fifos<T>& v, const std::string& n, unsigned depth);

    std::vector<std::string> m_left_out;  // before m_cfg: filled while it is made
    const HwConfig m_cfg;                 // as elaborated (see left_out())
    const SubtreeConfig m_unit_cfg;  // the upper builder's binning units and SAH pair: P = R, T = 1
    const sim::ClockDomain m_clk;
    const uint32_t m_prims;
    uint64_t m_tree_base = 0, m_scene_bytes = 0;
    std::vector<std::string> m_initiators;
    std::vector<std::unique_ptr<mem::DramChannel>> m_channels;
    std::vector<std::unique_ptr<UpperPartitioningUnit>> m_upper_pus;
    std::vector<std::unique_ptr<BinningUnit>> m_upper_binning;
    std::vector<std::unique_ptr<SahCalculator>> m_upper_sah;
    std::unique_ptr<UpperControl> m_upper;
    std::unique_ptr<WorkDispatcher> m_dispatcher;
    std::vector<std::unique_ptr<SubtreeBuilder>> m_subtrees;
    std::unique_ptr<DramTreeWriter> m_writer;
    Fifos<UpperJob> m_jobs;
    Fifos<PuDone> m_dones;
    Fifos<PrimTok> m_prims_f;
    Fifos<BinnedTok> m_binned;
    Fifos<SplitTok> m_splits;
    Fifos<HandoffRun> m_handoff;
    Fifos<IdTok> m_ids;
    Fifos<NodeRec> m_nodes;
    Fifos<uint32_t> m_idle;
};

}  // namespace bvh::hw
