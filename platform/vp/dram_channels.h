// The platform's DRAM channels on its memory map: one DramChannel per channel
// of the configuration, bound to the router in channel order and mapped at
// MemoryMap::channel(c); at the detailed level they share one TimeOrder
// (memory/time_order.h), so they serve requests in simulated-time order.
// The host-stub platform and the CPU platform wire their DRAM the same way.
#pragma once

#include "memory/dram_channel.h"
#include "memory/time_order.h"
#include "params/hw_config.h"
#include "vp/host_stub.h"
#include "vp/memory_router.h"

#include <memory>
#include <vector>

namespace bvh::vp {

// Call from the top module's constructor (the channels are its children).
// `e` is the elaborated configuration (BuilderComponent::config()).
void add_dram_channels(const hw::HwConfig& e, const MemoryMap& map, MemoryRouter& router,
                       std::unique_ptr<mem::TimeOrder>& time_order,
                       std::vector<std::unique_ptr<mem::DramChannel>>& channels);

}  // namespace bvh::vp
