// The virtual-platform top (DESIGN.md "Platform"): on one memory map (a
// router) the DRAM channels and the builder's registers; the builder component
// with its memory ports on the map; a host stub that uploads the scene over TLM,
// programs the registers, starts the builder and takes its interrupt; and a
// traversal stub that reads the finished tree over TLM and traces rays. With
// several frames the traversal of the first frame's tree runs while the second
// frame builds, so the DRAM contention shows in both. The build's figures are
// those of the first frame, taken when its interrupt comes.
#pragma once

#include "memory/transaction_record.h"
#include "scenes/scene.h"
#include "sim/activity.h"
#include "traversal/traversal_stub.h"
#include "harness/hw_run.h"

#include <functional>
#include <string>
#include <vector>


namespace bvh::report {
class Progress;
}

namespace bvh::vp {

struct PlatformResult {
    hw::HwResult build;        // the first frame
    TraversalReport traversal;
    bool traversed = false;
    uint64_t host_bytes_written = 0, host_upload_cycles = 0;  // the first frame's upload
    std::vector<uint64_t> frame_cycles;                          // START to interrupt, per frame
    // The host (its first upload, as host_bytes_written) and the traversal stub
    // (the whole traversal): DRAM initiators apart from the builder's.
    std::vector<hw::InitiatorTraffic> platform_initiators;
};

// DRAM initiator names of the platform: the builder's, then the traversal stub.
std::vector<std::string> platform_initiators(const hw::HwConfig& cfg);

// `between`, when given, runs after the first build and before its traversal
// (tests use it to corrupt the tree in DRAM: channel, channel-local tree offset).
// Throws as hw::run_hw does.
using Corrupter = std::function<void(mem::DramChannel& tree_channel, uint64_t tree_offset)>;
PlatformResult run_platform(const scenes::Scene& scene, const hw::HwConfig& cfg, const TraversalConfig* traversal,
                            mem::TransactionSink* transactions = nullptr, sim::ActivitySink* activity = nullptr,
                            const Corrupter& between = {}, unsigned frames = 1, report::Progress* progress = nullptr);

}  // namespace bvh::vp
