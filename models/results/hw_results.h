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

using JobCounts = uint64_t[kJobKinds];
using FpClassActivity = std::array<double, cost::kFpClasses>;

// A build's figures. Its members are declared in results/hw_report_stats.def
// only (with each statistic's JSON path, unit and description), so that the
// level codec, the JSON and the summary walk one list.
struct HwReport {
#define BVH_FIELD(type, name, init) type name init;
#define BVH_STAT(type, name, path, unit, kind, summary, word, from, description) type name{};
#include "results/hw_report_stats.def"
#undef BVH_FIELD
#undef BVH_STAT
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
