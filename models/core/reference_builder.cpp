#include "core/reference_builder.h"

#include "core/bin_mapping.h"
#include "core/bins.h"

#include <algorithm>
#include <stdexcept>

namespace bvh::core {

SplitResult decide_split(const PrimRef* refs, std::size_t n, const Aabb& node_box, const BuildParams& params,
                         uint64_t* prim_visits) {
    const BinMapping m = BinMapping::of_node(node_box, params.bins);
    const BinSet bins = bin_prims(refs, n, m);
    if (prim_visits) *prim_visits += n;
    SplitResult s = best_split(bins, m, params);
    if (needs_centre_fallback(s, bins)) {
        const BinMapping mc = BinMapping::of_centres(bins.centre_bounds, params.bins);
        s = best_split(bin_prims(refs, n, mc), mc, params);
        if (prim_visits) *prim_visits += n;
        s.centre_fallback = true;
    }
    return s;
}

Bvh build_reference(std::vector<PrimRef> prims, const BuildParams& params, BuildStats* stats) {
    const auto problems = params.problems();
    if (!problems.empty()) throw std::invalid_argument("build parameters: " + problems.front());
    if (prims.empty()) throw std::invalid_argument("reference builder: no primitives");

    BuildStats st;
    Bvh bvh;
    bvh.nodes.reserve(2 * prims.size() / std::max(1u, params.max_leaf) + 1);
    bvh.prim_ids.reserve(prims.size());
    bvh.nodes.push_back(BvhNode{bounds_of(prims.data(), prims.size())});

    struct Task {
        uint32_t node;
        std::size_t begin, end;
        uint32_t depth;
    };
    std::vector<Task> stack{{0, 0, prims.size(), 0}};
    while (!stack.empty()) {
        const Task t = stack.back();
        stack.pop_back();
        st.max_depth = std::max(st.max_depth, t.depth);
        PrimRef* refs = prims.data() + t.begin;
        const std::size_t n = t.end - t.begin;
        SplitResult s;
        if (n > params.max_leaf) s = decide_split(refs, n, bvh.nodes[t.node].box, params, &st.prim_visits);
        if (!s.valid) {
            BvhNode& leaf = bvh.nodes[t.node];
            leaf.first = static_cast<uint32_t>(bvh.prim_ids.size());
            leaf.count = static_cast<uint32_t>(n);
            for (std::size_t i = 0; i < n; ++i) bvh.prim_ids.push_back(refs[i].id);
            std::sort(bvh.prim_ids.begin() + leaf.first, bvh.prim_ids.end());
            ++st.leaves;
            if (n > params.max_leaf) ++st.oversize_leaves;
            continue;
        }
        if (s.centre_fallback) ++st.centre_fallbacks;
        PrimRef* mid = std::partition(refs, refs + n, [&](const PrimRef& p) { return s.goes_left(p, params.bins); });
        const std::size_t split = t.begin + static_cast<std::size_t>(mid - refs);
        const auto left = static_cast<uint32_t>(bvh.nodes.size());
        bvh.nodes[t.node].left = left;
        bvh.nodes[t.node].right = left + 1;
        bvh.nodes.push_back(BvhNode{s.left_box});
        bvh.nodes.push_back(BvhNode{s.right_box});
        ++st.inner_nodes;
        // Right pushed first so that the left child is built first.
        stack.push_back({left + 1, split, t.end, t.depth + 1});
        stack.push_back({left, t.begin, split, t.depth + 1});
    }
    if (stats) *stats = st;
    return bvh;
}

}  // namespace bvh::core
