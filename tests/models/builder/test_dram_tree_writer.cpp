// The whole builder's tree writer alone (paper §3.2.1, §4.2): nodes of the
// upper builder and of a subtree builder numbered in order of first mention,
// a subtree's root put at the node the upper builder handed off, every record
// at its byte offset of memory/tree_layout.h.
#include "builder/dram_tree_writer.h"
#include "memory/dram_channel.h"
#include "memory/tree_layout.h"
#include "sc_fixture.h"

#include <cstring>

using namespace bvh;

namespace {

constexpr uint64_t kBase = 0x1000;  // the OUTPUT register: not 0, so offsets are checked

struct Bench : sc_core::sc_module {
    hw::HwConfig cfg;
    sim::ClockDomain clk{2.0};
    std::unique_ptr<mem::DramChannel> dram;
    std::unique_ptr<hw::DramTreeWriter> writer;
    sc_core::sc_fifo<hw::NodeRec> upper_nodes{"upper_nodes", 16}, subtree_nodes{"subtree_nodes", 16};
    sc_core::sc_fifo<hw::IdTok> upper_ids{"upper_ids", 16}, subtree_ids{"subtree_ids", 16};
    std::vector<hw::NodeRec> upper_todo, subtree_todo;
    std::vector<hw::IdTok> upper_id_todo, subtree_id_todo;

    explicit Bench(const sc_core::sc_module_name& n) : sc_core::sc_module(n) {
        cfg.ram_pairs = 1;
        cfg.subtree_builders = 1;
        cfg.subtree.partitioning_units = 1;
        cfg.dram.model = mem::DramModel::simple;
        dram = std::make_unique<mem::DramChannel>("dram", 0, cfg.dram);
        writer = std::make_unique<hw::DramTreeWriter>("writer", cfg, clk, 0);
        writer->mem.socket.bind(dram->target_socket);
        writer->in_upper_node.bind(upper_nodes);
        writer->in_upper_ids[0].bind(upper_ids);
        writer->in_node[0].bind(subtree_nodes);
        writer->in_ids[0].bind(subtree_ids);
        SC_HAS_PROCESS(Bench);
        SC_THREAD(drive);
    }
    void drive() {
        // The upper builder's records first, as in the builder (its root is
        // mentioned first); the subtree's IDs before the subtree's records:
        // they must wait for their leaf's place.
        for (const auto& r : upper_todo) upper_nodes.write(r);
        for (const auto& t : subtree_id_todo) subtree_ids.write(t);
        clk.wait_cycles(10);
        for (const auto& r : subtree_todo) subtree_nodes.write(r);
        for (const auto& t : upper_id_todo) upper_ids.write(t);
    }
    uint32_t word(uint64_t offset) {
        uint32_t v = 0;
        dram->backdoor_read(kBase + offset, &v, 4);
        return v;
    }
};

hw::IdTok id_token(uint32_t node, std::vector<uint32_t> ids, uint32_t subtree) {
    hw::IdTok t;
    t.node = node;
    t.count = static_cast<uint32_t>(ids.size());
    std::copy(ids.begin(), ids.end(), t.ids);
    t.subtree = subtree;
    return t;
}

using DramTreeWriterTest = test::ScTest;

}  // namespace

TEST_F(DramTreeWriterTest, NumbersNodesAndPlacesEveryRecordAtItsOffset) {
    Bench b("bench");
    const core::Aabb root{glm::vec3(0), glm::vec3(4)}, left{glm::vec3(0), glm::vec3(1)},
        right{glm::vec3(2), glm::vec3(4)};
    // Upper builder: root 0 with children 1 (a leaf of one primitive) and 2
    // (handed off as subtree 2); its end record says one subtree is expected.
    b.upper_todo = {{0, root, 1, 2, 0, 0}, {1, left, 0, 0, 1, 0}, {hw::NodeRec::kEnd, {}, 1, 0, 0, 0}};
    b.upper_id_todo = {id_token(1, {9}, 0)};
    // Subtree builder 0: its root (local 0) is a leaf of two primitives.
    b.subtree_todo = {{0, right, 0, 0, 2, 2}, {hw::NodeRec::kEnd, {}, 0, 0, 2, 2}};
    b.subtree_id_todo = {id_token(0, {5, 7}, 2)};
    b.writer->start(3, kBase);
    sc_core::sc_start();
    ASSERT_TRUE(b.writer->done());

    using L = mem::TreeLayout;
    // Header: 3 nodes, 3 primitives, nodes at 64, IDs at 64 + 32 x 5 rounded up to 64 = 256.
    EXPECT_EQ(b.word(8), 3u);
    EXPECT_EQ(b.word(12), 3u);
    EXPECT_EQ(b.word(20), L::kHeaderBytes);
    ASSERT_EQ(L::ids_offset(3), 256u);
    EXPECT_EQ(b.word(24), 256u);
    // Node 0 (the root) points at 1 and 2; node 1 is a leaf at slot 0; node 2,
    // the subtree's root, a leaf of 2 at slot 1.
    EXPECT_EQ(b.word(64 + 24), 1u);
    EXPECT_EQ(b.word(64 + 28), 2u);
    EXPECT_EQ(b.word(96 + 24), 0u);
    EXPECT_EQ(b.word(96 + 28), L::kLeafBit | 1u);
    EXPECT_EQ(b.word(128 + 24), 1u);
    EXPECT_EQ(b.word(128 + 28), L::kLeafBit | 2u);
    float lo_x = -1;
    b.dram->backdoor_read(kBase + 128, &lo_x, 4);
    EXPECT_EQ(lo_x, 2.0f);  // node 2's box is the subtree root's
    EXPECT_EQ(b.word(256), 9u);
    EXPECT_EQ(b.word(260), 5u);
    EXPECT_EQ(b.word(264), 7u);
    // Nothing before the base was written.
    uint32_t before = 0xdeadbeef;
    b.dram->backdoor_read(kBase - 4, &before, 4);
    EXPECT_EQ(before, 0u);

    const auto& s = b.writer->stats();
    EXPECT_EQ(s.nodes, 3u);
    EXPECT_EQ(s.ids, 3u);
    EXPECT_EQ(s.subtrees, 1u);
    EXPECT_EQ(s.bytes, 3u * L::kNodeBytes + 3u * L::kIdBytes + L::kHeaderBytes);
    EXPECT_GE(s.done_cycle, 10u);  // not before the subtree's records

    // The tree reads back whole through the layout's reader.
    const core::Bvh t =
        mem::read_tree([&](uint64_t off, void* d, uint64_t n) { b.dram->backdoor_read(kBase + off, d, n); });
    ASSERT_EQ(t.nodes.size(), 3u);
    EXPECT_EQ(t.prim_ids, (std::vector<uint32_t>{9, 5, 7}));
}

TEST_F(DramTreeWriterTest, NotDoneWhileASubtreeIsMissing) {
    Bench b("bench");
    // The upper builder expects one subtree that never comes.
    b.upper_todo = {{0, core::Aabb{glm::vec3(0), glm::vec3(1)}, 1, 2, 0, 0}, {hw::NodeRec::kEnd, {}, 1, 0, 0, 0}};
    b.writer->start(2, kBase);
    sc_core::sc_start();
    EXPECT_FALSE(b.writer->done());
    EXPECT_EQ(b.writer->stats().subtrees, 0u);
}
