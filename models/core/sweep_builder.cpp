#include "core/sweep_builder.h"

#include "core/sah.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace bvh::core {

// One function of about 100 lines on purpose: the three sorted orders, the
// sweep's area buffers and the partition scratch are shared by every node, and
// the sweep, the partition and the recursion read better together than as
// functions that pass all of them around.
Bvh build_sweep(const std::vector<PrimRef>& prims, const BuildParams& params, BuildStats* stats) {
    const auto problems = params.problems();
    if (!problems.empty()) throw std::invalid_argument("build parameters: " + problems.front());
    if (prims.empty()) throw std::invalid_argument("sweep builder: no primitives");
    const std::size_t n_all = prims.size();

    // order[a] holds positions into `prims`, sorted by centre on axis a, then id.
    std::vector<uint32_t> order[3];
    for (int a = 0; a < 3; ++a) {
        order[a].resize(n_all);
        std::iota(order[a].begin(), order[a].end(), 0u);
        std::sort(order[a].begin(), order[a].end(), [&](uint32_t i, uint32_t j) {
            const float ci = prims[i].centre_half()[a], cj = prims[j].centre_half()[a];
            return ci < cj || (ci == cj && prims[i].id < prims[j].id);
        });
    }
    std::vector<double> right_area(n_all + 1);
    std::vector<uint8_t> goes_left(n_all);
    std::vector<uint32_t> scratch(n_all);

    BuildStats st;
    Bvh bvh;
    bvh.nodes.push_back(BvhNode{bounds_of(prims.data(), n_all)});
    struct Task {
        uint32_t node;
        std::size_t begin, end;
        uint32_t depth;
    };
    std::vector<Task> stack{{0, 0, n_all, 0}};
    while (!stack.empty()) {
        const Task t = stack.back();
        stack.pop_back();
        st.max_depth = std::max(st.max_depth, t.depth);
        const std::size_t n = t.end - t.begin;
        if (n <= params.max_leaf) {
            BvhNode& leaf = bvh.nodes[t.node];
            leaf.first = static_cast<uint32_t>(bvh.prim_ids.size());
            leaf.count = static_cast<uint32_t>(n);
            for (std::size_t i = t.begin; i < t.end; ++i) bvh.prim_ids.push_back(prims[order[0][i]].id);
            std::sort(bvh.prim_ids.begin() + leaf.first, bvh.prim_ids.end());
            ++st.leaves;
            continue;
        }
        st.prim_visits += 3 * n;
        // A node of zero area (flat on two axes) is measured by half perimeters,
        // as sah.h does; equal costs prefer the more balanced split, so that a
        // set of identical boxes is halved instead of peeled one by one.
        const bool perimeter = !(surface_area(bvh.nodes[t.node].box) > 0.0);
        auto measure = [perimeter](const Aabb& b) {
            if (!perimeter) return surface_area(b);
            return (double(b.hi.x) - b.lo.x) + (double(b.hi.y) - b.lo.y) + (double(b.hi.z) - b.lo.z);
        };
        auto imbalance = [n](std::size_t k) { return k > n / 2 ? k - n / 2 : n / 2 - k; };
        double best_cost = 0.0;
        int best_axis = -1;
        std::size_t best_k = 0;  // left = first k of the sorted order
        for (int a = 0; a < 3; ++a) {
            const uint32_t* ord = order[a].data() + t.begin;
            Aabb rb;
            for (std::size_t k = n; k >= 1; --k) {
                rb.extend(prims[ord[k - 1]].box);
                right_area[k - 1] = measure(rb);  // right side = [k-1, n)
            }
            Aabb lb;
            for (std::size_t k = 1; k < n; ++k) {
                lb.extend(prims[ord[k - 1]].box);
                const double c = measure(lb) * double(k) + right_area[k] * double(n - k);
                if (best_axis < 0 || c < best_cost ||
                    (c == best_cost && imbalance(k) < imbalance(best_k))) {
                    best_cost = c;
                    best_axis = a;
                    best_k = k;
                }
            }
        }
        // Mark the left side, then stably partition every order by the mark.
        const uint32_t* best = order[best_axis].data() + t.begin;
        for (std::size_t k = 0; k < n; ++k) goes_left[best[k]] = k < best_k;
        Aabb left_box, right_box;
        for (std::size_t k = 0; k < n; ++k)
            (k < best_k ? left_box : right_box).extend(prims[best[k]].box);
        for (int a = 0; a < 3; ++a) {
            if (a == best_axis) continue;
            uint32_t* ord = order[a].data() + t.begin;
            std::size_t l = 0, r = best_k;
            for (std::size_t k = 0; k < n; ++k) scratch[goes_left[ord[k]] ? l++ : r++] = ord[k];
            std::copy(scratch.begin(), scratch.begin() + n, ord);
        }
        const auto left = static_cast<uint32_t>(bvh.nodes.size());
        bvh.nodes[t.node].left = left;
        bvh.nodes[t.node].right = left + 1;
        bvh.nodes.push_back(BvhNode{left_box});
        bvh.nodes.push_back(BvhNode{right_box});
        ++st.inner_nodes;
        const std::size_t mid = t.begin + best_k;
        stack.push_back({left + 1, mid, t.end, t.depth + 1});
        stack.push_back({left, t.begin, mid, t.depth + 1});
    }
    if (stats) *stats = st;
    return bvh;
}

}  // namespace bvh::core
