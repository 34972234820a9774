// Canonical form of a tree, so that trees built by different configurations
// (whose node numbering and leaf order differ) compare equal exactly when they
// have the same topology, the same node boxes and the same primitive set per leaf.
// Nodes are renumbered in depth-first pre-order, left child first; each leaf's
// ids are sorted.
#pragma once

#include "core/bvh.h"

#include <string>
#include <vector>

namespace bvh::core {

struct CanonicalNode {
    Aabb box;
    uint32_t left = BvhNode::kNone, right = BvhNode::kNone;  // pre-order indices
    std::vector<uint32_t> prims;                             // sorted; empty for inner nodes
    friend bool operator==(const CanonicalNode& a, const CanonicalNode& b) {
        return a.box == b.box && a.left == b.left && a.right == b.right && a.prims == b.prims;
    }
};

using CanonicalTree = std::vector<CanonicalNode>;

CanonicalTree canonical_form(const Bvh& bvh);

// Empty when equal; otherwise where the two first differ, for test messages.
std::string first_difference(const CanonicalTree& a, const CanonicalTree& b);

// first_difference(canonical_form(a), canonical_form(b)), the same message,
// without making either canonical form: both trees are walked in pre-order
// side by side. A canonical form costs about 70 bytes per node and one
// allocation per leaf (900 MB for the pair at 10M triangles); this costs one
// subtree size per node.
std::string tree_difference(const Bvh& a, const Bvh& b);

}  // namespace bvh::core
