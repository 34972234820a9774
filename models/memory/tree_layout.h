// The tree in DRAM ("bvhsim-tree-1" binary layout), as the tree writer puts it
// at the output address and the traversal stub reads it. Little endian.
//
//   offset 0   header, 64 bytes:
//                u32 magic 'B','V','H','1' (0x31485642)   u32 version (1)
//                u32 node_count   u32 prim_count   u32 root (0)
//                u32 nodes_offset (64)   u32 ids_offset   the rest zero
//   nodes      node_count records of 32 bytes:
//                f32 min[3]  f32 max[3]  u32 a  u32 b
//                inner node: a = left child index, b = right child index (bit 31 clear)
//                leaf:       a = first index into ids, b = 0x80000000 | primitive count
//   ids        prim_count u32 triangle ids, each leaf's ids contiguous
//
// ids_offset is fixed before the build as 64 + 32 * (2N - 1) rounded up to 64,
// the most nodes a tree of N primitives can have.
#pragma once

#include "core/bvh.h"

#include <cstdint>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>

namespace bvh::mem {

struct TreeLayout {
    static constexpr uint32_t kMagic = 0x31485642u;  // "BVH1"
    static constexpr uint32_t kVersion = 1;
    static constexpr uint32_t kHeaderBytes = 64;
    static constexpr uint32_t kNodeBytes = 32;
    static constexpr uint32_t kIdBytes = 4;
    static constexpr uint32_t kLeafBit = 0x80000000u;

    // Regions in DRAM (the ids, a pair's scene share, a tree above it) start
    // at multiples of 64 bytes, the header's size. Assumption: the paper gives
    // no alignment; 64 keeps every region's start on a cache line of the host.
    static constexpr uint64_t kAlignBytes = 64;
    static constexpr uint64_t align(uint64_t bytes) { return (bytes + kAlignBytes - 1) / kAlignBytes * kAlignBytes; }

    static uint64_t ids_offset(uint64_t prims) { return align(kHeaderBytes + kNodeBytes * (2 * prims - 1)); }
    static uint64_t bytes(uint64_t prims) { return ids_offset(prims) + kIdBytes * prims; }
    // The most primitives whose ID offset fits the header's 32-bit field (67,108,862).
    static constexpr uint64_t kMaxPrims = (0xFFFFFFFFull - kHeaderBytes - 63) / (2 * kNodeBytes);

    static void encode_node(const core::Aabb& box, uint32_t a, uint32_t b, uint8_t* out) {
        const auto f = core::to_floats(box);
        std::memcpy(out, f.data(), 24);
        std::memcpy(out + 24, &a, 4);
        std::memcpy(out + 28, &b, 4);
    }
    // A node record as encode_node wrote it: the box and the words a, b.
    struct NodeWords {
        core::Aabb box;
        uint32_t a = 0, b = 0;
        bool leaf() const { return b & kLeafBit; }
        uint32_t leaf_count() const { return b & ~kLeafBit; }
    };
    static NodeWords decode_node(const uint8_t* in) {
        float f[6];
        NodeWords n;
        std::memcpy(f, in, 24);
        std::memcpy(&n.a, in + 24, 4);
        std::memcpy(&n.b, in + 28, 4);
        n.box = core::from_floats(f);
        return n;
    }
    static void encode_header(uint32_t nodes, uint32_t prims, uint8_t* out) {
        const uint32_t h[7] = {
            kMagic, kVersion, nodes, prims, 0, kHeaderBytes, static_cast<uint32_t>(ids_offset(prims))};
        std::memset(out, 0, kHeaderBytes);
        std::memcpy(out, h, sizeof h);
    }
};

// Reads a tree through `read(offset, data, bytes)` (offsets from the output
// address) and checks the header; throws std::runtime_error on a bad one.
core::Bvh read_tree(const std::function<void(uint64_t, void*, uint64_t)>& read);

}  // namespace bvh::mem
