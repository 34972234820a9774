// Figures of a finished tree for reports: counts, depth, SAH cost.
#pragma once

#include "core/build_params.h"
#include "core/bvh.h"

namespace bvh::core {

struct TreeMetrics {
    uint64_t nodes = 0, inner_nodes = 0, leaves = 0;
    uint32_t depth = 0;  // longest root-to-leaf path in edges
    uint32_t max_leaf_size = 0;
    double mean_leaf_size = 0.0;
    // SAH cost normalised by the root (paper §2 summed over the tree):
    //   sum_inner K_T SA(n)/SA(root) + sum_leaves K_I N SA(l)/SA(root),
    // in double. A root of zero area uses half perimeters instead, as sah.h does.
    double sah_cost = 0.0;
};

TreeMetrics measure_tree(const Bvh& bvh, const BuildParams& params);

}  // namespace bvh::core
