// A built BVH as the builders hand it over: a binary tree of nodes with boxes,
// leaves pointing at runs of triangle ids.
#pragma once

#include "core/aabb.h"

#include <cstdint>
#include <vector>

namespace bvh::core {

struct BvhNode {
    static constexpr uint32_t kNone = 0xffffffffu;
    Aabb box;
    uint32_t left = kNone, right = kNone;  // inner node: child indices
    uint32_t first = 0, count = 0;         // leaf: prim_ids[first, first + count), count >= 1
    bool is_leaf() const { return left == kNone; }
};

struct Bvh {
    std::vector<BvhNode> nodes;
    std::vector<uint32_t> prim_ids;
    uint32_t root = 0;
};

// What a build did, beyond the tree itself.
struct BuildStats {
    uint64_t inner_nodes = 0;
    uint64_t leaves = 0;
    uint64_t oversize_leaves = 0;   // leaves above max_leaf: all centres identical
    uint64_t centre_fallbacks = 0;  // nodes split with the centre-bounds mapping
    uint64_t prim_visits = 0;       // primitives binned over all passes (work bound)
    uint32_t max_depth = 0;         // root has depth 0
};

}  // namespace bvh::core
