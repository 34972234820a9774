#include "core/refit.h"

#include <stdexcept>
#include <string>

namespace bvh::core {

Bvh refit(const Bvh& tree, const std::vector<PrimRef>& prims) {
    Bvh out = tree;
    if (out.nodes.empty()) return out;
    // Post-order: a node is refitted after both children.
    std::vector<std::pair<uint32_t, bool>> stack{{out.root, false}};
    while (!stack.empty()) {
        const auto [n, children_done] = stack.back();
        stack.pop_back();
        BvhNode& node = out.nodes.at(n);
        if (node.is_leaf()) {
            Aabb box;
            for (uint32_t k = node.first; k < node.first + node.count; ++k) {
                const uint32_t id = out.prim_ids.at(k);
                if (id >= prims.size())
                    throw std::invalid_argument("refit: leaf " + std::to_string(n) + " names primitive " +
                                                std::to_string(id) + " of " + std::to_string(prims.size()));
                box.extend(prims[id].box);
            }
            node.box = box;
        } else if (children_done) {
            Aabb box = out.nodes.at(node.left).box;
            box.extend(out.nodes.at(node.right).box);
            node.box = box;
        } else {
            stack.push_back({n, true});
            stack.push_back({node.left, false});
            stack.push_back({node.right, false});
        }
    }
    return out;
}

}  // namespace bvh::core
