#include "results/hw_results.h"

#include "builder/builder_component.h"
#include "cost/area_model.h"
#include "memory/dram_channel.h"
#include "results/cost_counts.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

namespace bvh::hw {

namespace {
void add_upper(const BuilderComponent& b, HwReport& r);
void add_subtree_builders(const BuilderComponent& b, HwReport& r);

// A statistic's `from` in results/hw_report_stats.def: by_hand (set below),
// or an expression on the builder `b` it is read from.
struct ByHand {};
constexpr ByHand by_hand;
template <class T, class From>
void take(T& stat, const From& from) {
    if constexpr (!std::is_same_v<From, ByHand>) stat = from;
}
}  // namespace

HwReport collect_report(const BuilderComponent& b, const std::vector<std::unique_ptr<mem::DramChannel>>& channels,
                        const std::vector<std::string>& names, uint64_t scene_bytes, uint64_t start_cycle,
                        const std::vector<mem::DramCommandCounts>* commands_at_start) {
    HwReport r;
    r.config = b.config();
    r.left_out = b.left_out();
    r.cycles = b.writer().stats().done_cycle - start_cycle;
    r.milliseconds = double(r.cycles) * b.config().subtree.clock_period_ns * 1e-6;
    r.scene_bytes = scene_bytes;
    const std::size_t first = 1, last = 2 * b.config().ram_pairs + 1;  // the builder's own initiator ids
    // Only the builder's initiators, so that they add up to the totals; a
    // platform lists its host and other initiators apart.
    for (std::size_t i = first; i <= last && i < names.size(); ++i) r.initiators.push_back({names[i], 0, 0});
    // The build's span at the DRAM's own clock, which may differ from the builder's.
    const uint64_t dram_cycles = static_cast<uint64_t>(
        std::llround(double(r.cycles) * b.config().subtree.clock_period_ns / b.config().dram.clock_period_ns));
    for (const auto& ch : channels) {
        const auto& s = ch->stats();
        ChannelTraffic t;
        t.turnaround_cycles = s.turnaround_cycles;
        t.transactions = s.transactions;
        t.dram_cycles = dram_cycles;
        t.commands = ch->commands_now();
        if (commands_at_start && ch->index() < commands_at_start->size())
            t.commands -= (*commands_at_start)[ch->index()];
        for (std::size_t i = first; i < s.per_initiator.size() && i <= last; ++i) {
            if (i - first < r.initiators.size()) {
                r.initiators[i - first].bytes_read += s.per_initiator[i].read;
                r.initiators[i - first].bytes_written += s.per_initiator[i].written;
            }
            t.bytes_read += s.per_initiator[i].read;
            t.bytes_written += s.per_initiator[i].written;
            t.busy_cycles += s.per_initiator[i].busy_cycles;
        }
        // The builder's share of the data bus (a host's or traversal's transfers excluded).
        if (dram_cycles) t.utilisation = double(t.busy_cycles) / double(dram_cycles);
        r.channels.push_back(t);
        r.bytes_read += t.bytes_read;
        r.bytes_written += t.bytes_written;
        r.footprint_bytes += ch->index() == b.config().tree_channel ? ch->high_water_below_limit() : ch->high_water();
    }
    r.tree_bytes = b.writer().stats().bytes;
    add_upper(b, r);
    add_subtree_builders(b, r);
    // Each subtree root is an upper child, counted by its subtree builder.
    r.nodes += r.upper_inner_nodes + r.upper_oversize_leaves;
    r.leaves += r.upper_oversize_leaves;
    r.activity = collect_activity(b, r.channels, r.cycles);
#define BVH_FIELD(type, name, init)
#define BVH_STAT(type, name, path, unit, kind, summary, word, from, description) take(r.name, from);
#include "results/hw_report_stats.def"
#undef BVH_FIELD
#undef BVH_STAT
    return r;
}

namespace {

// The upper builder's counts, the build's phases and what limited it.
void add_upper(const BuilderComponent& b, HwReport& r) {
    const auto& u = b.upper_control().stats();
    r.upper_inner_nodes = u.inner_nodes;
    r.handoffs = u.handoffs;
    r.upper_oversize_leaves = u.oversize_leaves;
    r.upper_centre_fallbacks = u.centre_fallbacks;
    r.upper_max_stack_depth = u.max_stack_depth;
    std::copy(std::begin(u.jobs), std::end(u.jobs), r.upper_jobs);
    r.upper_idle_wait_cycles = u.idle_wait_cycles;
    r.upper_sah_wait_cycles = u.sah_wait_cycles;
    r.upper_finish_cycle = u.finish_cycle;
    {
        const uint64_t done = b.writer().stats().done_cycle;
        r.phase_upper_cycles = u.first_handoff_cycle - u.start_cycle;
        r.phase_parallel_cycles = u.last_handoff_cycle - u.first_handoff_cycle;
        r.phase_tail_cycles = done - u.last_handoff_cycle;
        r.limiters.push_back({"upper builder", u.limited_by_upper, 0.0});
        r.limiters.push_back({"subtree builders", u.limited_by_subtrees, 0.0});
        for (std::size_t c = 0; c < u.limited_by_channel.size(); ++c)
            r.limiters.push_back({"dram channel " + std::to_string(c), u.limited_by_channel[c], 0.0});
        r.limiters.push_back({"tree writer", done > u.finish_cycle ? done - u.finish_cycle : 0, 0.0});
        for (Limiter& l : r.limiters)
            if (r.cycles) l.share = double(l.cycles) / double(r.cycles);
    }
    uint64_t pu_busy = 0;
    for (const auto& pu : b.upper_units()) {
        r.upper_dram_stall_cycles += pu->stats().dram_stall_cycles;
        pu_busy += pu->stats().busy_cycles;
    }
    if (r.cycles) r.upper_pu_activity = double(pu_busy) / double(r.cycles) / double(b.upper_units().size());
}

// The subtree builders' counts, their units' activity summed over the
// builders, and the activity per FP-core class and buffer port (§4.6.3).
void add_subtree_builders(const BuilderComponent& b, HwReport& r) {
    UnitActivity pus{"partitioning_unit", 0, 0, 0}, bins{"binning_unit", 0, 0, 0}, sah{"sah_calculator", 0, 0, 0};
    for (const auto& sb : b.subtree_builders()) {
        r.subtrees_per_builder.push_back(sb->control().stats().subtrees);
        r.subtree_busy_cycles.push_back(sb->control().stats().busy_cycles);
        r.leaves += sb->control().stats().leaves;
        r.subtree_oversize_leaves += sb->control().stats().oversize_leaves;
        r.subtree_centre_fallbacks += sb->control().stats().centre_fallbacks;
        r.subtree_max_stack_depth =
            std::max<uint64_t>(r.subtree_max_stack_depth, sb->control().stats().max_stack_depth);
        r.nodes += sb->control().stats().inner_nodes + sb->control().stats().leaves;
        for (const auto& x : sb->partitioning_units()) pus.busy_cycles += x->stats().busy_cycles, ++pus.instances;
        for (const auto& x : sb->binning_units()) bins.busy_cycles += x->stats().busy_cycles, ++bins.instances;
        for (const auto& x : sb->sah_calculators()) sah.busy_cycles += x->stats().busy_cycles, ++sah.instances;
    }
    for (UnitActivity* a : {&pus, &bins, &sah}) {
        if (r.cycles && a->instances) a->activity = double(a->busy_cycles) / double(r.cycles) / a->instances;
        r.subtree_units.push_back(*a);
    }
    {
        // FP-core classes: the units' activities weighted by their cores.
        const unsigned P = b.config().subtree.partitioning_units;
        const struct {
            const UnitActivity& unit;
            cost::FpCores cores;
            uint64_t count;  // instances with these cores
        } units[] = {{pus, cost::partitioning_unit_cores(), pus.instances},
                     {bins, cost::binning_set_cores(), bins.instances / 3},  // a set is 3 binning units
                     {sah, cost::sah_calculator_cores(P), sah.instances}};
        for (unsigned c = 0; c < cost::kFpClasses; ++c) {
            double weighted = 0, cores = 0;
            for (const auto& u : units) {
                const double n = double(u.cores[cost::FpClass(c)]) * double(u.count);
                weighted += n * u.unit.activity;
                cores += n;
            }
            r.fp_class_activity[c] = cores ? weighted / cores : 0.0;
        }
        uint64_t reads = 0, writes = 0, ports = 0, busiest = 0;
        for (const auto& sb : b.subtree_builders())
            for (const auto& buf : sb->buffers())
                for (unsigned s = 0; s < 2; ++s, ++ports) {
                    reads += buf->reads(s);
                    writes += buf->writes(s);
                    busiest = std::max(busiest, buf->reads(s) + buf->writes(s));
                }
        if (r.cycles && ports) {
            r.buffer_read_activity = double(reads) / double(ports) / double(r.cycles);
            r.buffer_write_activity = double(writes) / double(ports) / double(r.cycles);
            r.busiest_buffer_port_activity = double(busiest) / double(r.cycles);
        }
    }
}

}  // namespace

}  // namespace bvh::hw
