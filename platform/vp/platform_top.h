// The virtual-platform top (DESIGN.md "Platform"): on one memory map (a
// router) the DRAM channels and the builder's registers; the builder component
// with its memory ports on the map; a host stub that uploads the scene over TLM,
// programs the registers, starts the builder and takes its interrupt; and a
// traversal stub that reads the finished tree over TLM and traces rays. With
// several frames (a static scene rebuilt, or an animation's frames) the
// traversal of each frame's tree runs while the next frame builds, so the DRAM
// contention shows in both; the last frame's tree is traced after its build.
// Trees alternate between two buffers; frame k + 2 waits for the traversal of
// frame k's tree before its START. The build's figures are those of the first
// frame, taken when its interrupt comes; each frame's own are in `frames`.
#pragma once

#include "memory/transaction_record.h"
#include "results/hw_results.h"
#include "scenes/scene.h"
#include "sim/activity.h"
#include "traversal/traversal_stub.h"

#include <functional>
#include <string>
#include <vector>

namespace bvh::progress {
class Progress;
}

namespace bvh::vp {

// One frame on the platform.
struct FrameFigures {
    uint64_t start_cycle = 0, done_cycle = 0;    // START, interrupt
    uint64_t bytes_read = 0, bytes_written = 0;  // the builder's DRAM traffic from the last interrupt to this one
    uint64_t upload_bytes = 0;                   // the host's upload of this frame's primitives
    TraversalReport traversal;                   // of this frame's tree (when traversed)
    double milliseconds(double clock_ns) const { return double(done_cycle - start_cycle) * clock_ns * 1e-6; }
};

// The frames a run builds: `count` of them, frame k's geometry from `scene`
// (same triangles, moved vertices), or the run's scene every frame when unset.
// `on_tree`, when set, gets each frame's tree as read back from DRAM at its
// interrupt, with that frame's primitives and geometry (the caller checks it against the
// reference builder and keeps what it needs: trees are not kept).
struct FrameSource {
    unsigned count = 1;
    std::function<scenes::Scene(unsigned frame)> scene;
    std::function<void(unsigned frame, const core::Bvh& tree, const std::vector<core::PrimRef>& prims,
                       const scenes::Scene& geometry)>
        on_tree;
};

struct PlatformResult {
    hw::HwResult build;         // the first frame
    TraversalReport traversal;  // of the first frame's tree
    bool traversed = false;
    uint64_t host_bytes_written = 0, host_upload_cycles = 0;  // the first frame's upload
    std::vector<uint64_t> frame_cycles;                       // START to interrupt, per frame
    std::vector<FrameFigures> frames;                         // per frame
    // The host (its first upload, as host_bytes_written) and the traversal stub
    // (the whole traversal, every frame's): DRAM initiators apart from the builder's.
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
                            const Corrupter& between = {}, unsigned frames = 1, progress::Progress* progress = nullptr);
// The same over the frames of `source` (`scene` is frame 0's geometry).
PlatformResult run_platform(const scenes::Scene& scene, const hw::HwConfig& cfg, const TraversalConfig* traversal,
                            mem::TransactionSink* transactions, sim::ActivitySink* activity, const Corrupter& between,
                            const FrameSource& source, progress::Progress* progress = nullptr);

}  // namespace bvh::vp
