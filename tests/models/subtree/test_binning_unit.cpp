#include "sc_fixture.h"
#include "units/binning_unit.h"

using namespace bvh;

namespace {

struct Bench : test::UnitBench {
    std::unique_ptr<hw::BinningUnit> unit;
    std::vector<std::unique_ptr<sc_core::sc_fifo<hw::BinnedTok>>> outs;
    std::vector<std::unique_ptr<test::FifoSink<hw::BinnedTok>>> sinks;  // left, right of thread 0
    std::vector<hw::PrimTok> todo;

    Bench(const sc_core::sc_module_name& n, unsigned axis) : test::UnitBench(n) {
        cfg.threads = 1;
        cfg.build.bins = 16;
        cfg.buffer_capacity = 64;
        unit = std::make_unique<hw::BinningUnit>("bin", 0, axis, cfg, clk, 128);
        for (int c = 0; c < 2; ++c) {
            outs.push_back(std::make_unique<sc_core::sc_fifo<hw::BinnedTok>>(64));
            sinks.push_back(std::make_unique<test::FifoSink<hw::BinnedTok>>(c ? "right" : "left", clk));
            unit->out_binned[c].bind(*outs.back());
            sinks.back()->in.bind(*outs.back());
        }
    }
    void drive() override {
        for (const auto& t : todo) unit->in_prims->write(t);
    }
};

core::PrimRef point(float x, float y, float z) { return {core::Aabb{{x, y, z}, {x, y, z}}, 0}; }

using BinningUnitTest = test::ScTest;

}  // namespace

TEST_F(BinningUnitTest, EdgeCentresOnX) {
    Bench b("bench", 0);
    hw::ThreadJob job;
    job.map[0] = core::BinMapping::of_node(core::Aabb{{0, 0, 0}, {16, 1, 0}}, 16);   // left child
    job.map[1] = core::BinMapping::of_node(core::Aabb{{16, 0, 0}, {48, 1, 0}}, 16);  // right child
    // A boundary, the max face, the min face, the middle of a bin; then the same on the right child.
    const std::vector<core::PrimRef> prims{point(4, 0, 0),    point(16, 0, 0), point(0, 0, 0),
                                           point(9.5f, 0, 0), point(18, 0, 0), point(48, 0, 0)};
    b.todo.push_back(hw::PrimTok{0, false, {{prims.data(), 4, 0}, {}}, &job});
    b.todo.push_back(hw::PrimTok{0, false, {{}, {prims.data() + 4, 2, 4}}, &job});
    b.todo.push_back(hw::PrimTok{0, true, {}, &job});
    sc_core::sc_start();
    ASSERT_EQ(b.sinks[0]->got.size(), 2u);  // the run and the close
    ASSERT_EQ(b.sinks[1]->got.size(), 2u);
    const hw::BinnedTok& l = b.sinks[0]->got[0].token;
    EXPECT_EQ(std::vector<int>(l.bins, l.bins + 4), (std::vector<int>{4, 15, 0, 9}));
    const hw::BinnedTok& r = b.sinks[1]->got[0].token;
    EXPECT_EQ(std::vector<int>(r.bins, r.bins + 2), (std::vector<int>{1, 15}));
    EXPECT_TRUE(b.sinks[0]->got[1].token.last);
    EXPECT_TRUE(b.sinks[1]->got[1].token.last);
    EXPECT_EQ(b.unit->stats().prims, 6u);
}

TEST_F(BinningUnitTest, ZeroExtentAxisBinsToZero) {
    Bench b("bench", 2);  // the z unit; both children are flat in z
    hw::ThreadJob job;
    job.map[0] = core::BinMapping::of_node(core::Aabb{{0, 0, 5}, {16, 1, 5}}, 16);
    const std::vector<core::PrimRef> prims{point(1, 0, 5), point(15, 1, 5)};
    b.todo.push_back(hw::PrimTok{0, false, {{prims.data(), 2, 0}, {}}, &job});
    sc_core::sc_start();
    ASSERT_EQ(b.sinks[0]->got.size(), 1u);
    EXPECT_EQ(b.sinks[0]->got[0].token.bins[0], 0);
    EXPECT_EQ(b.sinks[0]->got[0].token.bins[1], 0);
    EXPECT_EQ(b.sinks[0]->got[0].token.axis, 2);
}

TEST_F(BinningUnitTest, OnePerCycleThroughAPipeline) {
    Bench b("bench", 0);
    hw::ThreadJob job;
    job.map[0] = core::BinMapping::of_node(core::Aabb{{0, 0, 0}, {16, 1, 1}}, 16);
    std::vector<core::PrimRef> prims(16, point(3, 0, 0));
    // Two runs arriving together: the second waits for the first to be through.
    b.todo.push_back(hw::PrimTok{0, false, {{prims.data(), 10, 0}, {}}, &job});
    b.todo.push_back(hw::PrimTok{0, false, {{prims.data() + 10, 6, 10}, {}}, &job});
    sc_core::sc_start();
    ASSERT_EQ(b.sinks[0]->got.size(), 2u);
    // Ten cycles of work; the last bin leaves after the buffer and binning latencies.
    const unsigned latency = b.cfg.buffer_latency_cycles + b.cfg.binning_latency_cycles;
    EXPECT_EQ(b.sinks[0]->got[0].token.ready, 10u + latency);
    EXPECT_EQ(b.sinks[0]->got[1].token.ready, 16u + latency);
    // The tokens leave as they arrive: the calculator times from `ready` alone.
    EXPECT_EQ(b.sinks[0]->got[1].cycle, 0u);
    EXPECT_EQ(b.unit->stats().busy_cycles, 16u);
}

TEST_F(BinningUnitTest, PacedRunEndsWhenProduced) {
    Bench b("bench", 0);
    hw::ThreadJob job;
    job.map[0] = core::BinMapping::of_node(core::Aabb{{0, 0, 0}, {16, 1, 1}}, 16);
    std::vector<core::PrimRef> prims(4, point(3, 0, 0));
    hw::PrimTok t{0, true, {{prims.data(), 4, 0}, {}}, &job};
    t.produced = 30;  // its producer sent the last primitive at cycle 30
    b.todo.push_back(t);
    sc_core::sc_start();
    ASSERT_EQ(b.sinks[0]->got.size(), 1u);
    EXPECT_EQ(b.sinks[0]->got[0].token.ready, 30u + b.cfg.buffer_latency_cycles + b.cfg.binning_latency_cycles);
    EXPECT_EQ(b.unit->stats().busy_cycles, 4u);
}
