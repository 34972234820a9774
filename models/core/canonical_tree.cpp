#include "core/canonical_tree.h"

#include <algorithm>
#include <sstream>

namespace bvh::core {

CanonicalTree canonical_form(const Bvh& bvh) {
    CanonicalTree out;
    if (bvh.nodes.empty()) return out;
    out.reserve(bvh.nodes.size());
    // (source node, slot in the parent to patch with our pre-order index)
    struct Item {
        uint32_t src;
        uint32_t parent;
        bool is_right;
    };
    std::vector<Item> stack{{bvh.root, BvhNode::kNone, false}};
    while (!stack.empty()) {
        const Item it = stack.back();
        stack.pop_back();
        const auto idx = static_cast<uint32_t>(out.size());
        if (it.parent != BvhNode::kNone)
            (it.is_right ? out[it.parent].right : out[it.parent].left) = idx;
        const BvhNode& n = bvh.nodes[it.src];
        CanonicalNode c;
        c.box = n.box;
        if (n.is_leaf()) {
            c.prims.assign(bvh.prim_ids.begin() + n.first, bvh.prim_ids.begin() + n.first + n.count);
            std::sort(c.prims.begin(), c.prims.end());
        } else {
            stack.push_back({n.right, idx, true});
            stack.push_back({n.left, idx, false});
        }
        out.push_back(std::move(c));
    }
    return out;
}

std::string first_difference(const CanonicalTree& a, const CanonicalTree& b) {
    const std::size_t n = std::min(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i) {
        if (a[i] == b[i]) continue;
        std::ostringstream s;
        s << "node " << i << " (pre-order) differs:";
        if (a[i].box != b[i].box) s << " box";
        if (a[i].left != b[i].left || a[i].right != b[i].right)
            s << " children (" << a[i].left << "," << a[i].right << ") vs (" << b[i].left << ","
              << b[i].right << ")";
        if (a[i].prims != b[i].prims)
            s << " leaf prims (" << a[i].prims.size() << " vs " << b[i].prims.size() << ")";
        return s.str();
    }
    if (a.size() != b.size()) {
        std::ostringstream s;
        s << "node counts differ: " << a.size() << " vs " << b.size();
        return s.str();
    }
    return {};
}

}  // namespace bvh::core
