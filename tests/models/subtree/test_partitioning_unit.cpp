#include "sc_fixture.h"
#include "subtree/partitioning_unit.h"

using namespace bvh;

namespace {

// One partitioning unit on its buffer pair; the driver issues `jobs` one after
// the other and records when each is done.
struct Bench : test::UnitBench {
    hw::BufferPair buffers{"buffers", 16};
    std::unique_ptr<hw::PartitioningUnit> pu;
    sc_core::sc_fifo<hw::PuJob> jobs{"jobs", 4};
    sc_core::sc_fifo<hw::PuDone> done{"done", 4};
    std::vector<std::unique_ptr<sc_core::sc_fifo<hw::PrimTok>>> prims;
    sc_core::sc_fifo<hw::IdTok> ids{"ids", 64};
    std::vector<std::unique_ptr<test::FifoSink<hw::PrimTok>>> prim_sinks;
    test::FifoSink<hw::IdTok> id_sink{"id_sink", clk};
    std::vector<hw::ThreadJob> todo;
    std::vector<std::pair<hw::PuDone, uint64_t>> finished;

    Bench(const sc_core::sc_module_name& n, hw::Fidelity f) : test::UnitBench(n) {
        cfg.fidelity = f;
        cfg.partitioning_units = 1;
        cfg.threads = 1;
        cfg.build.bins = 8;
        pu = std::make_unique<hw::PartitioningUnit>("pu", 0, cfg, clk, buffers);
        pu->in_job.bind(jobs);
        pu->out_done.bind(done);
        pu->out_ids.bind(ids);
        id_sink.in.bind(ids);
        for (int a = 0; a < 3; ++a) {
            prims.push_back(std::make_unique<sc_core::sc_fifo<hw::PrimTok>>(64));
            prim_sinks.push_back(
                std::make_unique<test::FifoSink<hw::PrimTok>>(("sink" + std::to_string(a)).c_str(), clk));
            pu->out_prims[a].bind(*prims.back());
            prim_sinks.back()->in.bind(*prims.back());
        }
        // Eight unit boxes along x with centres 0.5 .. 7.5 at addresses 0..7 of buffer 0.
        for (uint32_t i = 0; i < 8; ++i)
            buffers.write(0, i, core::PrimRef{core::Aabb{{float(i), 0, 0}, {float(i + 1), 1, 1}}, 100 + i});
    }
    void drive() override {
        for (hw::ThreadJob& j : todo) {
            jobs.write(hw::PuJob{0, &j});
            const hw::PuDone d = done.read();
            finished.emplace_back(d, clk.now());
        }
    }
    // A partition job on x at boundary `bin` of 8 bins over [0, 8].
    static hw::ThreadJob partition(unsigned bin, uint32_t lo, uint32_t hi) {
        hw::ThreadJob j;
        j.kind = hw::JobKind::partition;
        j.split.valid = true;
        j.split.axis = 0;
        j.split.bin = bin;
        j.split.mapping = core::BinMapping::of_node(core::Aabb{{0, 0, 0}, {8, 1, 1}}, 8).axis[0];
        j.lo[0] = lo;
        j.hi[0] = hi;
        return j;
    }
};

class PartitioningUnitTest : public test::ScTest, public ::testing::WithParamInterface<hw::Fidelity> {};

}  // namespace

TEST_P(PartitioningUnitTest, SplitsBothSidesWithLowerAndUpperRegisters) {
    Bench b("bench", GetParam());
    b.todo.push_back(Bench::partition(3, 0, 8));  // left: centres 0.5, 1.5, 2.5
    sc_core::sc_start();
    ASSERT_EQ(b.finished.size(), 1u);
    EXPECT_EQ(b.finished[0].first.left_count, 3u);
    EXPECT_EQ(b.finished[0].second, 1u + 8u);  // one switch cycle, one primitive per cycle
    // Left in read order from the bottom, right from the top down.
    const uint32_t expect[8] = {100, 101, 102, 107, 106, 105, 104, 103};
    for (uint32_t i = 0; i < 8; ++i) EXPECT_EQ(b.buffers.at(1, i)->id, expect[i]) << "address " << i;
    EXPECT_EQ(b.buffers.reads(0), 8u);
    EXPECT_EQ(b.buffers.writes(1), 8u);
    // Every primitive reached every binning unit, on the right side, then the close.
    for (const auto& sink : b.prim_sinks) {
        uint32_t left = 0, right = 0;
        for (const auto& it : sink->got) left += it.token.run[0].count, right += it.token.run[1].count;
        EXPECT_EQ(left, 3u);
        EXPECT_EQ(right, 5u);
        ASSERT_FALSE(sink->got.empty());
        EXPECT_TRUE(sink->got.back().token.last);
    }
    EXPECT_EQ(b.pu->stats().busy_cycles, 8u);
}

TEST_P(PartitioningUnitTest, AllOnOneSideLeavesTheOtherEmpty) {
    Bench b("bench", GetParam());
    b.todo.push_back(Bench::partition(8, 0, 8));  // every bin < 8: all left
    b.todo.push_back(Bench::partition(1, 2, 8));  // on buffer 0 again: 2.5 .. 7.5 all right
    sc_core::sc_start();
    ASSERT_EQ(b.finished.size(), 2u);
    EXPECT_EQ(b.finished[0].first.left_count, 8u);
    EXPECT_EQ(b.finished[1].first.left_count, 0u);
    EXPECT_EQ(b.finished[1].second, 9u + 1u + 6u);
    // All eight went left in the first job and right in the second.
    uint32_t left = 0, right = 0, closes = 0;
    for (const auto& it : b.prim_sinks[0]->got)
        left += it.token.run[0].count, right += it.token.run[1].count, closes += it.token.last;
    EXPECT_EQ(left, 8u);
    EXPECT_EQ(right, 6u);
    EXPECT_EQ(closes, 2u);
}

TEST_P(PartitioningUnitTest, EmptyRangeOnlyClosesTheJob) {
    Bench b("bench", GetParam());
    b.todo.push_back(Bench::partition(4, 5, 5));
    sc_core::sc_start();
    ASSERT_EQ(b.finished.size(), 1u);
    EXPECT_EQ(b.finished[0].second, 1u);
    ASSERT_EQ(b.prim_sinks[1]->got.size(), 1u);
    EXPECT_TRUE(b.prim_sinks[1]->got[0].token.last);
    EXPECT_EQ(b.buffers.writes(1), 0u);
}

TEST_P(PartitioningUnitTest, LeafWritesIdsInsteadOfPartitioning) {
    Bench b("bench", GetParam());
    hw::ThreadJob leaf;
    leaf.kind = hw::JobKind::leaf;
    leaf.node = 42;
    leaf.lo[0] = 4;
    leaf.hi[0] = 7;
    b.todo.push_back(leaf);
    sc_core::sc_start();
    ASSERT_EQ(b.finished.size(), 1u);
    EXPECT_EQ(b.finished[0].second, 1u + 3u);
    std::vector<uint32_t> ids;
    for (const auto& it : b.id_sink.got) {
        EXPECT_EQ(it.token.node, 42u);
        for (uint32_t k = 0; k < it.token.count; ++k) ids.push_back(it.token.ids[k]);
    }
    EXPECT_EQ(ids, (std::vector<uint32_t>{104, 105, 106}));
    EXPECT_EQ(b.buffers.writes(1), 0u);
    EXPECT_TRUE(b.prim_sinks[0]->got.empty());
}

TEST_P(PartitioningUnitTest, SetupStreamsWithoutWriting) {
    Bench b("bench", GetParam());
    hw::ThreadJob setup;
    setup.kind = hw::JobKind::setup;
    setup.lo[0] = 0;
    setup.hi[0] = 8;
    b.todo.push_back(setup);
    sc_core::sc_start();
    uint32_t n = 0;
    for (const auto& it : b.prim_sinks[2]->got) {
        EXPECT_EQ(it.token.run[1].count, 0u);
        n += it.token.run[0].count;
    }
    EXPECT_EQ(n, 8u);
    EXPECT_EQ(b.buffers.writes(1), 0u);
    EXPECT_EQ(b.finished[0].second, 9u);
}

INSTANTIATE_TEST_SUITE_P(Levels, PartitioningUnitTest,
                         ::testing::Values(hw::Fidelity::detailed, hw::Fidelity::transaction),
                         [](const auto& i) { return std::string(hw::to_string(i.param)); });
