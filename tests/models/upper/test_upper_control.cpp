// The upper builder's control alone (paper §3.2.4), driven through its ports:
// stub RAM pairs that answer each job a fixed number of cycles after it
// reached the last of them, with the PuDones and SAH results the test scripted
// for its node; stub subtree builders that report idle a set time after a
// hand-off to them ended (100 cycles unless a test says otherwise); a sink for the upper nodes. Checked: the jobs and
// hand-offs in order with their content and cycle, the node records and the
// end record, the stalls and the cycles by what limited them.
#include "sc_fixture.h"
#include "split_results.h"
#include "upper/upper_control.h"

#include <algorithm>
#include <map>

using namespace bvh;
using hw::JobKind;

namespace {

constexpr unsigned kLatency = 5;  // cycles from a job's arrival to its answer

// The pairs' answer to one job of a node: each pair's left count (a
// partition), the SAH pair's two results (the kinds that bin), the DRAM
// stalls each pair reports, and how many cycles after kLatency each answers.
struct Answer {
    std::vector<uint32_t> left_count;
    hw::SplitTok result[2];
    std::vector<uint32_t> read_stall, write_stall, late;
};

struct Issued {
    bool handoff;
    unsigned builder;
    hw::ThreadJob job;
    uint64_t cycle;  // at the last pair
};

struct Bench : sc_core::sc_module {
    hw::HwConfig cfg;
    sim::ClockDomain clk{2.0};
    std::unique_ptr<hw::UpperControl> control;
    std::vector<std::unique_ptr<sc_core::sc_fifo<hw::UpperJob>>> jobs;
    std::vector<std::unique_ptr<sc_core::sc_fifo<hw::PuDone>>> dones;
    std::vector<std::unique_ptr<sc_core::sc_fifo<hw::SplitTok>>> splits;
    std::vector<std::unique_ptr<sc_core::sc_fifo<uint32_t>>> idles;
    sc_core::sc_fifo<hw::NodeRec> nodes{"nodes", 64};
    test::FifoSink<hw::NodeRec> node_sink{"node_sink", clk};

    std::map<std::pair<JobKind, uint32_t>, Answer> answers;  // by (kind, node); hand-offs need none
    std::vector<uint64_t> subtree_cycles;                    // how long each subtree builder takes a subtree
    std::vector<Issued> issued;

    Bench(const sc_core::sc_module_name& n, const hw::HwConfig& c) : sc_core::sc_module(n), cfg(c) {
        control = std::make_unique<hw::UpperControl>("control", cfg, clk);
        for (unsigned r = 0; r < cfg.ram_pairs; ++r) {
            jobs.push_back(std::make_unique<sc_core::sc_fifo<hw::UpperJob>>(4));
            dones.push_back(std::make_unique<sc_core::sc_fifo<hw::PuDone>>(4));
            control->out_job[r].bind(*jobs.back());
            control->in_done[r].bind(*dones.back());
        }
        for (int s = 0; s < 2; ++s) {
            splits.push_back(std::make_unique<sc_core::sc_fifo<hw::SplitTok>>(4));
            control->in_split[s].bind(*splits.back());
        }
        for (unsigned k = 0; k < cfg.subtree_builders; ++k) {
            idles.push_back(std::make_unique<sc_core::sc_fifo<uint32_t>>(4));
            control->in_idle[k].bind(*idles.back());
        }
        subtree_cycles.assign(cfg.subtree_builders, 100);
        control->out_node.bind(nodes);
        node_sink.in.bind(nodes);
        SC_HAS_PROCESS(Bench);
        SC_THREAD(pairs);
        SC_THREAD(subtree_builders);
    }

    std::vector<uint32_t> job_nodes() const {
        std::vector<uint32_t> v;
        for (const Issued& i : issued) v.push_back(i.job.node);
        return v;
    }

private:
    test::DueQueue<unsigned> m_building{clk};  // subtree builders, due when their subtree ends

    // One job at a time (the control waits for each): take it from every pair,
    // answer after kLatency.
    void pairs() {
        for (;;) {
            const hw::UpperJob j = jobs[0]->read();
            for (std::size_t r = 1; r < jobs.size(); ++r) {
                const hw::UpperJob other = jobs[r]->read();
                EXPECT_EQ(other.handoff, j.handoff) << "pair " << r;
                EXPECT_EQ(other.job->node, j.job->node) << "pair " << r;
            }
            issued.push_back({j.handoff, j.builder, *j.job, clk.now()});
            const bool bins = !j.handoff && j.job->kind != JobKind::leaf;
            const auto a = answers.find({j.job->kind, j.job->node});
            if (bins && a == answers.end()) ADD_FAILURE() << "no answer scripted for node " << j.job->node;
            const Answer ans = a == answers.end() ? Answer{} : a->second;
            clk.wait_cycles(kLatency);
            // The pairs answer in the order they are due, each at its cycle.
            std::vector<unsigned> order(dones.size());
            for (unsigned r = 0; r < order.size(); ++r) order[r] = r;
            auto at = [](const std::vector<uint32_t>& v, unsigned r) { return r < v.size() ? v[r] : 0u; };
            std::stable_sort(order.begin(), order.end(),
                             [&](unsigned a, unsigned c) { return at(ans.late, a) < at(ans.late, c); });
            uint32_t waited = 0;
            for (unsigned r : order) {
                clk.wait_cycles(at(ans.late, r) - waited);
                waited = at(ans.late, r);
                const uint32_t left = j.job->kind == JobKind::partition && !j.handoff ? at(ans.left_count, r) : 0;
                dones[r]->write(hw::PuDone{0, uint8_t(r), left, at(ans.read_stall, r), at(ans.write_stall, r)});
            }
            if (bins)
                for (int s = 0; s < 2; ++s) splits[s]->write(ans.result[s]);
            if (!j.handoff) continue;
            m_building.push(clk.now() + subtree_cycles[j.builder], j.builder);
        }
    }
    // A subtree builder is busy from the end of a hand-off to it until its
    // subtree is built, then reports idle (the tag is not what this test checks).
    void subtree_builders() {
        for (;;) {
            const unsigned k = m_building.pop_due();
            idles[k]->write(k);
        }
    }
};

hw::HwConfig config(unsigned builders) {
    hw::HwConfig c;
    c.ram_pairs = 2;
    c.subtree_builders = builders;
    c.handoff_threshold = 4;
    return c;
}

// Twelve primitives, six per pair, x in [0, 12], hand-off at 4 primitives:
//   node 0 [0,12]: 8 | 4 at x = 8  -> node 1 [0,8] next, node 2 [8,12] (small) onto the stack
//   node 1 [0, 8]: 4 | 4 at x = 4  -> nodes 3 and 4, both small: 3 handed off, 4 onto the stack
void script_twelve(Bench& b) {
    const unsigned B = b.cfg.subtree.build.bins;
    b.control->start({6, 6}, test::slab(0, 12));
    b.answers[{JobKind::setup, 0}] = {{}, {test::split_at(8, 4, test::slab(0, 12), 8, 10, B), {}}, {}, {}, {}};
    b.answers[{JobKind::partition, 0}] = {
        {4, 4}, {test::split_at(4, 4, test::slab(0, 8), 4, 8, B), test::no_split(4, test::slab(8, 12))}, {}, {}, {}};
    b.answers[{JobKind::partition, 1}] = {
        {2, 2}, {test::no_split(4, test::slab(0, 4)), test::no_split(4, test::slab(4, 8))}, {}, {}, {}};
}

void expect_ranges(const hw::ThreadJob& j, std::vector<uint32_t> lo, std::vector<uint32_t> hi) {
    for (std::size_t u = 0; u < lo.size(); ++u) {
        EXPECT_EQ(j.lo[u], lo[u]) << "node " << j.node << " pair " << u;
        EXPECT_EQ(j.hi[u], hi[u]) << "node " << j.node << " pair " << u;
    }
}

using UpperControlTest = test::ScTest;

}  // namespace

TEST_F(UpperControlTest, SplitsDownToTheThresholdThenHandsOffFromTheStack) {
    Bench b("bench", config(2));
    script_twelve(b);
    sc_core::sc_start();
    ASSERT_EQ(b.issued.size(), 6u);
    EXPECT_EQ(b.job_nodes(), (std::vector<uint32_t>{0, 0, 1, 3, 4, 2}));
    EXPECT_EQ(b.issued[0].job.kind, JobKind::setup);
    EXPECT_EQ(b.issued[1].job.kind, JobKind::partition);
    EXPECT_EQ(b.issued[2].job.kind, JobKind::partition);
    for (int i = 0; i < 3; ++i) EXPECT_FALSE(b.issued[i].handoff) << i;
    for (int i = 3; i < 6; ++i) EXPECT_TRUE(b.issued[i].handoff) << i;
    const unsigned B = b.cfg.subtree.build.bins;
    expect_ranges(b.issued[0].job, {0, 0}, {6, 6});
    test::expect_same_mapping(b.issued[0].job.map[0], core::BinMapping::of_node(test::slab(0, 12), B));
    EXPECT_EQ(b.issued[1].job.split.bin, 10u);
    test::expect_same_mapping(b.issued[1].job.map[1], core::BinMapping::of_node(test::slab(8, 12), B));
    expect_ranges(b.issued[2].job, {0, 0}, {4, 4});  // node 1, the other side
    EXPECT_EQ(b.issued[2].job.side, 1u);
    expect_ranges(b.issued[3].job, {0, 0}, {2, 2});  // node 3
    EXPECT_EQ(b.issued[3].job.side, 0u);
    expect_ranges(b.issued[4].job, {2, 2}, {4, 4});  // node 4
    expect_ranges(b.issued[5].job, {4, 4}, {6, 6});  // node 2
    EXPECT_EQ(b.issued[5].job.side, 1u);
    const auto& s = b.control->stats();
    EXPECT_EQ(s.jobs[int(JobKind::setup)], 1u);
    EXPECT_EQ(s.jobs[int(JobKind::partition)], 2u);
    EXPECT_EQ(s.jobs[int(JobKind::leaf)], 0u);  // hand-offs are counted apart
    EXPECT_EQ(s.handoffs, 3u);
    EXPECT_EQ(s.inner_nodes, 2u);
    EXPECT_EQ(s.max_stack_depth, 2u);
}

TEST_F(UpperControlTest, WritesTheUpperNodesAndAnEndRecordCountingTheHandOffs) {
    Bench b("bench", config(2));
    script_twelve(b);
    sc_core::sc_start();
    const auto& got = b.node_sink.got;
    ASSERT_EQ(got.size(), 3u);
    const hw::NodeRec& n0 = got[0].token;
    EXPECT_EQ(n0.id, 0u);
    EXPECT_EQ(n0.box, test::slab(0, 12));
    EXPECT_EQ(n0.left, 1u);
    EXPECT_EQ(n0.right, 2u);
    EXPECT_EQ(n0.count, 0u);
    EXPECT_EQ(got[1].token.id, 1u);
    EXPECT_EQ(got[1].token.left, 3u);
    EXPECT_EQ(got[1].token.right, 4u);
    // The end: every primitive, and how many subtrees the writer must see end.
    const hw::NodeRec& end = got[2].token;
    EXPECT_EQ(end.id, hw::NodeRec::kEnd);
    EXPECT_EQ(end.left, 3u);
    EXPECT_EQ(end.count, 12u);
    EXPECT_TRUE(b.control->finished());
}

// A hand-off goes to an idle subtree builder; with none idle the control
// stalls until one is, and the build ends when every one is idle again.
TEST_F(UpperControlTest, StallsForAnIdleSubtreeBuilderAndCountsTheCyclesByCause) {
    Bench b("bench", config(2));
    script_twelve(b);
    b.subtree_cycles = {100, 50};
    sc_core::sc_start();
    ASSERT_EQ(b.issued.size(), 6u);
    const uint64_t L = kLatency;
    // setup 0, partitions L and 2L, hand-offs of nodes 3 and 4 to builders 0 and 1.
    for (int i = 0; i < 5; ++i) EXPECT_EQ(b.issued[i].cycle, i * L) << i;
    EXPECT_EQ(b.issued[3].builder, 0u);
    EXPECT_EQ(b.issued[4].builder, 1u);
    // Node 2 waits for builder 1 (idle 50 cycles after its hand-off ended at 5L).
    EXPECT_EQ(b.issued[5].builder, 1u);
    EXPECT_EQ(b.issued[5].cycle, 5 * L + 50);
    // Done when builder 1 is idle again after node 2 (builder 0 was at 4L + 100).
    const uint64_t finish = 6 * L + 50 + 50;
    const auto& s = b.control->stats();
    EXPECT_EQ(s.idle_wait_cycles, 50u);
    EXPECT_EQ(s.sah_wait_cycles, 0u);
    EXPECT_EQ(s.start_cycle, 0u);
    EXPECT_EQ(s.first_handoff_cycle, 3 * L);
    EXPECT_EQ(s.last_handoff_cycle, 6 * L + 50);
    EXPECT_EQ(s.finish_cycle, finish);
    EXPECT_EQ(b.node_sink.got.back().cycle, finish);
    // Every cycle of the build once: six jobs of L, the stall and the tail.
    EXPECT_EQ(s.limited_by_upper, 6 * L);
    EXPECT_EQ(s.limited_by_subtrees, 50u + 50u);
    for (uint64_t c : s.limited_by_channel) EXPECT_EQ(c, 0u);
}

TEST_F(UpperControlTest, OneSubtreeBuilderTakesEveryHandOffInTurn) {
    Bench b("bench", config(1));
    script_twelve(b);
    sc_core::sc_start();
    ASSERT_EQ(b.issued.size(), 6u);
    for (int i = 3; i < 6; ++i) EXPECT_EQ(b.issued[i].builder, 0u) << i;
    // Each hand-off after the first waits for the subtree before it: 100 cycles after its end.
    EXPECT_EQ(b.issued[4].cycle, b.issued[3].cycle + kLatency + 100);
    EXPECT_EQ(b.issued[5].cycle, b.issued[4].cycle + kLatency + 100);
    EXPECT_EQ(b.control->stats().idle_wait_cycles, 2 * 100u);
}

// The twelve-primitive build with the root's partition answered by pair r
// `late[r]` cycles after kLatency, reporting `read[r]` and `write[r]` cycles
// of DRAM stalls: the cycles by what limited them.
struct StallCase {
    std::vector<uint32_t> late, read, write;
};
hw::UpperControl::Stats stalls_charged(const StallCase& c) {
    Bench b("bench", config(2));
    script_twelve(b);
    Answer& a = b.answers[{JobKind::partition, 0}];
    a.late = c.late, a.read_stall = c.read, a.write_stall = c.write;
    sc_core::sc_start();
    return b.control->stats();
}

// The pair that finishes a job last sets its length: its read stall is
// charged to the channel it reads (side 0: RAM A), its write stall to the
// other, whatever its index; of pairs done in the same cycle, the first.
TEST_F(UpperControlTest, DramStallsAreChargedToTheCriticalPairsChannels) {
    using V = std::vector<uint64_t>;
    const auto pair1_late = stalls_charged({{0, 2}, {1, 3}, {0, 1}});
    EXPECT_EQ(pair1_late.limited_by_channel, (V{0, 0, 3, 1}));  // pair 1's RAM A and B
    EXPECT_EQ(pair1_late.limited_by_upper, 6 * kLatency + 2 - 4);
}
TEST_F(UpperControlTest, TheLastPairToAnswerIsTheCriticalOneWhateverItsIndex) {
    using V = std::vector<uint64_t>;
    const auto pair0_late = stalls_charged({{2, 0}, {3, 5}, {1, 2}});  // read first, finished last
    EXPECT_EQ(pair0_late.limited_by_channel, (V{3, 1, 0, 0}));
    EXPECT_EQ(pair0_late.limited_by_upper, 6 * kLatency + 2 - 4);
}
TEST_F(UpperControlTest, OfPairsDoneInTheSameCycleTheFirstIsCritical) {
    using V = std::vector<uint64_t>;
    const auto same_cycle = stalls_charged({{}, {1, 3}, {0, 1}});
    EXPECT_EQ(same_cycle.limited_by_channel, (V{1, 0, 0, 0}));
    EXPECT_EQ(same_cycle.limited_by_upper, 6 * kLatency - 1);
}

TEST_F(UpperControlTest, ARootWithinTheThresholdIsHandedOffAtOnce) {
    Bench b("bench", config(2));
    b.control->start({2, 2}, test::slab(0, 4));
    sc_core::sc_start();
    ASSERT_EQ(b.issued.size(), 1u);
    EXPECT_TRUE(b.issued[0].handoff);
    expect_ranges(b.issued[0].job, {0, 0}, {2, 2});
    ASSERT_EQ(b.node_sink.got.size(), 1u);
    EXPECT_EQ(b.node_sink.got[0].token.id, hw::NodeRec::kEnd);
    EXPECT_EQ(b.node_sink.got[0].token.left, 1u);
    EXPECT_EQ(b.node_sink.got[0].token.count, 4u);
    EXPECT_EQ(b.control->stats().finish_cycle, kLatency + 100);
}

// No split and no fallback above the threshold: the upper builder writes the
// oversize leaf itself (its IDs through a leaf job), no subtree builder is used.
TEST_F(UpperControlTest, NoSplitAboveTheThresholdIsAnOversizeLeaf) {
    Bench b("bench", config(2));
    b.control->start({4, 4}, test::slab(0, 8));
    b.answers[{JobKind::setup, 0}] = {{}, {test::no_split(8, test::slab(0, 8)), {}}, {}, {}, {}};
    sc_core::sc_start();
    ASSERT_EQ(b.issued.size(), 2u);
    EXPECT_EQ(b.issued[1].job.kind, JobKind::leaf);
    EXPECT_FALSE(b.issued[1].handoff);
    ASSERT_EQ(b.node_sink.got.size(), 2u);
    const hw::NodeRec& leaf = b.node_sink.got[0].token;
    EXPECT_EQ(leaf.id, 0u);
    EXPECT_EQ(leaf.count, 8u);
    EXPECT_EQ(leaf.box, test::slab(0, 8));
    EXPECT_EQ(b.node_sink.got[1].token.left, 0u);  // no subtree to wait for
    EXPECT_EQ(b.control->stats().oversize_leaves, 1u);
    EXPECT_EQ(b.control->stats().handoffs, 0u);
}

TEST_F(UpperControlTest, NoBoundaryRebinsIntoTheCentreBounds) {
    Bench b("bench", config(2));
    const unsigned B = b.cfg.subtree.build.bins;
    b.control->start({4, 4}, test::slab(0, 8));
    const core::Aabb centres{{2.0f, 0.5f, 0.5f}, {3.0f, 0.5f, 0.5f}};
    b.answers[{JobKind::setup, 0}] = {{}, {test::no_split(8, test::slab(0, 8), true, centres), {}}, {}, {}, {}};
    b.answers[{JobKind::rebin, 0}] = {{}, {test::split_at(4, 4, test::slab(0, 8), 4, 8, B), {}}, {}, {}, {}};
    b.answers[{JobKind::partition, 0}] = {
        {2, 2}, {test::no_split(4, test::slab(0, 4)), test::no_split(4, test::slab(4, 8))}, {}, {}, {}};
    sc_core::sc_start();
    ASSERT_EQ(b.issued.size(), 5u);
    EXPECT_EQ(b.issued[1].job.kind, JobKind::rebin);
    test::expect_same_mapping(b.issued[1].job.map[0], core::BinMapping::of_centres(centres, B));
    EXPECT_TRUE(b.issued[2].job.split.centre_fallback);
    EXPECT_EQ(b.control->stats().centre_fallbacks, 1u);
    EXPECT_EQ(b.control->stats().handoffs, 2u);
}

TEST_F(UpperControlTest, AFullStackStopsTheBuildByName) {
    hw::HwConfig c = config(2);
    c.stack_depth = 1;
    Bench b("bench", c);
    script_twelve(b);  // nodes 2 and 4 both go onto the stack
    test::expect_sc_reports("bvh/upper_control");
    const std::string m = test::sc_start_error();
    EXPECT_NE(m.find("bench.control: the stack is full: node 4 does not fit its depth of 1 nodes (upper.stack_depth)"),
              std::string::npos)
        << m;
    EXPECT_FALSE(b.control->finished());
}
