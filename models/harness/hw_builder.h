// The builder with its own DRAM: the BuilderComponent with 2R DRAM channels
// (TLM-2.0 targets) wired directly to its memory ports (pair r's RAMs are
// channels 2r and 2r + 1; the tree writer writes to `tree_channel`), and a host
// that places the scene and programs the registers through the backdoor.
// What the tests and run_hw use; the virtual platform (platform/vp) puts the
// component on a memory map instead.
#pragma once

#include "builder/builder_component.h"
#include "core/bvh.h"
#include "core/prim_ref.h"
#include "memory/dram_channel.h"

#include <tlm_utils/simple_initiator_socket.h>
#include <systemc>

#include <memory>
#include <string>
#include <vector>

namespace bvh::hw {

class HwBuilder : public sc_core::sc_module {
public:
    // `prims`: the scene size. A bad configuration is the component's
    // "bvh/config" error report.
    HwBuilder(const sc_core::sc_module_name& name, const HwConfig& cfg, uint32_t prims);

    // The host's part, before sc_start(): primitive records into the first
    // channel of each pair (contiguous shares), the registers programmed, START.
    void load_scene(const std::vector<core::PrimRef>& prims);
    // After the run: the tree as the tree writer left it in DRAM.
    core::Bvh read_tree() const;

    BuilderComponent& component() { return m_builder; }
    const BuilderComponent& component() const { return m_builder; }
    bool done() const { return m_builder.done(); }
    const sc_core::sc_event& done_event() const { return m_builder.done_event(); }
    std::string state() const { return m_builder.state(); }
    void set_activity_sink(sim::ActivitySink* s) { m_builder.set_activity_sink(s); }

    const HwConfig& config() const { return m_builder.config(); }
    const std::vector<std::string>& left_out() const { return m_builder.left_out(); }
    const sim::ClockDomain& clock() const { return m_builder.clock(); }
    mem::DramChannel& channel(unsigned c) { return *m_channels[c]; }
    const std::vector<std::unique_ptr<mem::DramChannel>>& channels() const { return m_channels; }
    const std::vector<std::unique_ptr<UpperPartitioningUnit>>& upper_units() const { return m_builder.upper_units(); }
    const UpperControl& upper_control() const { return m_builder.upper_control(); }
    const std::vector<std::unique_ptr<SubtreeBuilder>>& subtree_builders() const {
        return m_builder.subtree_builders();
    }
    const DramTreeWriter& writer() const { return m_builder.writer(); }
    const std::vector<std::string>& initiator_names() const { return m_initiators; }
    uint64_t tree_base() const { return m_tree_base; }
    uint64_t scene_bytes() const { return m_scene_bytes; }

    // The host's register port (the component's register socket must be bound).
    tlm_utils::simple_initiator_socket<HwBuilder> reg_port{"reg_port"};

private:
    BuilderComponent m_builder;
    const uint32_t m_prims;
    uint64_t m_tree_base = 0, m_scene_bytes = 0;
    std::vector<std::string> m_initiators;
    std::unique_ptr<mem::TimeOrder> m_time_order;  // the detailed level's (before the channels: they point to it)
    std::vector<std::unique_ptr<mem::DramChannel>> m_channels;
};

}  // namespace bvh::hw
