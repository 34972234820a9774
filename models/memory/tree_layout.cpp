#include "memory/tree_layout.h"

#include <vector>

namespace bvh::mem {

core::Bvh read_tree(const std::function<void(uint64_t, void*, uint64_t)>& read) {
    uint32_t h[16];
    read(0, h, sizeof h);
    if (h[0] != TreeLayout::kMagic || h[1] != TreeLayout::kVersion)
        throw std::runtime_error("tree in DRAM: bad header (magic or version)");
    const uint32_t nodes = h[2], prims = h[3];
    if (prims == 0 || nodes == 0 || nodes > 2 * uint64_t(prims) - 1 || h[5] != TreeLayout::kHeaderBytes ||
        h[6] != TreeLayout::ids_offset(prims))
        throw std::runtime_error("tree in DRAM: inconsistent header (" + std::to_string(nodes) + " nodes, " +
                                 std::to_string(prims) + " primitives)");
    std::vector<uint8_t> raw(uint64_t(nodes) * TreeLayout::kNodeBytes);
    read(TreeLayout::kHeaderBytes, raw.data(), raw.size());
    core::Bvh bvh;
    bvh.root = h[4];
    bvh.prim_ids.resize(prims);
    read(h[6], bvh.prim_ids.data(), uint64_t(prims) * TreeLayout::kIdBytes);
    bvh.nodes.resize(nodes);
    for (uint32_t i = 0; i < nodes; ++i) {
        const TreeLayout::NodeWords w = TreeLayout::decode_node(raw.data() + uint64_t(i) * TreeLayout::kNodeBytes);
        core::BvhNode& n = bvh.nodes[i];
        n.box = w.box;
        if (w.leaf()) {
            n.first = w.a;
            n.count = w.leaf_count();
            if (uint64_t(w.a) + n.count > prims)
                throw std::runtime_error("tree in DRAM: leaf " + std::to_string(i) + " beyond the ids");
        } else {
            n.left = w.a;
            n.right = w.b;
        }
    }
    return bvh;
}

}  // namespace bvh::mem
