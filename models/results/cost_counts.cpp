#include "results/cost_counts.h"

#include "builder/builder_component.h"

#include <cmath>

namespace bvh::hw {

cost::Instantiation cost_instantiation(const HwConfig& cfg) {
    cost::Instantiation in;
    in.partitioning_units = cfg.subtree.partitioning_units;
    in.bins = cfg.subtree.build.bins;
    in.threads = cfg.subtree.threads;
    in.buffer_capacity = cfg.subtree.buffer_capacity;
    in.subtree_builders = cfg.subtree_builders;
    in.ram_pairs = cfg.ram_pairs;
    in.stack_depth = cfg.subtree.stack_depth;
    in.upper_stack_depth = cfg.stack_depth;
    return in;
}

cost::DramRank dram_rank(const HwConfig& cfg) {
    return cost::dram_rank_for(cfg.dram.bytes_per_cycle, cfg.dram.clock_period_ns);
}

uint64_t dram_cycles(const HwConfig& cfg, uint64_t logic_cycles) {
    return static_cast<uint64_t>(
        std::llround(double(logic_cycles) * cfg.subtree.clock_period_ns / cfg.dram.clock_period_ns));
}

cost::DramCommandCounts dram_command_counts(const ChannelTraffic& t, uint64_t build_cycles, const HwConfig& cfg) {
    // The fixed-latency channel issues no commands: estimate them from bytes.
    if (cfg.dram.model != mem::DramModel::ddr)
        return cost::estimate_dram_commands(t.bytes_read, t.bytes_written, dram_cycles(cfg, build_cycles),
                                            dram_rank(cfg));
    // The DDR controller's own counts during the build.
    cost::DramCommandCounts c;
    c.activates = t.commands.activates;
    c.precharges = t.commands.precharges;
    c.read_bursts = t.commands.read_bursts;
    c.write_bursts = t.commands.write_bursts;
    c.refreshes = t.commands.refreshes;
    c.cycles = dram_cycles(cfg, build_cycles);
    c.bytes_read = t.bytes_read;
    c.bytes_written = t.bytes_written;
    c.estimated = false;
    return c;
}

cost::ActivityCounts collect_activity(const BuilderComponent& b, const std::vector<ChannelTraffic>& channels,
                                      uint64_t cycles) {
    cost::ActivityCounts a;
    for (const auto& sb : b.subtree_builders()) {
        for (const auto& pu : sb->partitioning_units()) {
            a.pu_prims += pu->stats().prims_partitioned + pu->stats().prims_binned_only;
            a.pu_partitioned += pu->stats().prims_partitioned;
            a.pu_jobs += pu->stats().jobs;
        }
        for (const auto& bu : sb->binning_units()) a.binning_prims += bu->stats().prims;
        for (const auto& s : sb->sah_calculators()) {
            a.sah_prims += s->stats().prims;
            a.sah_evaluations += s->stats().evaluations;
        }
        for (const auto& buf : sb->buffers())
            for (unsigned side = 0; side < 2; ++side) {
                a.buffer_reads += buf->reads(side);
                a.buffer_writes += buf->writes(side);
            }
    }
    for (const auto& pu : b.upper_units()) {
        a.upper_pu_prims += pu->stats().prims;
        a.upper_pu_jobs += pu->stats().jobs;
    }
    for (const auto& bu : b.upper_binning()) a.upper_binning_prims += bu->stats().prims;
    for (const auto& s : b.upper_sah()) {
        a.upper_sah_prims += s->stats().prims;
        a.upper_sah_evaluations += s->stats().evaluations;
    }
    for (const auto& ch : channels) a.dram.push_back(dram_command_counts(ch, cycles, b.config()));
    a.cycles = cycles;
    a.clock_period_ns = b.config().subtree.clock_period_ns;
    return a;
}

}  // namespace bvh::hw
