#include "sc_fixture.h"
#include "test_util.h"
#include "units/sah_calculator.h"

using namespace bvh;

namespace {

// A left calculator of thread 0 fed by the binning units of P = 2 partitioning units.
struct Bench : test::UnitBench {
    std::unique_ptr<hw::SahCalculator> calc;
    sc_core::sc_fifo<hw::SplitTok> out{"out", 4};
    test::FifoSink<hw::SplitTok> sink{"sink", clk};
    std::vector<std::pair<unsigned, hw::BinnedTok>> todo;  // (input, token)

    explicit Bench(const sc_core::sc_module_name& n) : test::UnitBench(n) {
        cfg.partitioning_units = 2;
        cfg.threads = 1;
        calc = std::make_unique<hw::SahCalculator>("calc", 0, false, cfg, clk);
        calc->out_split.bind(out);
        sink.in.bind(out);
    }
    void drive() override {
        for (const auto& [i, t] : todo) calc->in_binned[i]->write(t);
    }
};

using SahCalculatorTest = test::ScTest;

}  // namespace

TEST_F(SahCalculatorTest, MatchesTheReferenceSplitOnRandomInputs) {
    for (uint64_t seed = 1; seed <= 5; ++seed) {
        sim::fresh_simcontext();
        Bench b("bench");
        const auto prims = test::random_soup(300, seed);
        const core::Aabb box = core::bounds_of(prims.data(), prims.size());
        hw::ThreadJob job;
        job.map[0] = core::BinMapping::of_node(box, 16);
        // The two partitioning units' shares: even and odd primitives, each axis its own bins.
        static std::vector<core::PrimRef> share[2];
        static std::vector<uint8_t> bins[2][3];
        for (int p = 0; p < 2; ++p) {
            share[p].clear();
            for (std::size_t i = p; i < prims.size(); i += 2) share[p].push_back(prims[i]);
            for (int a = 0; a < 3; ++a) {
                bins[p][a].clear();
                for (const auto& q : share[p]) bins[p][a].push_back(uint8_t(job.map[0].bin(q, a)));
                hw::BinnedTok t{uint8_t(a),      uint8_t(p),        false, uint32_t(share[p].size()),
                                share[p].data(), bins[p][a].data(), &job,  200};
                b.todo.push_back({unsigned(3 * p + a), t});
                t.last = true;
                t.count = 0;
                b.todo.push_back({unsigned(3 * p + a), t});
            }
        }
        sc_core::sc_start();
        ASSERT_EQ(b.sink.got.size(), 1u);
        const hw::SplitTok& s = b.sink.got[0].token;
        const core::SplitResult ref =
            core::best_split(core::bin_prims(prims.data(), prims.size(), job.map[0]), job.map[0], b.cfg.build);
        ASSERT_TRUE(s.split.valid);
        EXPECT_EQ(s.split.axis, ref.axis);
        EXPECT_EQ(s.split.bin, ref.bin);
        EXPECT_EQ(s.split.cost, ref.cost);
        EXPECT_EQ(s.split.left_box, ref.left_box);
        EXPECT_EQ(s.split.left_count, ref.left_count);
        EXPECT_EQ(s.split.right_box, ref.right_box);
        EXPECT_EQ(s.count, 300u);
        EXPECT_EQ(s.box, box);
        // Accumulated one cycle after the last bin was ready, then B dump cycles and the evaluators.
        EXPECT_EQ(b.sink.got[0].cycle, 201u + 16u + b.cfg.sah_eval_latency_cycles);
    }
}

TEST_F(SahCalculatorTest, LeafSizedChildIsNotEvaluated) {
    Bench b("bench");
    const auto prims = test::random_soup(3, 9);
    hw::ThreadJob job;
    job.map[0] = core::BinMapping::of_node(core::bounds_of(prims.data(), 3), 16);
    static uint8_t zeros[3] = {0, 0, 0};
    for (unsigned i = 0; i < 6; ++i) {
        hw::BinnedTok t{uint8_t(i % 3), uint8_t(i / 3), false, i < 3 ? 3u : 0u, prims.data(), zeros, &job, 50};
        if (t.count) b.todo.push_back({i, t});
        t.last = true;
        t.count = 0;
        b.todo.push_back({i, t});
    }
    sc_core::sc_start();
    ASSERT_EQ(b.sink.got.size(), 1u);
    EXPECT_FALSE(b.sink.got[0].token.split.valid);
    EXPECT_EQ(b.sink.got[0].token.count, 3u);
    EXPECT_EQ(b.sink.got[0].cycle, 51u);
    EXPECT_EQ(b.calc->stats().evaluations, 0u);
}

TEST_F(SahCalculatorTest, WaitsForEveryBinningUnitToClose) {
    Bench b("bench");
    hw::ThreadJob job;
    for (unsigned i = 0; i < 5; ++i)
        b.todo.push_back({i, hw::BinnedTok{uint8_t(i % 3), 0, true, 0, nullptr, nullptr, &job, 0}});
    sc_core::sc_start();
    EXPECT_TRUE(b.sink.got.empty());  // the sixth close never came
}
