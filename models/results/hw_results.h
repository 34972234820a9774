// What a build of the whole builder reports: cycles, DRAM traffic per channel
// and per initiator, footprint, the upper builder's and the subtree builders'
// figures; and collect_report(), which reads them from a finished component.
#pragma once

#include "core/bvh.h"
#include "core/prim_ref.h"
#include "cost/energy_model.h"
#include "memory/channel_timing.h"
#include "params/hw_config.h"
#include "protocol/tokens.h"
#include "results/subtree_results.h"
#include "sim/activity.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace bvh::mem {
class DramChannel;
class TransactionSink;
}  // namespace bvh::mem

// Plain structs and declarations only (no SystemC), so that the reports and
// the configuration can use the figures without a SystemC module header.
namespace bvh::hw {

// One channel during the build. "Busy" is defined once, in cycles of the DRAM's
// own clock: the data-bus cycles that carry the builder's transfers (a DDR burst
// whole), over the DRAM cycles the build lasted.
struct ChannelTraffic {
    uint64_t bytes_read = 0, bytes_written = 0, busy_cycles = 0, turnaround_cycles = 0, transactions = 0;
    uint64_t dram_cycles = 0;         // the build's span in DRAM cycles
    double utilisation = 0.0;         // busy_cycles / dram_cycles
    mem::DramCommandCounts commands;  // the DDR controller's counts during the build
};

struct InitiatorTraffic {
    std::string name;
    uint64_t bytes_read = 0, bytes_written = 0;
};

// What limited the build for how many cycles (the upper builder's view: its
// own units, a DRAM channel's read data, the subtree builders, the tree
// writer's last writes).
struct Limiter {
    std::string name;
    uint64_t cycles = 0;
    double share = 0.0;  // of the build's cycles
};

struct HwReport {
    HwConfig config;
    uint32_t primitives = 0;
    uint64_t cycles = 0;
    double milliseconds = 0.0;
    std::vector<ChannelTraffic> channels;
    std::vector<InitiatorTraffic> initiators;  // the builder's own; they add up to the totals
    uint64_t bytes_read = 0, bytes_written = 0;
    uint64_t scene_bytes = 0;
    uint64_t footprint_bytes = 0;  // peak DRAM footprint, tree excluded (paper §4.2: 2x the scene)
    uint64_t tree_bytes = 0;       // the tree as written (header, nodes, ids)
    // Upper builder.
    uint64_t upper_inner_nodes = 0, handoffs = 0, upper_oversize_leaves = 0, upper_centre_fallbacks = 0;
    uint64_t upper_jobs[kJobKinds] = {};  // by JobKind; hand-offs are `handoffs`
    uint64_t upper_idle_wait_cycles = 0, upper_sah_wait_cycles = 0, upper_dram_stall_cycles = 0;
    uint64_t upper_finish_cycle = 0;
    // The deepest the upper control's stack and any subtree builder thread's
    // wide stack grew (against upper.stack_depth and subtree.stack_depth: what
    // the stacks' RAM must hold for this scene).
    uint64_t upper_max_stack_depth = 0, subtree_max_stack_depth = 0;
    // Phases: the upper levels until the first hand-off, the parallel phase
    // until the last hand-off is streamed, the tail; and the limiters.
    uint64_t phase_upper_cycles = 0, phase_parallel_cycles = 0, phase_tail_cycles = 0;
    std::vector<Limiter> limiters;
    double upper_pu_activity = 0.0;
    // Activity (§4.6.3: the share of cycles a unit produces a result) of each
    // class of FP core and of the primitive buffers' ports, in the subtree
    // builders: the paper found every one within 20 %. A class's activity is
    // the mean over its cores of their unit's activity (cores per unit from
    // cost/area_model.h); a buffer port's is its reads or writes per cycle.
    std::array<double, cost::kFpClasses> fp_class_activity{};
    double buffer_read_activity = 0.0, buffer_write_activity = 0.0, busiest_buffer_port_activity = 0.0;
    // Subtree builders.
    std::vector<uint64_t> subtrees_per_builder, subtree_busy_cycles;
    uint64_t subtree_oversize_leaves = 0, subtree_centre_fallbacks = 0;  // summed over the subtree builders
    std::vector<UnitActivity> subtree_units;                             // summed over the subtree builders
    uint64_t nodes = 0, leaves = 0;
    std::vector<std::string> left_out;  // units not elaborated, and why
    // The estimate level's figures it does not estimate (JSON paths of the
    // level's block, written as null); empty for a simulated level.
    std::vector<std::string> not_estimated;
    double host_seconds = 0.0;
    // START to interrupt of every frame of the run (--frames; the first is
    // `cycles`), set by the platform's caller; empty when not set.
    std::vector<uint64_t> frame_cycles;
    cost::ActivityCounts activity;  // what the cost model needs (results/cost_counts.h)
    // Which DRAM channels the report's energy charges (cost/energy_model.h):
    // every channel of the instantiation (the default) or only those the build
    // used. The report gives both totals either way (report/cost_report.h).
    cost::DramChannels dram_channels_priced = cost::DramChannels::all;
    // The node the report's area and energy are priced at (cost.tech_nm;
    // cost/tech_scaling.h), set by the caller like dram_channels_priced.
    double tech_nm = 65.0;
};

struct HwResult {
    core::Bvh bvh;  // read back from DRAM
    HwReport report;
};

// The figures of a finished build (used by run_hw and by platform tops). DRAM
// traffic counts the builder's own initiators only (not a host's upload or a
// traversal); `start_cycle` is when the build was started.
// `commands_at_start`, when given, holds each channel's command counts when the
// build started (they are subtracted: a host's upload before START is not the build's).
class BuilderComponent;
HwReport collect_report(const BuilderComponent& b, const std::vector<std::unique_ptr<mem::DramChannel>>& channels,
                        const std::vector<std::string>& initiator_names, uint64_t scene_bytes, uint64_t start_cycle,
                        const std::vector<mem::DramCommandCounts>* commands_at_start = nullptr);

}  // namespace bvh::hw
