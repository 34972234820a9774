// The main control alone (paper §3.2-3.2.3), driven through its ports: runs of
// primitives at the loading port; stub partitioning units and SAH calculators
// that answer each job, a fixed number of cycles after its last unit got it,
// with the PuDones and SplitToks the test scripted for its node; sinks for the
// node records and the idle tags. Only what the ports carry (and the public
// stats) is checked: the jobs in order with their content and cycle, the
// records, the end record, and the cycles the control charges, from
// ControlTiming.
#include "sc_fixture.h"
#include "split_results.h"
#include "subtree/main_control.h"

#include <map>

using namespace bvh;
using hw::JobKind;

namespace {

// What the stub datapath answers for one job: each unit's left count (a
// partition) and the two SAH results (the kinds that bin), `latency` cycles
// after the job reached its last unit.
struct Answer {
    std::vector<uint32_t> left_count;
    hw::SplitTok result[2];
    unsigned latency = 5;
};

// A job as it reached the units: a copy of the thread's job, read at arrival.
struct Issued {
    uint16_t thread;
    hw::ThreadJob job;
    uint64_t cycle;  // at the last unit
};

struct Bench : test::UnitBench {
    std::vector<std::unique_ptr<hw::BufferPair>> buffers;
    std::unique_ptr<hw::MainControl> control;
    sc_core::sc_fifo<hw::LoadRun> load{"load", 16};
    std::vector<std::unique_ptr<sc_core::sc_fifo<hw::PuJob>>> jobs;
    std::vector<std::unique_ptr<sc_core::sc_fifo<hw::PuDone>>> dones;
    std::vector<std::unique_ptr<sc_core::sc_fifo<hw::SplitTok>>> splits;
    sc_core::sc_fifo<hw::NodeRec> nodes{"nodes", 64};
    sc_core::sc_fifo<uint32_t> idle{"idle", 8};
    test::FifoSink<hw::NodeRec> node_sink{"node_sink", clk};
    test::FifoSink<uint32_t> idle_sink{"idle_sink", clk};

    std::vector<std::pair<hw::LoadRun, uint64_t>> loads;     // (run, cycle to send it at)
    std::map<std::pair<JobKind, uint32_t>, Answer> answers;  // by (kind, node)
    std::vector<Issued> issued;

    Bench(const sc_core::sc_module_name& n, const hw::SubtreeConfig& c) : test::UnitBench(n) {
        cfg = c;
        for (unsigned p = 0; p < cfg.partitioning_units; ++p)
            buffers.push_back(
                std::make_unique<hw::BufferPair>(("buffers" + std::to_string(p)).c_str(), cfg.buffer_capacity));
        control = std::make_unique<hw::MainControl>("control", cfg, clk, buffers);
        control->in_load.bind(load);
        for (unsigned p = 0; p < cfg.partitioning_units; ++p) {
            jobs.push_back(std::make_unique<sc_core::sc_fifo<hw::PuJob>>(16));
            dones.push_back(std::make_unique<sc_core::sc_fifo<hw::PuDone>>(16));
            control->out_job[p].bind(*jobs.back());
            control->in_done[p].bind(*dones.back());
        }
        for (unsigned s = 0; s < 2 * cfg.threads; ++s) {
            splits.push_back(std::make_unique<sc_core::sc_fifo<hw::SplitTok>>(16));
            control->in_split[s].bind(*splits.back());
        }
        control->out_node.bind(nodes);
        node_sink.in.bind(nodes);
        control->out_idle.bind(idle);
        idle_sink.in.bind(idle);
        SC_HAS_PROCESS(Bench);
        SC_THREAD(take_jobs);
        SC_THREAD(answer_jobs);
    }

    // Every primitive a unit box along x, ID 100 + i.
    static std::shared_ptr<std::vector<core::PrimRef>> prims(uint32_t n) {
        auto v = std::make_shared<std::vector<core::PrimRef>>();
        for (uint32_t i = 0; i < n; ++i) v->push_back(core::PrimRef{test::slab(float(i), float(i + 1)), 100 + i});
        return v;
    }
    void load_subtree(uint32_t n, uint32_t tag, uint64_t at = 0) {
        loads.push_back({hw::LoadRun{prims(n), 0, n, true, tag, 0, 0}, at});
    }
    std::vector<JobKind> kinds() const {
        std::vector<JobKind> k;
        for (const Issued& i : issued) k.push_back(i.job.kind);
        return k;
    }
    std::vector<uint32_t> job_nodes() const {
        std::vector<uint32_t> v;
        for (const Issued& i : issued) v.push_back(i.job.node);
        return v;
    }
    std::vector<uint16_t> job_threads() const {
        std::vector<uint16_t> v;
        for (const Issued& i : issued) v.push_back(i.thread);
        return v;
    }
    hw::ControlTiming timing() const {
        return hw::ControlTiming::of(cfg.control_datapath_bits, cfg.partitioning_units,
                                     hw::ControlTiming::bits_for(cfg.buffer_capacity),
                                     hw::ControlTiming::bits_for(cfg.capacity()), cfg.build.bins);
    }

private:
    struct Pending {
        uint16_t thread;
        JobKind kind;
        uint32_t node;
    };
    test::DueQueue<Pending> m_pending{clk};

    void drive() override {  // the loads
        for (const auto& [run, at] : loads) {
            clk.wait_until(at);
            load.write(run);
        }
    }
    // A job goes to every unit; it has arrived once the last unit has it.
    void take_jobs() {
        for (;;) {
            hw::PuJob j = jobs[0]->read();
            for (std::size_t p = 1; p < jobs.size(); ++p) {
                const hw::PuJob other = jobs[p]->read();
                EXPECT_EQ(other.thread, j.thread) << "unit " << p;
                EXPECT_EQ(other.job->kind, j.job->kind) << "unit " << p;
                EXPECT_EQ(other.job->node, j.job->node) << "unit " << p;
            }
            issued.push_back({j.thread, *j.job, clk.now()});
            const auto a = answers.find({j.job->kind, j.job->node});
            const unsigned latency = a == answers.end() ? Answer{}.latency : a->second.latency;
            m_pending.push(clk.now() + latency, {j.thread, j.job->kind, j.job->node});
        }
    }
    void answer_jobs() {
        for (;;) {
            const Pending p = m_pending.pop_due();
            const auto a = answers.find({p.kind, p.node});
            const bool bins = p.kind != JobKind::leaf;
            if (bins && a == answers.end()) ADD_FAILURE() << "no answer scripted for node " << p.node;
            const Answer ans = a == answers.end() ? Answer{} : a->second;
            for (unsigned u = 0; u < dones.size(); ++u) {
                const uint32_t left = p.kind == JobKind::partition && u < ans.left_count.size() ? ans.left_count[u] : 0;
                dones[u]->write(hw::PuDone{p.thread, uint8_t(u), left, 0, 0});
            }
            if (!bins) continue;
            for (uint8_t side = 0; side < 2; ++side) {
                hw::SplitTok t = ans.result[side];
                t.thread = p.thread;
                t.right = side;
                splits[2 * p.thread + side]->write(t);
            }
        }
    }
};

hw::SubtreeConfig config(unsigned P, unsigned T) {
    hw::SubtreeConfig c;
    c.partitioning_units = P;
    c.threads = T;
    c.buffer_capacity = 8;
    return c;
}

void expect_record(const hw::NodeRec& r, uint32_t id, const core::Aabb& box, uint32_t left, uint32_t right,
                   uint32_t count, uint32_t tag) {
    EXPECT_EQ(r.id, id);
    EXPECT_EQ(r.box, box) << "node " << id;
    EXPECT_EQ(r.left, left) << "node " << id;
    EXPECT_EQ(r.right, right) << "node " << id;
    EXPECT_EQ(r.count, count) << "node " << id;
    EXPECT_EQ(r.subtree, tag) << "node " << id;
}

void expect_ranges(const hw::ThreadJob& j, std::vector<uint32_t> lo, std::vector<uint32_t> hi) {
    for (std::size_t u = 0; u < lo.size(); ++u) {
        EXPECT_EQ(j.lo[u], lo[u]) << "node " << j.node << " unit " << u;
        EXPECT_EQ(j.hi[u], hi[u]) << "node " << j.node << " unit " << u;
    }
}

// Ten primitives, x in [0, 10], on P = 2, T = 2 (max leaf 4, 16 bins):
//   node 0 [0,10]: 6 | 4 at x = 6   -> node 1 [0,6] (thread 0), node 2 [6,10] (a leaf, thread 1)
//   node 1 [0, 6]: 3 | 3 at x = 3   -> nodes 3 and 4, leaves (4 on thread 0's stack: T threads exist)
void script_ten(Bench& b) {
    const unsigned B = b.cfg.build.bins;
    b.load_subtree(10, 7);
    b.answers[{JobKind::setup, 0}] = {{}, {test::split_at(6, 4, test::slab(0, 10), 6, 9, B), {}}};
    b.answers[{JobKind::partition, 0}] = {
        {3, 3}, {test::split_at(3, 3, test::slab(0, 6), 3, 8, B), test::no_split(4, test::slab(6, 10))}};
    b.answers[{JobKind::partition, 1}] = {{2, 1},
                                          {test::no_split(3, test::slab(0, 3)), test::no_split(3, test::slab(3, 6))}};
}

using MainControlTest = test::ScTest;

}  // namespace

TEST_F(MainControlTest, LoadsRoundRobinIntoTheFirstBufferOfEachPair) {
    Bench b("bench", config(2, 2));
    script_ten(b);
    sc_core::sc_start();
    for (uint32_t i = 0; i < 10; ++i) EXPECT_EQ(b.buffers[i % 2]->at(0, i / 2)->id, 100 + i) << i;
    EXPECT_EQ(b.buffers[0]->writes(0), 5u);
    EXPECT_EQ(b.buffers[1]->writes(0), 5u);
    EXPECT_EQ(b.buffers[0]->writes(1) + b.buffers[1]->writes(1), 0u);
    // The port takes four primitives a cycle: ten take three.
    EXPECT_EQ(b.control->stats().load_cycles, 3u);
}

TEST_F(MainControlTest, IssuesEachNodesJobsInOrderWithItsRanges) {
    Bench b("bench", config(2, 2));
    script_ten(b);
    sc_core::sc_start();
    ASSERT_EQ(b.kinds(), (std::vector<JobKind>{JobKind::setup, JobKind::partition, JobKind::partition, JobKind::leaf,
                                               JobKind::leaf, JobKind::leaf}));
    EXPECT_EQ(b.job_nodes(), (std::vector<uint32_t>{0, 0, 1, 2, 3, 4}));
    const unsigned B = b.cfg.build.bins;
    const hw::ThreadJob& setup = b.issued[0].job;
    EXPECT_EQ(setup.side, 0u);
    expect_ranges(setup, {0, 0}, {5, 5});
    test::expect_same_mapping(setup.map[0], core::BinMapping::of_node(test::slab(0, 10), B));
    // The root's partition by the setup's split, binning its children into their boxes.
    const hw::ThreadJob& root = b.issued[1].job;
    EXPECT_EQ(root.split.bin, 9u);
    EXPECT_EQ(root.split.left_count, 6u);
    EXPECT_EQ(root.split.right_box, test::slab(6, 10));
    expect_ranges(root, {0, 0}, {5, 5});
    test::expect_same_mapping(root.map[0], core::BinMapping::of_node(test::slab(0, 6), B));
    test::expect_same_mapping(root.map[1], core::BinMapping::of_node(test::slab(6, 10), B));
    // Children on the other side: the left one the first left_count of each range.
    const hw::ThreadJob& n1 = b.issued[2].job;
    EXPECT_EQ(n1.side, 1u);
    expect_ranges(n1, {0, 0}, {3, 3});
    EXPECT_EQ(n1.split.bin, 8u);
    expect_ranges(b.issued[3].job, {3, 3}, {5, 5});  // node 2
    EXPECT_EQ(b.issued[3].job.side, 1u);
    expect_ranges(b.issued[4].job, {0, 0}, {2, 1});  // node 3
    expect_ranges(b.issued[5].job, {2, 1}, {3, 3});  // node 4
    EXPECT_EQ(b.issued[5].job.side, 0u);
    for (const Issued& i : b.issued) EXPECT_EQ(i.job.subtree, 7u) << "node " << i.job.node;
}

TEST_F(MainControlTest, WritesEveryNodeAndAnEndRecordWithTheCount) {
    Bench b("bench", config(2, 2));
    script_ten(b);
    sc_core::sc_start();
    const auto& got = b.node_sink.got;
    ASSERT_EQ(got.size(), 6u);
    // Inner nodes when their partition is back, leaves when their job is issued.
    expect_record(got[0].token, 0, test::slab(0, 10), 1, 2, 0, 7);
    expect_record(got[1].token, 2, test::slab(6, 10), 0, 0, 4, 7);
    expect_record(got[2].token, 1, test::slab(0, 6), 3, 4, 0, 7);
    expect_record(got[3].token, 3, test::slab(0, 3), 0, 0, 3, 7);
    expect_record(got[4].token, 4, test::slab(3, 6), 0, 0, 3, 7);
    expect_record(got[5].token, hw::NodeRec::kEnd, core::Aabb{}, 0, 0, 10, 7);
    ASSERT_EQ(b.idle_sink.got.size(), 1u);
    EXPECT_EQ(b.idle_sink.got[0].token, 7u);
    EXPECT_EQ(b.idle_sink.got[0].cycle, got[5].cycle);
    EXPECT_TRUE(b.control->finished());
    const auto& s = b.control->stats();
    EXPECT_EQ(s.inner_nodes, 2u);
    EXPECT_EQ(s.leaves, 3u);
    EXPECT_EQ(s.subtrees, 1u);
}

// The right child of the first split becomes thread 1; at T threads the next
// right child goes onto the splitting thread's wide stack and comes back off it.
TEST_F(MainControlTest, SpawnsAThreadThenPushesOntoTheWideStack) {
    Bench b("bench", config(2, 2));
    script_ten(b);
    sc_core::sc_start();
    EXPECT_EQ(b.job_threads(), (std::vector<uint16_t>{0, 0, 0, 1, 0, 0}));
    const auto& s = b.control->stats();
    EXPECT_EQ(s.threads_spawned, 1u);
    EXPECT_EQ(s.stack_pushes, 1u);
    EXPECT_EQ(s.stack_pops, 1u);
    EXPECT_EQ(s.max_stack_depth, 1u);
    EXPECT_EQ(s.jobs[int(JobKind::setup)], 1u);
    EXPECT_EQ(s.jobs[int(JobKind::partition)], 2u);
    EXPECT_EQ(s.jobs[int(JobKind::leaf)], 3u);
}

// Every cycle from ControlTiming: the sequencer books each operation and a job
// leaves once it is free; the stub answers L cycles after a job arrives. (A context
// load, a stack push and a pop each move one stack element, so their costs
// are equal: this checks how many transfers each step books, not which kind.)
TEST_F(MainControlTest, ChargesTheControlTimingOfEveryOperation) {
    Bench b("bench", config(2, 2));
    script_ten(b);
    sc_core::sc_start();
    const hw::ControlTiming t = b.timing();
    ASSERT_GT(t.context_load, 0u);
    ASSERT_EQ(b.issued.size(), 6u);
    const uint64_t L = Answer{}.latency, cl = t.context_load, sr = t.split_result, nw = t.node_write,
                   push = t.stack_push, pop = t.stack_pop;
    const uint64_t setup = 3 + cl;                           // after the load's three cycles
    const uint64_t root = setup + L + sr + cl;               // the setup's result, then a context
    const uint64_t n1 = root + L + 2 * sr + nw + push + cl;  // both results, the node, the right child
    const uint64_t n2 = n1 + cl + nw;                        // thread 1's context and its leaf record
    // Node 1's partition was back at n1 + L < n2, but the sequencer took it only after issuing node 2.
    const uint64_t n3 = n2 + 2 * sr + nw + push + cl + nw;
    const uint64_t n4 = n3 + L + pop + cl + nw;  // node 4 off the stack
    EXPECT_EQ(b.issued[0].cycle, setup);
    EXPECT_EQ(b.issued[1].cycle, root);
    EXPECT_EQ(b.issued[2].cycle, n1);
    EXPECT_EQ(b.issued[3].cycle, n2);
    EXPECT_EQ(b.issued[4].cycle, n3);
    EXPECT_EQ(b.issued[5].cycle, n4);
    ASSERT_EQ(b.node_sink.got.size(), 6u);
    EXPECT_EQ(b.node_sink.got[0].cycle, root + L);  // inner node 0
    EXPECT_EQ(b.node_sink.got[1].cycle, n2);        // leaf 2
    EXPECT_EQ(b.node_sink.got[5].cycle, n4 + L);    // the end record
    const auto& s = b.control->stats();
    EXPECT_EQ(s.control_busy_cycles, 6 * cl + 5 * sr + 5 * nw + 2 * push + pop);
    EXPECT_EQ(s.setup_done_cycle, setup + L);
    EXPECT_EQ(s.finish_cycle, n4 + L);
    EXPECT_EQ(s.busy_cycles, n4 + L);
}

TEST_F(MainControlTest, AFreeControlChargesNothing) {
    hw::SubtreeConfig c = config(2, 2);
    c.control_datapath_bits = 0;
    Bench b("bench", c);
    script_ten(b);
    sc_core::sc_start();
    ASSERT_EQ(b.issued.size(), 6u);
    const uint64_t L = Answer{}.latency;
    EXPECT_EQ(b.issued[0].cycle, 3u);
    EXPECT_EQ(b.issued[1].cycle, 3 + L);
    EXPECT_EQ(b.issued[2].cycle, 3 + 2 * L);
    EXPECT_EQ(b.issued[3].cycle, 3 + 2 * L);
    EXPECT_EQ(b.control->stats().control_busy_cycles, 0u);
    EXPECT_EQ(b.control->stats().control_wait_cycles, 0u);
}

// Strict round-robin (§3.2.3): thread 1 is ready long before thread 0's
// partition is back, but the units turn to thread 0 first.
TEST_F(MainControlTest, RoundRobinWaitsForTheThreadWhoseTurnItIs) {
    hw::SubtreeConfig c = config(1, 2);
    c.buffer_capacity = 16;
    Bench b("bench", c);
    const unsigned B = b.cfg.build.bins;
    b.load_subtree(16, 1);
    // node 0 [0,16]: 8 | 8 -> node 1 (thread 0), node 2 (thread 1); each 4 | 4 into leaves.
    b.answers[{JobKind::setup, 0}] = {{}, {test::split_at(8, 8, test::slab(0, 16), 8, 8, B), {}}};
    b.answers[{JobKind::partition, 0}] = {
        {8}, {test::split_at(4, 4, test::slab(0, 8), 4, 8, B), test::split_at(4, 4, test::slab(8, 16), 12, 8, B)}};
    Answer slow{{4}, {test::no_split(4, test::slab(0, 4)), test::no_split(4, test::slab(4, 8))}, 200};
    b.answers[{JobKind::partition, 1}] = slow;
    b.answers[{JobKind::partition, 2}] = {
        {4}, {test::no_split(4, test::slab(8, 12)), test::no_split(4, test::slab(12, 16))}};
    sc_core::sc_start();
    ASSERT_EQ(b.issued.size(), 8u);
    EXPECT_EQ(b.job_threads(), (std::vector<uint16_t>{0, 0, 0, 1, 0, 1, 0, 1}));
    // Thread 1's partition (node 2) ends first, so its children are nodes 3 and 4.
    EXPECT_EQ(b.job_nodes(), (std::vector<uint32_t>{0, 0, 1, 2, 5, 3, 6, 4}));
    // The next job after both partitions is thread 0's, once its slow one is back.
    EXPECT_GE(b.issued[4].cycle, b.issued[2].cycle + 200);
    EXPECT_GT(b.issued[5].cycle, b.issued[4].cycle);
}

TEST_F(MainControlTest, ASmallRootIsALeafAtOnce) {
    Bench b("bench", config(2, 2));
    b.load_subtree(4, 3);
    sc_core::sc_start();
    ASSERT_EQ(b.kinds(), std::vector<JobKind>{JobKind::leaf});
    expect_ranges(b.issued[0].job, {0, 0}, {2, 2});
    const hw::ControlTiming t = b.timing();
    EXPECT_EQ(b.issued[0].cycle, 1 + t.context_load + t.node_write);  // four primitives load in one cycle
    ASSERT_EQ(b.node_sink.got.size(), 2u);
    expect_record(b.node_sink.got[0].token, 0, test::slab(0, 4), 0, 0, 4, 3);
    expect_record(b.node_sink.got[1].token, hw::NodeRec::kEnd, core::Aabb{}, 0, 0, 4, 3);
    EXPECT_EQ(b.control->stats().oversize_leaves, 0u);
}

// Centres in one bin: the node is binned again into its centre bounds, and the
// split found there is marked as the fallback's.
TEST_F(MainControlTest, NoBoundaryRebinsIntoTheCentreBounds) {
    Bench b("bench", config(1, 1));
    const unsigned B = b.cfg.build.bins;
    b.load_subtree(6, 0);
    const core::Aabb centres{{1.0f, 0.5f, 0.5f}, {2.0f, 0.5f, 0.5f}};
    b.answers[{JobKind::setup, 0}] = {{}, {test::no_split(6, test::slab(0, 6), true, centres), {}}};
    b.answers[{JobKind::rebin, 0}] = {{}, {test::split_at(3, 3, test::slab(0, 6), 3, 8, B), {}}};
    b.answers[{JobKind::partition, 0}] = {{3},
                                          {test::no_split(3, test::slab(0, 3)), test::no_split(3, test::slab(3, 6))}};
    sc_core::sc_start();
    ASSERT_EQ(b.kinds(),
              (std::vector<JobKind>{JobKind::setup, JobKind::rebin, JobKind::partition, JobKind::leaf, JobKind::leaf}));
    test::expect_same_mapping(b.issued[1].job.map[0], core::BinMapping::of_centres(centres, B));
    EXPECT_TRUE(b.issued[2].job.split.centre_fallback);
    EXPECT_EQ(b.control->stats().centre_fallbacks, 1u);
}

// Identical centres and more than max_leaf of them: an oversize leaf.
TEST_F(MainControlTest, NoSplitAndNoFallbackIsAnOversizeLeaf) {
    Bench b("bench", config(2, 1));
    b.load_subtree(6, 0);
    b.answers[{JobKind::setup, 0}] = {{}, {test::no_split(6, test::slab(0, 6)), {}}};
    sc_core::sc_start();
    ASSERT_EQ(b.kinds(), (std::vector<JobKind>{JobKind::setup, JobKind::leaf}));
    ASSERT_EQ(b.node_sink.got.size(), 2u);
    expect_record(b.node_sink.got[0].token, 0, test::slab(0, 6), 0, 0, 6, 0);
    EXPECT_EQ(b.control->stats().oversize_leaves, 1u);
    EXPECT_EQ(b.control->stats().leaves, 1u);
}

// One subtree after the other; a load of several runs continues the round-robin.
TEST_F(MainControlTest, BuildsEachLoadedSubtreeUnderItsTag) {
    Bench b("bench", config(2, 1));
    const auto p = Bench::prims(4);
    b.loads = {{hw::LoadRun{p, 0, 1, false, 5, 0, 0}, 0}, {hw::LoadRun{p, 1, 4, true, 5, 0, 0}, 0}};
    b.load_subtree(3, 9, 50);
    sc_core::sc_start();
    // The first load's second run goes on at pair 1; the second load starts again at pair 0.
    EXPECT_EQ(b.buffers[0]->writes(0), 2u + 2u);
    EXPECT_EQ(b.buffers[1]->writes(0), 2u + 1u);
    ASSERT_EQ(b.node_sink.got.size(), 4u);
    expect_record(b.node_sink.got[1].token, hw::NodeRec::kEnd, core::Aabb{}, 0, 0, 4, 5);
    expect_record(b.node_sink.got[2].token, 0, test::slab(0, 3), 0, 0, 3, 9);  // ids restart at 0
    expect_record(b.node_sink.got[3].token, hw::NodeRec::kEnd, core::Aabb{}, 0, 0, 3, 9);
    ASSERT_EQ(b.idle_sink.got.size(), 2u);
    EXPECT_EQ(b.idle_sink.got[0].token, 5u);
    EXPECT_EQ(b.idle_sink.got[1].token, 9u);
    EXPECT_GE(b.issued[1].cycle, 50u);
    EXPECT_EQ(b.control->stats().subtrees, 2u);
}

// A sender that paces its run (the upper builder) holds the load until its last primitive.
TEST_F(MainControlTest, APacedRunLoadsUntilItsLastPrimitive) {
    Bench b("bench", config(2, 1));
    b.loads = {{hw::LoadRun{Bench::prims(3), 0, 3, true, 0, 40, 0}, 0}};
    sc_core::sc_start();
    const hw::ControlTiming t = b.timing();
    ASSERT_EQ(b.issued.size(), 1u);
    EXPECT_EQ(b.issued[0].cycle, 40 + t.context_load + t.node_write);
    EXPECT_EQ(b.control->stats().load_cycles, 40u);
}

TEST_F(MainControlTest, AFullWideStackStopsTheBuildByName) {
    hw::SubtreeConfig c = config(2, 1);
    c.stack_depth = 1;
    Bench b("bench", c);
    script_ten(b);  // one thread: nodes 2 and 4 both go onto its stack
    test::expect_sc_reports("bvh/main_control");
    const std::string m = test::sc_start_error();
    EXPECT_NE(m.find("bench.control: thread 0's wide stack is full: node 4 does not fit its depth of 1 elements "
                     "(subtree.stack_depth)"),
              std::string::npos)
        << m;
}

TEST_F(MainControlTest, MorePrimitivesThanTheBuffersHoldAreRefusedByName) {
    Bench b("bench", config(2, 1));
    b.load_subtree(17, 0);
    test::expect_sc_reports("bvh/main_control");
    const std::string m = test::sc_start_error();
    EXPECT_NE(m.find("bench.control: 17 primitives exceed the capacity of 16"), std::string::npos) << m;
    EXPECT_TRUE(b.issued.empty());
}
