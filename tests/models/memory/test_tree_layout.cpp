// The tree's binary layout read back (memory/tree_layout.h): a tree of
// thousands of nodes and tens of thousands of IDs, bigger than the reader's
// buffer, decodes record for record in reads of bounded size, and a bad leaf
// is named by its index wherever it lies.
#include "memory/tree_layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

using namespace bvh;
using mem::TreeLayout;

namespace {

constexpr uint32_t kPrims = 40000, kNodes = 5000;  // 156 KiB of IDs, 156 KiB of nodes

core::Aabb box_of(uint32_t i) {
    const float f = static_cast<float>(i);
    const glm::vec3 lo{f, f + 0.5f, -f};
    return core::Aabb{lo, lo + glm::vec3(1.0f)};
}
bool is_leaf(uint32_t i) { return i % 2 == 1; }
uint32_t first_of(uint32_t i) { return i * 7 % (kPrims - 8); }
uint32_t count_of(uint32_t i) { return 1 + i % 4; }

// A tree region as the tree writer leaves it: header, nodes, IDs.
std::vector<uint8_t> region() {
    std::vector<uint8_t> r(TreeLayout::bytes(kPrims));
    TreeLayout::encode_header(kNodes, kPrims, r.data());
    for (uint32_t i = 0; i < kNodes; ++i) {
        uint8_t* rec = r.data() + TreeLayout::kHeaderBytes + uint64_t(i) * TreeLayout::kNodeBytes;
        if (is_leaf(i))
            TreeLayout::encode_node(box_of(i), first_of(i), TreeLayout::kLeafBit | count_of(i), rec);
        else
            TreeLayout::encode_node(box_of(i), i + 1, i + 2, rec);
    }
    for (uint32_t k = 0; k < kPrims; ++k) {
        const uint32_t id = 3 * k + 1;
        std::memcpy(r.data() + TreeLayout::ids_offset(kPrims) + uint64_t(k) * TreeLayout::kIdBytes, &id, 4);
    }
    return r;
}

struct Reader {
    const std::vector<uint8_t>& r;
    uint64_t largest = 0;
    void operator()(uint64_t off, void* d, uint64_t n) {
        ASSERT_LE(off + n, r.size());
        std::memcpy(d, r.data() + off, n);
        largest = std::max(largest, n);
    }
};

}  // namespace

TEST(TreeLayout, ATreeBiggerThanTheReadBufferDecodesRecordForRecord) {
    const std::vector<uint8_t> r = region();
    Reader reader{r};
    const core::Bvh t = mem::read_tree([&](uint64_t off, void* d, uint64_t n) { reader(off, d, n); });
    ASSERT_EQ(t.nodes.size(), kNodes);
    ASSERT_EQ(t.prim_ids.size(), kPrims);
    EXPECT_EQ(t.root, 0u);
    for (uint32_t i = 0; i < kNodes; ++i) {
        const core::BvhNode& n = t.nodes[i];
        ASSERT_EQ(n.box.lo, box_of(i).lo) << "node " << i;
        ASSERT_EQ(n.box.hi, box_of(i).hi) << "node " << i;
        ASSERT_EQ(n.is_leaf(), is_leaf(i)) << "node " << i;
        if (is_leaf(i)) {
            ASSERT_EQ(n.first, first_of(i)) << "node " << i;
            ASSERT_EQ(n.count, count_of(i)) << "node " << i;
        } else {
            ASSERT_EQ(n.left, i + 1) << "node " << i;
            ASSERT_EQ(n.right, i + 2) << "node " << i;
        }
    }
    for (uint32_t k = 0; k < kPrims; ++k) ASSERT_EQ(t.prim_ids[k], 3 * k + 1) << "id " << k;
    // Read in pieces, not as one copy of the nodes (160 000 bytes) or the IDs.
    EXPECT_LE(reader.largest, 64u * 1024);
}

TEST(TreeLayout, ALeafBeyondTheIdsIsNamedByItsIndex) {
    std::vector<uint8_t> r = region();
    const uint32_t bad = 4097;  // past the first 64 KiB of node records
    TreeLayout::encode_node(box_of(bad), kPrims - 1, TreeLayout::kLeafBit | 2u,
                            r.data() + TreeLayout::kHeaderBytes + uint64_t(bad) * TreeLayout::kNodeBytes);
    Reader reader{r};
    try {
        mem::read_tree([&](uint64_t off, void* d, uint64_t n) { reader(off, d, n); });
        FAIL() << "no error for a leaf beyond the ids";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("leaf 4097 beyond the ids"), std::string::npos) << e.what();
    }
}

TEST(TreeLayout, AnInconsistentHeaderIsRefused) {
    std::vector<uint8_t> r = region();
    const uint32_t too_many = 2 * kPrims;  // more nodes than a tree of kPrims can have
    std::memcpy(r.data() + 8, &too_many, 4);
    Reader reader{r};
    EXPECT_THROW(mem::read_tree([&](uint64_t off, void* d, uint64_t n) { reader(off, d, n); }), std::runtime_error);
}
