// The upper builder (paper §3.2.4, Fig. 1a): one partitioning unit per RAM
// pair, each with three binning units (x, y, z), one SAH calculator pair and
// the one-thread control, wired here as SubtreeBuilder wires its units. It
// builds the top of the tree in DRAM and streams each node that fits a subtree
// builder out of `out_handoff` (one per pair, to the work dispatcher); upper
// nodes leave through `out_node`, the IDs of an oversize leaf through
// `out_ids` (one per pair), both to the tree writer; `in_idle` (one per
// subtree builder) takes the tag of each subtree finished.
//
// Memory: mem[2r] and mem[2r + 1] are RAM pair r's two RAMs.
#pragma once

#include "core/aabb.h"
#include "params/hw_config.h"
#include "protocol/handoff.h"
#include "sim/activity.h"
#include "sim/clock_domain.h"
#include "units/binning_unit.h"
#include "units/sah_calculator.h"
#include "upper/upper_control.h"
#include "upper/upper_partitioning_unit.h"

#include <systemc>
#include <tlm>

#include <memory>
#include <string>
#include <vector>

namespace bvh::hw {

class UpperBuilder : public sc_core::sc_module {
public:
    sc_core::sc_vector<tlm::tlm_initiator_socket<>> mem;               // 2R: the pairs' RAMs
    sc_core::sc_vector<sc_core::sc_fifo_out<HandoffRun>> out_handoff;  // one per RAM pair
    sc_core::sc_vector<sc_core::sc_fifo_out<IdTok>> out_ids;           // one per RAM pair
    sc_core::sc_fifo_out<NodeRec> out_node{"out_node"};                // upper nodes, upper numbering
    sc_core::sc_vector<sc_core::sc_fifo_in<uint32_t>> in_idle;         // one per subtree builder

    // `cfg` as elaborated (it must outlive the module); `share`: the most
    // primitives one pair holds; `splits`: false for a scene that fits one
    // subtree builder, whose upper builder only streams it (a DMA would do):
    // the binning units and the SAH pair are then left out. The pairs' memory
    // initiators are numbered from `first_initiator` (2 per pair).
    UpperBuilder(const sc_core::sc_module_name& name, const HwConfig& cfg, const sim::ClockDomain& clk,
                 std::size_t share, bool splits, unsigned first_initiator);

    // Starts a build: each pair's SCENE and SCRATCH bases and primitive count,
    // and the scene's AABB (may be called before simulation).
    void start(const std::vector<uint64_t>& scene, const std::vector<uint64_t>& scratch,
               const std::vector<uint32_t>& per_pair, const core::Aabb& box);
    void set_activity_sink(sim::ActivitySink* s);
    std::string state() const { return m_control->state(); }

    const std::vector<std::unique_ptr<UpperPartitioningUnit>>& partitioning_units() const { return m_pus; }
    const std::vector<std::unique_ptr<BinningUnit>>& binning_units() const { return m_binning; }
    const std::vector<std::unique_ptr<SahCalculator>>& sah_calculators() const { return m_sah; }
    const UpperControl& control() const { return *m_control; }

private:
    template <class T>
    using Fifos = std::vector<std::unique_ptr<sc_core::sc_fifo<T>>>;

    const SubtreeConfig m_unit_cfg;  // the binning units' and SAH pair's view: P = R, T = 1
    std::vector<std::unique_ptr<UpperPartitioningUnit>> m_pus;
    std::vector<std::unique_ptr<BinningUnit>> m_binning;  // 3 * pair + axis
    std::vector<std::unique_ptr<SahCalculator>> m_sah;    // left, right
    std::unique_ptr<UpperControl> m_control;
    Fifos<UpperJob> m_jobs;
    Fifos<PuDone> m_dones;
    Fifos<PrimTok> m_prims;  // 3 * pair + axis, only when the binning units are left out
    Fifos<SplitTok> m_splits;
};

}  // namespace bvh::hw
