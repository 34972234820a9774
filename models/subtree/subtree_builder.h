// The subtree builder (paper §3.1-3.2, Fig. 1b): P primitive-buffer pairs, each
// hard-wired to a partitioning unit with three binning units (x, y, z); 2T SAH
// calculators in left/right pairs; the main control with T thread contexts and
// their wide stacks. Primitives arrive through `in_load`; nodes and primitive
// IDs leave through the output FIFOs `out_node` and `out_ids` (one per
// partitioning unit) towards a tree writer; `out_idle` gets the tag of every
// subtree finished, when the builder is ready for the next one.
#pragma once

#include "params/subtree_config.h"
#include "sim/clock_domain.h"
#include "subtree/buffer_pair.h"
#include "subtree/main_control.h"
#include "subtree/partitioning_unit.h"
#include "units/binning_unit.h"
#include "units/sah_calculator.h"

#include <systemc>

#include <memory>
#include <vector>

namespace bvh::hw {

class SubtreeBuilder : public sc_core::sc_module {
public:
    sc_core::sc_export<sc_core::sc_fifo_out_if<LoadRun>> in_load{"in_load"};  // the loading port
    sc_core::sc_fifo_out<NodeRec> out_node{"out_node"};
    sc_core::sc_vector<sc_core::sc_fifo_out<IdTok>> out_ids;
    sc_core::sc_fifo_out<uint32_t> out_idle{"out_idle"};

    // An unusable config is an SC error report "bvh/config" naming the parameter
    // (builder/builder_component.h, "Failures").
    SubtreeBuilder(const sc_core::sc_module_name& name, const SubtreeConfig& cfg);

    const SubtreeConfig& config() const { return m_cfg; }
    const sim::ClockDomain& clock() const { return m_clk; }
    const MainControl& control() const { return *m_control; }
    MainControl& control_mut() { return *m_control; }
    const std::vector<std::unique_ptr<BufferPair>>& buffers() const { return m_buffers; }
    const std::vector<std::unique_ptr<PartitioningUnit>>& partitioning_units() const { return m_pus; }
    const std::vector<std::unique_ptr<BinningUnit>>& binning_units() const { return m_binning; }
    const std::vector<std::unique_ptr<SahCalculator>>& sah_calculators() const { return m_sah; }

private:
    template <class T>
    using Fifos = std::vector<std::unique_ptr<sc_core::sc_fifo<T>>>;

    const SubtreeConfig m_cfg;
    const sim::ClockDomain m_clk;
    sc_core::sc_fifo<LoadRun> m_load;
    std::vector<std::unique_ptr<BufferPair>> m_buffers;
    std::vector<std::unique_ptr<PartitioningUnit>> m_pus;
    std::vector<std::unique_ptr<BinningUnit>> m_binning;  // 3 * pu + axis
    std::vector<std::unique_ptr<SahCalculator>> m_sah;    // 2 * thread + side
    std::unique_ptr<MainControl> m_control;
    Fifos<PuJob> m_jobs;
    Fifos<PuDone> m_dones;
    Fifos<SplitTok> m_splits;
};

}  // namespace bvh::hw
