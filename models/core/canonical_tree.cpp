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
        if (it.parent != BvhNode::kNone) (it.is_right ? out[it.parent].right : out[it.parent].left) = idx;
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
            s << " children (" << a[i].left << "," << a[i].right << ") vs (" << b[i].left << "," << b[i].right << ")";
        if (a[i].prims != b[i].prims) s << " leaf prims (" << a[i].prims.size() << " vs " << b[i].prims.size() << ")";
        return s.str();
    }
    if (a.size() != b.size()) {
        std::ostringstream s;
        s << "node counts differ: " << a.size() << " vs " << b.size();
        return s.str();
    }
    return {};
}

namespace {

// Nodes in each node's subtree (itself included): a canonical node's right
// child is its index + 1 + the left subtree's size.
std::vector<uint32_t> subtree_sizes(const Bvh& t) {
    std::vector<uint32_t> size(t.nodes.size(), 1);
    if (t.nodes.empty()) return size;
    // Pre-order, then sizes in reverse: children come after their parent.
    std::vector<uint32_t> order, stack{t.root};
    order.reserve(t.nodes.size());
    while (!stack.empty()) {
        const uint32_t i = stack.back();
        stack.pop_back();
        order.push_back(i);
        if (!t.nodes[i].is_leaf()) stack.push_back(t.nodes[i].right), stack.push_back(t.nodes[i].left);
    }
    for (auto it = order.rbegin(); it != order.rend(); ++it)
        if (!t.nodes[*it].is_leaf()) size[*it] = 1 + size[t.nodes[*it].left] + size[t.nodes[*it].right];
    return size;
}

}  // namespace

std::string tree_difference(const Bvh& a, const Bvh& b) {
    if (a.nodes.empty() || b.nodes.empty()) {
        if (a.nodes.empty() && b.nodes.empty()) return {};
        return first_difference(canonical_form(a), canonical_form(b));
    }
    const std::vector<uint32_t> size_a = subtree_sizes(a), size_b = subtree_sizes(b);
    std::vector<std::pair<uint32_t, uint32_t>> stack{{a.root, b.root}};
    std::vector<uint32_t> prims_a, prims_b;
    for (uint32_t idx = 0; !stack.empty(); ++idx) {
        const auto [ia, ib] = stack.back();
        stack.pop_back();
        const BvhNode &na = a.nodes[ia], &nb = b.nodes[ib];
        auto children = [idx](const BvhNode& n, const std::vector<uint32_t>& size) {
            return n.is_leaf() ? std::pair(BvhNode::kNone, BvhNode::kNone) : std::pair(idx + 1, idx + 1 + size[n.left]);
        };
        const auto ca = children(na, size_a), cb = children(nb, size_b);
        auto leaf_prims = [](const Bvh& t, const BvhNode& n, std::vector<uint32_t>& out) {
            out.clear();
            if (n.is_leaf()) out.assign(t.prim_ids.begin() + n.first, t.prim_ids.begin() + n.first + n.count);
            std::sort(out.begin(), out.end());
        };
        leaf_prims(a, na, prims_a);
        leaf_prims(b, nb, prims_b);
        if (!(na.box == nb.box) || ca != cb || prims_a != prims_b) {
            std::ostringstream s;
            s << "node " << idx << " (pre-order) differs:";
            if (na.box != nb.box) s << " box";
            if (ca != cb)
                s << " children (" << ca.first << "," << ca.second << ") vs (" << cb.first << "," << cb.second << ")";
            if (prims_a != prims_b) s << " leaf prims (" << prims_a.size() << " vs " << prims_b.size() << ")";
            return s.str();
        }
        if (!na.is_leaf()) stack.push_back({na.right, nb.right}), stack.push_back({na.left, nb.left});
    }
    return {};
}

}  // namespace bvh::core
