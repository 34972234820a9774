#include "core/build_params.h"

#include <cmath>

namespace bvh::core {

std::vector<std::string> BuildParams::problems() const {
    std::vector<std::string> out;
    if (bins < kMinBins || bins > kMaxBins)
        out.push_back("bins = " + std::to_string(bins) + ": must be in [" + std::to_string(kMinBins) + ", " +
                      std::to_string(kMaxBins) + "]");
    if (max_leaf < 1) out.push_back("max_leaf = 0: a leaf must hold at least one primitive");
    if (!std::isfinite(k_t) || k_t < 0.0f) out.push_back("k_t = " + std::to_string(k_t) + ": must be finite and >= 0");
    if (!std::isfinite(k_i) || k_i <= 0.0f) out.push_back("k_i = " + std::to_string(k_i) + ": must be finite and > 0");
    return out;
}

}  // namespace bvh::core
