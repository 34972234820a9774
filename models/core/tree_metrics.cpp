#include "core/tree_metrics.h"

#include "core/sah.h"

#include <algorithm>
#include <vector>

namespace bvh::core {

namespace {
double half_perimeter(const Aabb& b) {
    return (double(b.hi.x) - b.lo.x) + (double(b.hi.y) - b.lo.y) + (double(b.hi.z) - b.lo.z);
}
}  // namespace

TreeMetrics measure_tree(const Bvh& bvh, const BuildParams& params) {
    TreeMetrics m;
    if (bvh.nodes.empty()) return m;
    const Aabb& root = bvh.nodes[bvh.root].box;
    const bool perimeter = !(surface_area(root) > 0.0);
    auto measure = [&](const Aabb& b) { return perimeter ? half_perimeter(b) : surface_area(b); };
    const double root_measure = measure(root);
    double cost = 0.0;
    uint64_t leaf_prims = 0;
    std::vector<std::pair<uint32_t, uint32_t>> stack{{bvh.root, 0}};
    while (!stack.empty()) {
        const auto [i, depth] = stack.back();
        stack.pop_back();
        const BvhNode& n = bvh.nodes[i];
        ++m.nodes;
        m.depth = std::max(m.depth, depth);
        if (n.is_leaf()) {
            ++m.leaves;
            leaf_prims += n.count;
            m.max_leaf_size = std::max(m.max_leaf_size, n.count);
            cost += double(params.k_i) * n.count * measure(n.box);
        } else {
            ++m.inner_nodes;
            cost += double(params.k_t) * measure(n.box);
            stack.push_back({n.right, depth + 1});
            stack.push_back({n.left, depth + 1});
        }
    }
    // A root that is a single point has no measure; its cost is that of a leaf.
    m.sah_cost = root_measure > 0.0 ? cost / root_measure : double(params.k_i) * leaf_prims;
    m.mean_leaf_size = m.leaves ? double(leaf_prims) / double(m.leaves) : 0.0;
    return m;
}

}  // namespace bvh::core
