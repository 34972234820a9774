// Parameters of the binned-SAH build that every builder (reference, hardware
// model at any fidelity) shares. Defaults are the paper's (§4: 16 bins on every
// axis, at most four triangles per leaf).
#pragma once

#include <string>
#include <vector>

namespace bvh::core {

struct BuildParams {
    unsigned bins = 16;     // bins per axis, B (paper §4: 16); 2..64
    unsigned max_leaf = 4;  // a node of at most this many primitives is a leaf (paper §4: 4)
    // SAH constants (paper §2). The paper terminates on primitive count only, so
    // they do not change which split wins (the cost is K_T + K_I * x with K_I > 0);
    // they scale the reported costs. 1 and 1 as in Embree's defaults.
    float k_t = 1.0f;
    float k_i = 1.0f;

    static constexpr unsigned kMinBins = 2;
    static constexpr unsigned kMaxBins = 64;

    // Every problem, each naming the parameter; empty when the parameters are usable.
    std::vector<std::string> problems() const;
};

}  // namespace bvh::core
