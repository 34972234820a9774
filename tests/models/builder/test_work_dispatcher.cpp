// The work dispatcher alone (paper Fig. 1a, §4.3): runs go to the builder they
// name, in order, and a load is closed once, after every RAM pair's part.
#include "builder/work_dispatcher.h"
#include "sc_fixture.h"

using namespace bvh;

namespace {

constexpr unsigned kPairs = 2, kBuilders = 2;

struct Bench : sc_core::sc_module {
    sim::ClockDomain clk{2.0};
    hw::WorkDispatcher dispatcher{"dispatcher", kPairs, kBuilders};
    std::vector<std::unique_ptr<sc_core::sc_fifo<hw::HandoffRun>>> runs;
    std::vector<std::unique_ptr<sc_core::sc_fifo<hw::LoadRun>>> loads;
    std::vector<std::unique_ptr<test::FifoSink<hw::LoadRun>>> sinks;
    // (pair, run, cycle to send it at)
    std::vector<std::tuple<unsigned, hw::HandoffRun, uint64_t>> todo;

    explicit Bench(const sc_core::sc_module_name& n) : sc_core::sc_module(n) {
        for (unsigned p = 0; p < kPairs; ++p) {
            runs.push_back(std::make_unique<sc_core::sc_fifo<hw::HandoffRun>>(16));
            dispatcher.in_runs[p].bind(*runs.back());
        }
        for (unsigned b = 0; b < kBuilders; ++b) {
            loads.push_back(std::make_unique<sc_core::sc_fifo<hw::LoadRun>>(16));
            sinks.push_back(std::make_unique<test::FifoSink<hw::LoadRun>>(("sink" + std::to_string(b)).c_str(), clk));
            dispatcher.out_load[b].bind(*loads.back());
            sinks.back()->in.bind(*loads.back());
        }
        SC_HAS_PROCESS(Bench);
        SC_THREAD(drive);
    }
    void drive() {
        for (const auto& [pair, run, cycle] : todo) {
            if (cycle > clk.now()) sc_core::wait(clk.cycles(cycle - clk.now()));
            runs[pair]->write(run);
        }
    }
};

hw::HandoffRun part(unsigned builder, std::size_t begin, std::size_t end, uint32_t subtree) {
    return {builder, hw::LoadRun{nullptr, begin, end, false, subtree, 0}};
}
hw::HandoffRun end_of_part(unsigned builder, uint32_t subtree, uint64_t produced) {
    return {builder, hw::LoadRun{nullptr, 0, 0, true, subtree, produced}};
}

using WorkDispatcherTest = test::ScTest;

}  // namespace

TEST_F(WorkDispatcherTest, RunsGoToTheirBuilderInOrder) {
    Bench b("bench");
    b.todo = {
        {0, part(1, 0, 10, 7), 0}, {0, part(0, 10, 20, 8), 0}, {1, part(1, 20, 25, 7), 0}, {0, part(1, 25, 30, 7), 0}};
    sc_core::sc_start();
    ASSERT_EQ(b.sinks[0]->got.size(), 1u);
    EXPECT_EQ(b.sinks[0]->got[0].token.begin, 10u);
    ASSERT_EQ(b.sinks[1]->got.size(), 3u);
    // Pair 0's two runs keep their order; no run is a load's end.
    std::vector<std::size_t> begins;
    for (const auto& item : b.sinks[1]->got) {
        begins.push_back(item.token.begin);
        EXPECT_FALSE(item.token.last);
        EXPECT_EQ(item.token.subtree, 7u);
    }
    EXPECT_LT(std::find(begins.begin(), begins.end(), 0u), std::find(begins.begin(), begins.end(), 25u));
    EXPECT_EQ(b.dispatcher.handoffs(), 0u);
}

TEST_F(WorkDispatcherTest, ALoadEndsOnceEveryPairHasSentItsPart) {
    Bench b("bench");
    // Pair 0 ends its part at once; pair 1 sends a run, then ends at cycle 50.
    b.todo = {{0, part(0, 0, 4, 3), 0},
              {0, end_of_part(0, 3, 11), 0},
              {1, part(0, 4, 6, 3), 10},
              {1, end_of_part(0, 3, 42), 50}};
    sc_core::sc_start();
    const auto& got = b.sinks[0]->got;
    ASSERT_EQ(got.size(), 3u);
    EXPECT_FALSE(got[0].token.last);
    EXPECT_FALSE(got[1].token.last);
    EXPECT_EQ(got[1].token.begin, 4u);
    EXPECT_TRUE(got[2].token.last);
    EXPECT_EQ(got[2].token.subtree, 3u);
    // The end carries the last pair's cycle, and comes no earlier than that pair's end.
    EXPECT_EQ(got[2].token.produced, 42u);
    EXPECT_GE(got[2].cycle, 50u);
    EXPECT_EQ(got[2].token.prims, nullptr);
    EXPECT_EQ(b.dispatcher.handoffs(), 1u);
    EXPECT_TRUE(b.sinks[1]->got.empty());
}

TEST_F(WorkDispatcherTest, TwoBuildersCountTheirPartsApart) {
    Bench b("bench");
    // Both pairs end builder 1's load twice; only pair 0 ends builder 0's.
    b.todo = {{0, end_of_part(0, 1, 0), 0},
              {0, end_of_part(1, 2, 0), 0},
              {1, end_of_part(1, 2, 0), 5},
              {1, end_of_part(1, 4, 0), 6},
              {0, end_of_part(1, 4, 0), 7}};
    sc_core::sc_start();
    EXPECT_TRUE(b.sinks[0]->got.empty());
    ASSERT_EQ(b.sinks[1]->got.size(), 2u);
    EXPECT_TRUE(b.sinks[1]->got[0].token.last);
    EXPECT_EQ(b.sinks[1]->got[0].token.subtree, 2u);
    EXPECT_EQ(b.sinks[1]->got[1].token.subtree, 4u);
    EXPECT_GE(b.sinks[1]->got[1].cycle, 7u);
    EXPECT_EQ(b.dispatcher.handoffs(), 2u);
}
