#include "params/subtree_config.h"

namespace bvh::hw {

const char* to_string(Fidelity f) {
    return f == Fidelity::detailed ? "detailed" : f == Fidelity::estimate ? "estimate" : "transaction";
}
const char* to_string(SpawnPolicy p) { return p == SpawnPolicy::until_t ? "until_t" : "refill"; }

std::vector<std::string> SubtreeConfig::problems() const {
    std::vector<std::string> out = build.problems();
    auto range = [&out](const char* name, unsigned v, unsigned lo, unsigned hi) {
        if (v < lo || v > hi)
            out.push_back(std::string(name) + " = " + std::to_string(v) + ": must be in [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "]");
    };
    range("partitioning_units", partitioning_units, 1, kMaxUnits);
    range("threads", threads, 1, kMaxUnits);
    if (buffer_capacity < build.max_leaf)
        out.push_back("buffer_capacity = " + std::to_string(buffer_capacity) + ": must be at least max_leaf (" +
                      std::to_string(build.max_leaf) + ")");
    if (!(clock_period_ns > 0.0)) out.push_back("clock_period_ns must be > 0");
    if (load_prims_per_cycle < 1) out.push_back("load_prims_per_cycle must be >= 1");
    if (control_datapath_bits > 4096)
        out.push_back("control_datapath_bits = " + std::to_string(control_datapath_bits) +
                      ": must be in [0, 4096] (0: a control that costs nothing)");
    if (fifo_depth < 1) out.push_back("fifo_depth must be >= 1");
    if (stack_depth < 1) out.push_back("stack_depth must be >= 1");
    return out;
}

}  // namespace bvh::hw
