#include "subtree/subtree_config.h"

#include "config/parameter_table.h"

namespace bvh::hw {

const char* to_string(Fidelity f) {
    return f == Fidelity::detailed ? "detailed" : f == Fidelity::estimate ? "estimate" : "transaction";
}
const char* to_string(SpawnPolicy p) { return p == SpawnPolicy::until_t ? "until_t" : "refill"; }

static_assert(config::parameter("subtree.partitioning_units").hi == SubtreeConfig::kMaxUnits &&
                  config::parameter("subtree.threads").hi == SubtreeConfig::kMaxUnits,
              "config/parameters.def's P and T bounds size the unit arrays (SubtreeConfig::kMaxUnits)");

// The ranges are config/parameters.def's; what relates two keys is checked here.
std::vector<std::string> SubtreeConfig::problems() const {
    std::vector<std::string> out = build.problems();
    config::check_range(out, "subtree.partitioning_units", partitioning_units);
    config::check_range(out, "subtree.threads", threads);
    config::check_range(out, "subtree.buffer_capacity", buffer_capacity);
    config::check_range(out, "subtree.clock_period_ns", clock_period_ns);
    config::check_range(out, "subtree.buffer_latency_cycles", buffer_latency_cycles);
    config::check_range(out, "subtree.binning_latency_cycles", binning_latency_cycles);
    config::check_range(out, "subtree.sah_eval_latency_cycles", sah_eval_latency_cycles);
    config::check_range(out, "subtree.thread_switch_cycles", thread_switch_cycles);
    config::check_range(out, "subtree.load_prims_per_cycle", load_prims_per_cycle);
    config::check_range(out, "subtree.control_datapath_bits", control_datapath_bits);
    config::check_range(out, "subtree.fifo_depth", fifo_depth);
    config::check_range(out, "subtree.stack_depth", stack_depth);
    if (buffer_capacity < build.max_leaf)
        out.push_back("buffer_capacity = " + std::to_string(buffer_capacity) + ": must be at least max_leaf (" +
                      std::to_string(build.max_leaf) + ")");
    return out;
}

}  // namespace bvh::hw
