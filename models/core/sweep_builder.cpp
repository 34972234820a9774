#include "core/sweep_builder.h"

#include "core/sah.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace bvh::core {

namespace {

// What every node of the build shares: the three sorted orders, the sweep's
// area buffer and the partition's scratch, sized once for the whole scene.
struct SweepState {
    const std::vector<PrimRef>& prims;
    std::vector<uint32_t> order[3];  // order[a]: positions into `prims`, sorted by centre on axis a, then id
    std::vector<double> right_area;
    std::vector<uint8_t> goes_left;
    std::vector<uint32_t> scratch;
    Bvh bvh;
    BuildStats stats;

    explicit SweepState(const std::vector<PrimRef>& p)
        : prims(p), right_area(p.size() + 1), goes_left(p.size()), scratch(p.size()) {
        for (int a = 0; a < 3; ++a) {
            order[a].resize(p.size());
            std::iota(order[a].begin(), order[a].end(), 0u);
            std::sort(order[a].begin(), order[a].end(), [&](uint32_t i, uint32_t j) {
                const float ci = p[i].centre_half()[a], cj = p[j].centre_half()[a];
                return ci < cj || (ci == cj && p[i].id < p[j].id);
            });
        }
    }
};

// A node's primitives [begin, end) of the sorted orders, as the build's stack holds it.
struct Task {
    uint32_t node;
    std::size_t begin, end;
    uint32_t depth;
};

struct Split {
    int axis = -1;
    std::size_t k = 0;  // left = first k of the axis' sorted order
};

void make_leaf(SweepState& s, const Task& t) {
    BvhNode& leaf = s.bvh.nodes[t.node];
    leaf.first = static_cast<uint32_t>(s.bvh.prim_ids.size());
    leaf.count = static_cast<uint32_t>(t.end - t.begin);
    for (std::size_t i = t.begin; i < t.end; ++i) s.bvh.prim_ids.push_back(s.prims[s.order[0][i]].id);
    std::sort(s.bvh.prim_ids.begin() + leaf.first, s.bvh.prim_ids.end());
    ++s.stats.leaves;
}

// Every position on every axis, the cheapest by SAH.
Split best_split(SweepState& s, const Task& t) {
    const std::size_t n = t.end - t.begin;
    // A node of zero area (flat on two axes) is measured by half perimeters,
    // as sah.h does; equal costs prefer the more balanced split, so that a
    // set of identical boxes is halved instead of peeled one by one.
    const bool perimeter = !(surface_area(s.bvh.nodes[t.node].box) > 0.0);
    auto measure = [perimeter](const Aabb& b) {
        if (!perimeter) return surface_area(b);
        return (double(b.hi.x) - b.lo.x) + (double(b.hi.y) - b.lo.y) + (double(b.hi.z) - b.lo.z);
    };
    auto imbalance = [n](std::size_t k) { return k > n / 2 ? k - n / 2 : n / 2 - k; };
    double best_cost = 0.0;
    Split best;
    for (int a = 0; a < 3; ++a) {
        const uint32_t* ord = s.order[a].data() + t.begin;
        Aabb rb;
        for (std::size_t k = n; k >= 1; --k) {
            rb.extend(s.prims[ord[k - 1]].box);
            s.right_area[k - 1] = measure(rb);  // right side = [k-1, n)
        }
        Aabb lb;
        for (std::size_t k = 1; k < n; ++k) {
            lb.extend(s.prims[ord[k - 1]].box);
            const double c = measure(lb) * double(k) + s.right_area[k] * double(n - k);
            if (best.axis < 0 || c < best_cost || (c == best_cost && imbalance(k) < imbalance(best.k))) {
                best_cost = c;
                best = Split{a, k};
            }
        }
    }
    return best;
}

// Marks the left side, stably partitions every other order by the mark, and
// adds the two children with their boxes; returns the left child's index.
uint32_t split_node(SweepState& s, const Task& t, const Split& split) {
    const std::size_t n = t.end - t.begin;
    const uint32_t* best = s.order[split.axis].data() + t.begin;
    for (std::size_t k = 0; k < n; ++k) s.goes_left[best[k]] = k < split.k;
    Aabb left_box, right_box;
    for (std::size_t k = 0; k < n; ++k) (k < split.k ? left_box : right_box).extend(s.prims[best[k]].box);
    for (int a = 0; a < 3; ++a) {
        if (a == split.axis) continue;
        uint32_t* ord = s.order[a].data() + t.begin;
        std::size_t l = 0, r = split.k;
        for (std::size_t k = 0; k < n; ++k) s.scratch[s.goes_left[ord[k]] ? l++ : r++] = ord[k];
        std::copy(s.scratch.begin(), s.scratch.begin() + n, ord);
    }
    const auto left = static_cast<uint32_t>(s.bvh.nodes.size());
    s.bvh.nodes[t.node].left = left;
    s.bvh.nodes[t.node].right = left + 1;
    s.bvh.nodes.push_back(BvhNode{left_box});
    s.bvh.nodes.push_back(BvhNode{right_box});
    ++s.stats.inner_nodes;
    return left;
}

}  // namespace

Bvh build_sweep(const std::vector<PrimRef>& prims, const BuildParams& params, BuildStats* stats) {
    const auto problems = params.problems();
    if (!problems.empty()) throw std::invalid_argument("build parameters: " + problems.front());
    if (prims.empty()) throw std::invalid_argument("sweep builder: no primitives");
    SweepState s(prims);
    s.bvh.nodes.push_back(BvhNode{bounds_of(prims.data(), prims.size())});
    std::vector<Task> stack{{0, 0, prims.size(), 0}};
    while (!stack.empty()) {
        const Task t = stack.back();
        stack.pop_back();
        s.stats.max_depth = std::max(s.stats.max_depth, t.depth);
        const std::size_t n = t.end - t.begin;
        if (n <= params.max_leaf) {
            make_leaf(s, t);
            continue;
        }
        s.stats.prim_visits += 3 * n;
        const Split split = best_split(s, t);
        const uint32_t left = split_node(s, t, split);
        const std::size_t mid = t.begin + split.k;
        stack.push_back({left + 1, mid, t.end, t.depth + 1});
        stack.push_back({left, t.begin, mid, t.depth + 1});
    }
    if (stats) *stats = s.stats;
    return std::move(s.bvh);
}

}  // namespace bvh::core
