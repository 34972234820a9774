#include "sc_fixture.h"
#include "subtree/node_collector.h"

using namespace bvh;

namespace {

struct Bench : test::UnitBench {
    std::unique_ptr<hw::NodeCollector> writer;
    sc_core::sc_fifo<hw::NodeRec> nodes{"nodes", 16};
    std::vector<std::unique_ptr<sc_core::sc_fifo<hw::IdTok>>> ids;
    std::vector<hw::NodeRec> node_todo;
    std::vector<std::pair<unsigned, hw::IdTok>> id_todo;

    explicit Bench(const sc_core::sc_module_name& n) : test::UnitBench(n) {
        cfg.partitioning_units = 2;
        writer = std::make_unique<hw::NodeCollector>("writer", cfg, clk);
        writer->in_node.bind(nodes);
        for (int p = 0; p < 2; ++p) {
            ids.push_back(std::make_unique<sc_core::sc_fifo<hw::IdTok>>(16));
            writer->in_ids[p].bind(*ids.back());
        }
    }
    void drive() override {
        for (const auto& [p, t] : id_todo) ids[p]->write(t);
        for (const auto& r : node_todo) nodes.write(r);
    }
};

using NodeCollectorTest = test::ScTest;

}  // namespace

TEST_F(NodeCollectorTest, AssemblesNodesAndIdsFromEveryUnit) {
    Bench b("bench");
    const core::Aabb box{glm::vec3(0), glm::vec3(1)};
    b.node_todo = {{0, box, 1, 2, 0}, {1, box, 0, 0, 3}, {2, box, 0, 0, 1}, {hw::NodeRec::kEnd, {}, 0, 0, 4}};
    // Leaf 1 gets IDs from both units, leaf 2 from one.
    b.id_todo = {{0, {1, 2, {3, 0}}}, {1, {1, 1, {2}}}, {1, {2, 1, {1}}}};
    sc_core::sc_start();
    ASSERT_TRUE(b.writer->done());
    const core::Bvh bvh = b.writer->take_tree();
    ASSERT_EQ(bvh.nodes.size(), 3u);
    EXPECT_EQ(bvh.nodes[0].left, 1u);
    EXPECT_EQ(bvh.nodes[0].right, 2u);
    ASSERT_EQ(bvh.nodes[1].count, 3u);
    EXPECT_EQ(
        std::vector<uint32_t>(bvh.prim_ids.begin() + bvh.nodes[1].first, bvh.prim_ids.begin() + bvh.nodes[1].first + 3),
        (std::vector<uint32_t>{0, 2, 3}));
    EXPECT_EQ(b.writer->stats().bytes, 3u * hw::NodeCollector::kNodeBytes + 4u * hw::NodeCollector::kIdBytes);
    // 24 bytes per cycle: a node record takes two words; a leaf's IDs pack into
    // words, so leaf 1's three IDs (from two units) take one, leaf 2's one ID one.
    EXPECT_EQ(b.writer->stats().busy_cycles, 3u * 2u + 1u + 1u);
}

// A leaf's IDs cost the words they fill, whether they come one per token (the
// detailed level) or eight per token (the transaction level): 4096 IDs are
// 683 words either way, not 4096 (issue 9 item 6: the levels disagreed by 49 %).
TEST_F(NodeCollectorTest, LeafIdsCostTheSameWhateverTheirTokens) {
    uint64_t cycles[2] = {};
    for (uint32_t per_token : {1u, hw::IdTok::kIds}) {
        sim::fresh_simcontext();
        Bench b("bench");
        b.node_todo = {{0, core::Aabb{}, 0, 0, 4096}, {hw::NodeRec::kEnd, {}, 0, 0, 4096}};
        for (uint32_t i = 0; i < 4096; i += per_token) {
            hw::IdTok t{0, per_token, {}};
            for (uint32_t k = 0; k < per_token; ++k) t.ids[k] = i + k;
            b.id_todo.push_back({(i / per_token) % 2, t});
        }
        sc_core::sc_start();
        ASSERT_TRUE(b.writer->done());
        EXPECT_EQ(b.writer->take_tree().nodes[0].count, 4096u);
        cycles[per_token != 1] = b.writer->stats().busy_cycles;
    }
    EXPECT_EQ(cycles[0], 2u + (4096u * 4 + 23) / 24);
    EXPECT_EQ(cycles[1], cycles[0]);
}

TEST_F(NodeCollectorTest, WaitsForMissingIds) {
    Bench b("bench");
    b.node_todo = {{0, core::Aabb{}, 0, 0, 2}, {hw::NodeRec::kEnd, {}, 0, 0, 2}};
    b.id_todo = {{0, {0, 1, {3}}}};
    sc_core::sc_start();
    EXPECT_FALSE(b.writer->done());
}

TEST_F(NodeCollectorTest, LeafWithTheWrongNumberOfIdsIsAnError) {
    Bench b("bench");
    b.node_todo = {{0, core::Aabb{}, 0, 0, 2}, {hw::NodeRec::kEnd, {}, 0, 0, 3}};
    b.id_todo = {{0, {0, 3, {3, 0, 2}}}};
    sc_core::sc_start();
    ASSERT_TRUE(b.writer->done());
    EXPECT_THROW(b.writer->take_tree(), std::runtime_error);
}
