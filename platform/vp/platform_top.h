// The virtual-platform top (DESIGN.md "Platform", issue 5 in part): the whole
// builder with its DRAM channels and, beside it on the tree's channel, the
// traversal stub, started by the builder's done interrupt. The build's figures
// are taken when the build is done, so the traversal's traffic is its own.
#pragma once

#include "memory/transaction_record.h"
#include "scenes/scene.h"
#include "sim/activity.h"
#include "traversal/traversal_stub.h"
#include "upper/hw_run.h"

#include <functional>
#include <string>
#include <vector>

namespace bvh::hw {
class HwBuilder;
}

namespace bvh::vp {

struct PlatformResult {
    hw::HwResult build;
    TraversalReport traversal;
    bool traversed = false;
};

// DRAM initiator names of the platform: the builder's, then the traversal stub.
std::vector<std::string> platform_initiators(const hw::HwConfig& cfg);

// `between`, when given, runs after the build and before the traversal (tests
// use it to corrupt the tree in DRAM). Throws as hw::run_hw does.
PlatformResult run_platform(const scenes::Scene& scene, const hw::HwConfig& cfg, const TraversalConfig* traversal,
                            mem::TransactionSink* transactions = nullptr, sim::ActivitySink* activity = nullptr,
                            const std::function<void(hw::HwBuilder&)>& between = {});

}  // namespace bvh::vp
