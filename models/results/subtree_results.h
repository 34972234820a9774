// What a subtree builder reports (SubtreeReport), and the activity of a class
// of units (UnitActivity) that the whole builder's report uses too.
#pragma once

#include "core/bvh.h"
#include "core/prim_ref.h"
#include "params/subtree_config.h"

#include <cstdint>
#include <string>
#include <vector>

namespace bvh::hw {

struct UnitActivity {
    std::string unit;  // e.g. "partitioning_unit", "binning_unit"
    unsigned instances = 0;
    uint64_t busy_cycles = 0;  // summed over instances
    // Share of cycles producing a result (paper §4.6.3), mean over instances.
    double activity = 0.0;
};

struct SubtreeReport {
    SubtreeConfig config;
    uint64_t cycles = 0;  // from the first primitive loaded to the last tree word written
    double milliseconds = 0.0;
    uint64_t load_cycles = 0, setup_done_cycle = 0;
    std::vector<UnitActivity> units;
    uint64_t sah_wait_cycles = 0;  // partitioning-unit cycles idle for a thread's split, summed
    uint64_t switch_cycles = 0;    // thread switches, summed over partitioning units
    double mean_active_threads = 0.0;
    unsigned max_active_threads = 0;
    uint64_t threads_spawned = 0, stack_pushes = 0, stack_pops = 0;
    uint64_t control_busy_cycles = 0, control_wait_cycles = 0;  // the main control's sequencer
    unsigned max_stack_depth = 0;
    std::vector<std::pair<uint64_t, unsigned>> occupancy;  // (cycle, active threads)
    uint64_t buffer_reads = 0, buffer_writes = 0;          // all ports
    uint64_t max_port_accesses = 0;                        // the busiest single port
    uint64_t jobs_setup = 0, jobs_partition = 0, jobs_rebin = 0, jobs_leaf = 0;
    uint64_t nodes = 0, inner_nodes = 0, leaves = 0, oversize_leaves = 0, centre_fallbacks = 0;
    uint64_t prim_visits = 0;  // primitives through the partitioning units (partition + bin-only)
    uint64_t tree_bytes = 0;
    double host_seconds = 0.0;
};

struct SubtreeResult {
    core::Bvh bvh;
    SubtreeReport report;
};

}  // namespace bvh::hw
