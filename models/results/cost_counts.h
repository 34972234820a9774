// What the cost model (models/cost/) needs from a finished build of the whole
// builder: the instantiation, the units' counts, and the DRAM channels'
// commands. The DRAM glue is dram_command_counts(), one function: when the
// channel model counts its commands, they are taken there.
#pragma once

#include "cost/energy_model.h"
#include "params/hw_config.h"
#include "results/hw_results.h"

#include <vector>

namespace bvh::hw {

class BuilderComponent;

cost::Instantiation cost_instantiation(const HwConfig& cfg);
// A channel of the configuration as a rank of DDR3 devices (cost/dram_energy.h).
cost::DramRank dram_rank(const HwConfig& cfg);
// Logic clocks of the builder as DRAM clocks (the two may differ: §4.6.3's
// scaled-down instantiation runs the builder at 250 MHz).
uint64_t dram_cycles(const HwConfig& cfg, uint64_t logic_cycles);

// One channel's commands during the build. Today the channel counts only
// bytes, so the commands are estimated from the builder's bytes (marked
// `estimated`); the background is charged for the build's time.
cost::DramCommandCounts dram_command_counts(const ChannelTraffic& builder_traffic, uint64_t build_cycles,
                                            const HwConfig& cfg);

// The units' counts of a build that took `cycles` (the builder's own DRAM
// traffic per channel in `channels`).
cost::ActivityCounts collect_activity(const BuilderComponent& b, const std::vector<ChannelTraffic>& channels,
                                      uint64_t cycles);

}  // namespace bvh::hw
