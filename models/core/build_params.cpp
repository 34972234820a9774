#include "core/build_params.h"

#include "parameters/parameter_table.h"

#include <cmath>

namespace bvh::core {

// The bin arrays are sized by the bounds of parameters/parameters.def.
static_assert(config::parameter("build.bins").lo == BuildParams::kMinBins &&
                  config::parameter("build.bins").hi == BuildParams::kMaxBins,
              "build.bins: parameters/parameters.def and BuildParams::kMinBins/kMaxBins disagree");

// Every BUILD key's range, from parameters/parameters.def (K_T >= 0 and K_I > 0, finite in float).
std::vector<std::string> BuildParams::problems() const {
    std::vector<std::string> out;
#define BVH_PARAM_BUILD(path, option, type, member, ...) BVH_CHECK_RANGE_##type(out, path, member)
#include "parameters/parameters.def"
    return out;
}

}  // namespace bvh::core
