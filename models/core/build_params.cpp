#include "core/build_params.h"

#include "config/parameter_table.h"

#include <cmath>

namespace bvh::core {

// The bin arrays are sized by the bounds of config/parameters.def.
static_assert(config::parameter("build.bins").lo == BuildParams::kMinBins &&
                  config::parameter("build.bins").hi == BuildParams::kMaxBins,
              "build.bins: config/parameters.def and BuildParams::kMinBins/kMaxBins disagree");

// The ranges are config/parameters.def's (K_T >= 0 and K_I > 0 finite in float).
std::vector<std::string> BuildParams::problems() const {
    std::vector<std::string> out;
    config::check_range(out, "build.bins", bins);
    config::check_range(out, "build.max_leaf", max_leaf);
    config::check_range(out, "build.k_t", k_t);
    config::check_range(out, "build.k_i", k_i);
    return out;
}

}  // namespace bvh::core
