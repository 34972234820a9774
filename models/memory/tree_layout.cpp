#include "memory/tree_layout.h"

#include "sim/host_memory.h"

#include <algorithm>
#include <vector>

namespace bvh::mem {

namespace {

// The tree comes back through a buffer of this many bytes, reused: a whole
// region's copy (tens of MB on a big scene) would be page-faulted in and
// zero-filled only to be decoded once.
constexpr uint64_t kChunkBytes = 64 * 1024;
static_assert(kChunkBytes % TreeLayout::kNodeBytes == 0 && kChunkBytes % TreeLayout::kIdBytes == 0);

using Read = std::function<void(uint64_t, void*, uint64_t)>;

core::BvhNode decode(const uint8_t* rec, uint32_t i, uint32_t prims) {
    const TreeLayout::NodeWords w = TreeLayout::decode_node(rec);
    core::BvhNode n;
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
    return n;
}

// The node records, decoded chunk by chunk; the vector is only reserved, so
// each node is written once (no value-initialisation first).
void read_nodes(const Read& read, uint32_t nodes, uint32_t prims, std::vector<uint32_t>& buf,
                std::vector<core::BvhNode>& out) {
    out.reserve(nodes);
    sim::advise_huge_pages(out);  // written once, front to back: a fault per 2 MiB (Dragon 67 ms -> 23 ms)
    const uint32_t per_chunk = kChunkBytes / TreeLayout::kNodeBytes;
    for (uint32_t i = 0; i < nodes;) {
        const uint32_t n = std::min(per_chunk, nodes - i);
        read(TreeLayout::kHeaderBytes + uint64_t(i) * TreeLayout::kNodeBytes, buf.data(),
             uint64_t(n) * TreeLayout::kNodeBytes);
        const uint8_t* rec = reinterpret_cast<const uint8_t*>(buf.data());
        for (uint32_t j = 0; j < n; ++j, ++i) out.push_back(decode(rec + j * TreeLayout::kNodeBytes, i, prims));
    }
}

void read_ids(const Read& read, uint64_t at, uint32_t prims, std::vector<uint32_t>& buf, std::vector<uint32_t>& out) {
    out.reserve(prims);
    sim::advise_huge_pages(out);
    const uint32_t per_chunk = kChunkBytes / TreeLayout::kIdBytes;
    for (uint32_t i = 0; i < prims;) {
        const uint32_t n = std::min(per_chunk, prims - i);
        read(at + uint64_t(i) * TreeLayout::kIdBytes, buf.data(), uint64_t(n) * TreeLayout::kIdBytes);
        out.insert(out.end(), buf.begin(), buf.begin() + n);
        i += n;
    }
}

}  // namespace

core::Bvh read_tree(const Read& read) {
    uint32_t h[16];
    read(0, h, sizeof h);
    if (h[0] != TreeLayout::kMagic || h[1] != TreeLayout::kVersion)
        throw std::runtime_error("tree in DRAM: bad header (magic or version)");
    const uint32_t nodes = h[2], prims = h[3];
    if (prims == 0 || nodes == 0 || nodes > 2 * uint64_t(prims) - 1 || h[5] != TreeLayout::kHeaderBytes ||
        h[6] != TreeLayout::ids_offset(prims))
        throw std::runtime_error("tree in DRAM: inconsistent header (" + std::to_string(nodes) + " nodes, " +
                                 std::to_string(prims) + " primitives)");
    std::vector<uint32_t> buf(kChunkBytes / sizeof(uint32_t));
    core::Bvh bvh;
    bvh.root = h[4];
    read_nodes(read, nodes, prims, buf, bvh.nodes);
    read_ids(read, h[6], prims, buf, bvh.prim_ids);
    return bvh;
}

}  // namespace bvh::mem
