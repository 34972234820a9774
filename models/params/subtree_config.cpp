#include "params/subtree_config.h"

#include "parameters/parameter_table.h"

namespace bvh::hw {

const char* to_string(Fidelity f) {
    return f == Fidelity::detailed ? "detailed" : f == Fidelity::estimate ? "estimate" : "transaction";
}
const char* to_string(SpawnPolicy p) { return p == SpawnPolicy::until_t ? "until_t" : "refill"; }

static_assert(config::parameter("subtree.partitioning_units").hi == SubtreeConfig::kMaxUnits &&
                  config::parameter("subtree.threads").hi == SubtreeConfig::kMaxUnits,
              "parameters/parameters.def's P and T bounds size the unit arrays (SubtreeConfig::kMaxUnits)");

// Every SUBTREE key's range, from parameters/parameters.def; what relates two keys is checked here.
std::vector<std::string> SubtreeConfig::problems() const {
    std::vector<std::string> out = build.problems();
#define BVH_PARAM_SUBTREE(path, option, type, member, ...) BVH_CHECK_RANGE_##type(out, path, member)
#include "parameters/parameters.def"
    if (buffer_capacity < build.max_leaf)
        out.push_back("buffer_capacity = " + std::to_string(buffer_capacity) + ": must be at least max_leaf (" +
                      std::to_string(build.max_leaf) + ")");
    return out;
}

}  // namespace bvh::hw
