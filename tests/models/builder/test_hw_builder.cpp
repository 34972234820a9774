// The whole builder (upper builder over RAM pairs, DRAM channels, S subtree
// builders, tree writer) against the reference builder, the tree read back
// from DRAM; and its traffic and timing held to inequalities.
#include "core/bvh_validate.h"
#include "core/canonical_tree.h"
#include "core/reference_builder.h"
#include "harness/hw_run.h"
#include "memory/transaction_record.h"
#include "memory/tree_layout.h"
#include "results/cost_counts.h"
#include "sc_report_hook.h"
#include "scenes/builtin_scenes.h"
#include "scenes/gltf_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

using namespace bvh;

namespace {

std::string shared(const std::string& file) { return std::string(BVHSIM_SHARED_SCENES) + "/" + file; }

std::vector<core::PrimRef> prims_of(const std::string& scene) {
    const bool file = scene.size() > 4 && scene.substr(scene.size() - 4) == ".glb";
    const scenes::Scene s = file ? scenes::load_gltf(shared(scene)) : scenes::load_scene(scene);
    return core::make_prim_refs(s.vertices, s.indices);
}

hw::HwConfig config(unsigned S, unsigned R, hw::Fidelity f) {
    hw::HwConfig c;
    c.subtree_builders = S;
    c.ram_pairs = R;
    c.subtree.fidelity = f;
    return c;
}

hw::HwReport expect_reference_tree(const std::vector<core::PrimRef>& prims, const hw::HwConfig& cfg,
                                   const core::CanonicalTree& ref) {
    const hw::HwResult r = hw::run_hw(prims, cfg);
    const core::ValidationReport v = core::validate(r.bvh, prims, cfg.subtree.build);
    EXPECT_TRUE(v.ok()) << (v.ok() ? "" : v.errors.front());
    EXPECT_EQ(core::first_difference(ref, core::canonical_form(r.bvh)), "")
        << "S=" << cfg.subtree_builders << " R=" << cfg.ram_pairs << " " << hw::to_string(cfg.subtree.fidelity);
    return r.report;
}

core::CanonicalTree reference(const std::vector<core::PrimRef>& prims) {
    return core::canonical_form(core::build_reference(prims, core::BuildParams{}));
}

// A 92k-triangle scene (the paper's Cloth size), shared by several tests.
const std::vector<core::PrimRef>& cloth() {
    static const std::vector<core::PrimRef> p = prims_of("cloth");
    return p;
}

}  // namespace

// --- the tree --------------------------------------------------------------------

class EveryInstantiation : public ::testing::TestWithParam<hw::Fidelity> {};

TEST_P(EveryInstantiation, BuildsTheReferenceTree) {
    // A scene over several hand-offs, with a small threshold so that the upper
    // builder works several levels deep.
    const auto prims = prims_of("scan-100k");
    const core::CanonicalTree ref = reference(prims);
    for (unsigned S : {1u, 2u, 4u})
        for (unsigned R : {1u, 2u, 4u}) {
            hw::HwConfig c = config(S, R, GetParam());
            c.handoff_threshold = 4096;
            const hw::HwReport r = expect_reference_tree(prims, c, ref);
            EXPECT_GE(r.handoffs, 16u);
        }
}

INSTANTIATE_TEST_SUITE_P(Levels, EveryInstantiation,
                         ::testing::Values(hw::Fidelity::transaction, hw::Fidelity::detailed),
                         [](const auto& i) { return std::string(hw::to_string(i.param)); });

// Every shared scene is built (and traversed) in tests/platform/test_platform.cpp.

class EveryGeneratedClass : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryGeneratedClass, BuildsTheReferenceTree) {
    const auto prims = prims_of(GetParam());
    expect_reference_tree(prims, config(2, 2, hw::Fidelity::transaction), reference(prims));
}

INSTANTIATE_TEST_SUITE_P(Generated, EveryGeneratedClass,
                         ::testing::Values("cloth", "room", "teapot-stadium", "degenerate-identical",
                                           "degenerate-plane", "degenerate-line", "huge-coords", "tiny-coords",
                                           "area-overflow", "single", "few-prims"),
                         [](const auto& i) {
                             std::string n = i.param;
                             std::replace(n.begin(), n.end(), '-', '_');
                             return n;
                         });

TEST(HwBuilder, BothDramModelsAndBothSplitsBuildTheReferenceTree) {
    // Timing only: the fixed-latency channel, the 28-byte record, the contiguous
    // split over the pairs and the refill spawn policy change no split.
    const std::pair<const char*, hw::Fidelity> cases[] = {{"cloth", hw::Fidelity::transaction},
                                                          {"teapot-stadium", hw::Fidelity::transaction},
                                                          {"teapot-stadium", hw::Fidelity::detailed}};
    for (const auto& [scene, f] : cases) {
        const auto prims = prims_of(scene);
        const core::CanonicalTree ref = reference(prims);
        {
            hw::HwConfig c = config(2, 2, f);
            c.dram.model = mem::DramModel::simple;
            c.prim_record_bytes = 28;
            c.pair_split = mem::PairSplit::contiguous;
            c.subtree.spawn_policy = hw::SpawnPolicy::refill;
            const hw::HwReport simple = expect_reference_tree(prims, c, ref);
            const hw::HwReport ddr = expect_reference_tree(prims, config(2, 2, f), ref);
            EXPECT_NE(simple.cycles, ddr.cycles) << scene;  // the timing did change
        }
    }
}

TEST(HwBuilder, SixteenPairsAndSixteenBuildersBuildTheReferenceTree) {
    // The model's limits (HwConfig::kMaxRamPairs, kMaxSubtreeBuilders): every
    // pair gets a share, the hand-offs are spread over the builders, and the tree
    // is unchanged. (Not every builder gets work: the one-thread upper builder
    // hands off more slowly than 16 builders finish.)
    const auto prims = prims_of("random-soup");
    hw::HwConfig c = config(hw::HwConfig::kMaxSubtreeBuilders, hw::HwConfig::kMaxRamPairs, hw::Fidelity::transaction);
    c.handoff_threshold = 512;
    const hw::HwReport r = expect_reference_tree(prims, c, reference(prims));
    EXPECT_EQ(r.channels.size(), 2u * hw::HwConfig::kMaxRamPairs);
    for (std::size_t ch = 0; ch < r.channels.size(); ch += 2) EXPECT_GT(r.channels[ch].bytes_read, 0u) << ch;
    ASSERT_EQ(r.subtrees_per_builder.size(), hw::HwConfig::kMaxSubtreeBuilders);
    uint64_t subtrees = 0, used = 0;
    for (uint64_t n : r.subtrees_per_builder) {
        subtrees += n;
        used += n > 0;
    }
    EXPECT_EQ(subtrees, r.handoffs);
    EXPECT_GE(used, 4u);
}

TEST(HwBuilder, IdenticalCentresAboveTheThresholdMakeAnUpperLeaf) {
    // 40 identical boxes among 60 others: no split can separate the 40, so with
    // a threshold of 16 the upper builder must write that leaf itself.
    std::vector<core::PrimRef> prims;
    for (uint32_t i = 0; i < 60; ++i) prims.push_back({core::Aabb{glm::vec3(float(i)), glm::vec3(float(i) + 0.5f)}, i});
    for (uint32_t i = 60; i < 100; ++i) prims.push_back({core::Aabb{glm::vec3(100), glm::vec3(101)}, i});
    for (hw::Fidelity f : {hw::Fidelity::transaction, hw::Fidelity::detailed}) {
        hw::HwConfig c = config(1, 2, f);
        c.handoff_threshold = 16;
        const hw::HwReport r = expect_reference_tree(prims, c, reference(prims));
        EXPECT_EQ(r.upper_oversize_leaves, 1u);
    }
}

// --- traffic, footprint, timing ----------------------------------------------------

TEST(HwTraffic, NeverBelowReadingTheSceneOncePlusWritingTheTree) {
    const auto& prims = cloth();
    const hw::HwResult r = hw::run_hw(prims, config(2, 2, hw::Fidelity::transaction));
    const uint64_t tree = mem::TreeLayout::kHeaderBytes + r.bvh.nodes.size() * mem::TreeLayout::kNodeBytes +
                          prims.size() * mem::TreeLayout::kIdBytes;
    EXPECT_GE(r.report.bytes_read, r.report.scene_bytes);
    EXPECT_GE(r.report.bytes_written, tree);
    EXPECT_EQ(r.report.tree_bytes, tree);
    uint64_t sum_r = 0, sum_w = 0, init_r = 0, init_w = 0;
    for (const auto& ch : r.report.channels) sum_r += ch.bytes_read, sum_w += ch.bytes_written;
    for (const auto& i : r.report.initiators) init_r += i.bytes_read, init_w += i.bytes_written;
    EXPECT_EQ(sum_r, r.report.bytes_read);
    EXPECT_EQ(sum_w, r.report.bytes_written);
    EXPECT_EQ(init_r, sum_r);
    EXPECT_EQ(init_w, sum_w);
}

TEST(HwTraffic, FootprintIsTwiceTheScene) {
    const auto& prims = cloth();
    const hw::HwReport r = hw::run_hw(prims, config(2, 2, hw::Fidelity::transaction)).report;
    EXPECT_EQ(r.scene_bytes, prims.size() * 24u);     // 24-byte records: one 192-bit word each
    EXPECT_EQ(r.footprint_bytes, 2 * r.scene_bytes);  // paper §4.2: 2x the scene, tree excluded
}

namespace {
struct Windows : mem::TransactionSink {
    std::map<unsigned, std::vector<std::pair<uint64_t, uint64_t>>> busy;  // channel -> [start, end)
    void record(const mem::TransactionRecord& r) override { busy[r.channel].push_back({r.start_cycle, r.end_cycle}); }
};
}  // namespace

TEST(HwTraffic, NoChannelEverExceedsItsPeakBandwidth) {
    Windows w;
    const hw::HwReport r = hw::run_hw(cloth(), config(2, 2, hw::Fidelity::transaction), &w).report;
    ASSERT_EQ(w.busy.size(), 4u);
    for (auto& [ch, v] : w.busy) {
        std::sort(v.begin(), v.end());
        for (std::size_t i = 1; i < v.size(); ++i)
            ASSERT_GE(v[i].first, v[i - 1].second) << "channel " << ch << ": two transfers share a cycle";
        // Hence every window of W cycles carries at most W words; check 1000-cycle windows directly.
        std::map<uint64_t, uint64_t> words;
        for (const auto& [s, e] : v)
            for (uint64_t c = s; c < e; ++c) ++words[c / 1000];
        for (const auto& [win, n] : words) ASSERT_LE(n, 1000u) << "channel " << ch << " window " << win;
        EXPECT_GT(r.channels[ch].busy_cycles, 0u);
    }
}

TEST(HwTraffic, BusBusyIsDataBusCyclesAtTheDramsOwnClock) {
    // Issue 9 item 4: one definition of busy, in DRAM cycles, whatever the builder's clock.
    for (const auto model : {mem::DramModel::simple, mem::DramModel::ddr})
        for (const double clock_ns : {2.0, 1.0}) {
            hw::HwConfig c = config(2, 2, hw::Fidelity::transaction);
            c.dram.model = model;
            c.subtree.clock_period_ns = clock_ns;
            Windows w;
            const hw::HwReport r = hw::run_hw(cloth(), c, &w).report;
            const std::string what = std::string(mem::to_string(model)) + ", clock " + std::to_string(clock_ns) + " ns";
            for (auto& [ch, v] : w.busy) {
                const hw::ChannelTraffic& t = r.channels[ch];
                uint64_t spans = 0;
                for (const auto& [s, e] : v) spans += e - s;
                EXPECT_EQ(t.dram_cycles, uint64_t(std::llround(double(r.cycles) * clock_ns / c.dram.clock_period_ns)))
                    << what;
                EXPECT_DOUBLE_EQ(t.utilisation, double(t.busy_cycles) / double(t.dram_cycles)) << what;
                EXPECT_LE(t.busy_cycles, t.dram_cycles) << what;
                EXPECT_GE(t.busy_cycles * c.dram.bytes_per_cycle, t.bytes_read + t.bytes_written) << what;
                // The simple model's transfers are contiguous; a DDR transfer may wait between its bursts.
                if (model == mem::DramModel::simple)
                    EXPECT_EQ(t.busy_cycles, spans) << what;
                else
                    EXPECT_LE(t.busy_cycles, spans) << what;
                // Refreshes are counted by time, one per tREFI of the build, idle or not.
                if (model == mem::DramModel::ddr)
                    EXPECT_NEAR(double(t.commands.refreshes), double(t.dram_cycles / c.dram.ddr.trefi), 1.0) << what;
                else
                    EXPECT_EQ(t.commands.refreshes, 0u) << what;
            }
        }
}

namespace {
// The DRAM writes of one initiator, as the channels carried them.
struct WritesOf : mem::TransactionSink {
    unsigned initiator = 0;
    uint64_t writes = 0, bytes = 0;
    void record(const mem::TransactionRecord& r) override {
        if (r.write && r.initiator == initiator) ++writes, bytes += r.bytes;
    }
};
}  // namespace

TEST(HwTraffic, TreeWritesAreTheTreeWritersTransactions) {
    // The report's tree_writes (issue 23 item 2's added statistic) against the
    // channels' own record of the tree writer's writes, at both levels.
    for (const auto f : {hw::Fidelity::transaction, hw::Fidelity::detailed}) {
        const hw::HwConfig c = config(2, 2, f);
        WritesOf w;
        w.initiator = 1 + 2 * c.ram_pairs;  // the tree writer (builder_component.cpp's initiator_names)
        const hw::HwReport r = hw::run_hw(cloth(), c, &w).report;
        EXPECT_EQ(r.initiators.back().name, "tree_writer") << to_string(f);
        EXPECT_EQ(w.bytes, r.tree_bytes) << to_string(f);  // these writes are the tree, and all of it
        EXPECT_EQ(r.tree_writes, w.writes) << to_string(f);
        // A write is at most one burst.
        EXPECT_GE(r.tree_writes * c.dram.burst_words * c.dram.bytes_per_cycle, r.tree_bytes) << to_string(f);
    }
}

TEST(HwTiming, TwoSubtreeBuildersBeatOne) {
    const auto t1 = hw::run_hw(cloth(), config(1, 2, hw::Fidelity::transaction)).report;
    const auto t2 = hw::run_hw(cloth(), config(2, 2, hw::Fidelity::transaction)).report;
    EXPECT_LT(t2.cycles, t1.cycles);
    EXPECT_GT(t1.upper_idle_wait_cycles, t2.upper_idle_wait_cycles);
}

TEST(HwTiming, InterleavedPairsShareTheWork) {
    // The cloth is generated row by row: a contiguous split gives each pair one
    // half of the cloth, so the first split's children sit mostly in one pair.
    hw::HwConfig inter = config(2, 2, hw::Fidelity::transaction), contig = inter;
    contig.pair_split = mem::PairSplit::contiguous;
    const auto a = hw::run_hw(cloth(), inter).report, b = hw::run_hw(cloth(), contig).report;
    const auto imbalance = [](const hw::HwReport& r) {  // bytes pair 0 reads over those pair 1 reads
        return double(r.channels[0].bytes_read + r.channels[1].bytes_read) /
               double(r.channels[2].bytes_read + r.channels[3].bytes_read);
    };
    EXPECT_NEAR(imbalance(a), 1.0, 0.02);
    EXPECT_GT(std::abs(imbalance(b) - 1.0), std::abs(imbalance(a) - 1.0));
    EXPECT_EQ(a.bytes_read, b.bytes_read);  // the same tree, the same traffic
    EXPECT_EQ(a.bytes_written, b.bytes_written);
}

TEST(HwActivity, PerFpCoreClassAndBufferPort) {
    const auto r = hw::run_hw(cloth(), config(2, 2, hw::Fidelity::transaction)).report;
    const auto unit = [&r](const char* name) {
        for (const auto& u : r.subtree_units)
            if (u.unit == name) return u.activity;
        return -1.0;
    };
    const auto cls = [&r](bvh::cost::FpClass c) { return r.fp_class_activity[static_cast<unsigned>(c)]; };
    // Only the SAH calculators have comparators; every other class lies between its units' activities.
    EXPECT_DOUBLE_EQ(cls(bvh::cost::FpClass::cmp), unit("sah_calculator"));
    const double lo = std::min(unit("partitioning_unit"), unit("binning_unit")),
                 hi = std::max(unit("partitioning_unit"), unit("binning_unit"));
    EXPECT_GE(cls(bvh::cost::FpClass::inv), lo);  // partitioning and binning units only
    EXPECT_LE(cls(bvh::cost::FpClass::inv), hi);
    for (double a : r.fp_class_activity) {
        EXPECT_GT(a, 0.0);
        EXPECT_LT(a, 1.0);
    }
    EXPECT_GT(r.buffer_read_activity, 0.0);
    EXPECT_GT(r.buffer_write_activity, 0.0);
    EXPECT_LE(r.busiest_buffer_port_activity, 1.0);  // a single-ported buffer: one access per cycle at most
    EXPECT_GE(r.busiest_buffer_port_activity, r.buffer_read_activity);
}

TEST(HwTiming, OneSubtreeBuilderStallsTheUpperBuilder) {
    const auto r = hw::run_hw(cloth(), config(1, 2, hw::Fidelity::transaction)).report;
    EXPECT_GE(r.handoffs, 12u);
    EXPECT_GT(r.upper_idle_wait_cycles, 0u);
    EXPECT_EQ(r.subtrees_per_builder.at(0), r.handoffs);
}

TEST(HwTiming, LevelsAgreeClosely) {
    const auto t = hw::run_hw(cloth(), config(2, 2, hw::Fidelity::transaction)).report;
    const auto d = hw::run_hw(cloth(), config(2, 2, hw::Fidelity::detailed)).report;
    EXPECT_NEAR(double(t.cycles) / double(d.cycles), 1.0, 0.05);
    EXPECT_EQ(t.bytes_read, d.bytes_read);
    EXPECT_EQ(t.bytes_written, d.bytes_written);
}

// The README's stated bound on the transaction level's error against the
// detailed level, on small built-in scenes: one oversize leaf of 4096 identical
// triangles (+21.9 % before the hand-off's load started with its first
// primitive and a leaf's ID work overlapped its FIFO waits), and the default.
TEST(HwTiming, TransactionLevelWithinTheStatedBoundOfDetailed) {
    constexpr double kStatedBoundPercent = 2.0;  // README "Fidelity levels"
    for (const char* scene : {"degenerate-identical", "default"}) {
        const std::vector<core::PrimRef> prims = prims_of(scene);
        const auto t = hw::run_hw(prims, config(2, 2, hw::Fidelity::transaction)).report;
        const auto d = hw::run_hw(prims, config(2, 2, hw::Fidelity::detailed)).report;
        const double error = 100.0 * (double(t.cycles) - double(d.cycles)) / double(d.cycles);
        EXPECT_LE(std::fabs(error), kStatedBoundPercent) << scene << ": " << t.cycles << " vs " << d.cycles;
    }
}

TEST(HwTiming, DeterministicRunAfterRun) {
    Windows a, b;
    const auto r1 = hw::run_hw(cloth(), config(2, 2, hw::Fidelity::transaction), &a).report;
    const auto r2 = hw::run_hw(cloth(), config(2, 2, hw::Fidelity::transaction), &b).report;
    EXPECT_EQ(r1.cycles, r2.cycles);
    EXPECT_EQ(a.busy, b.busy);
}

// --- errors ------------------------------------------------------------------------

namespace {
std::string error_of(const std::vector<core::PrimRef>& prims, const hw::HwConfig& c) {
    try {
        hw::run_hw(prims, c);
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(HwErrors, SceneLargerThanTheDram) {
    hw::HwConfig c;
    c.dram.size_bytes = 1 << 20;
    EXPECT_NE(error_of(cloth(), c).find("dram.size_bytes"), std::string::npos) << error_of(cloth(), c);
}

TEST(HwErrors, ThresholdAboveCapacity) {
    hw::HwConfig c;
    c.handoff_threshold = 9000;
    EXPECT_NE(error_of(cloth(), c).find("handoff_threshold = 9000"), std::string::npos);
}

TEST(HwErrors, BadCountsNameTheParameter) {
    hw::HwConfig c;
    c.ram_pairs = hw::HwConfig::kMaxRamPairs + 1;
    EXPECT_NE(error_of(cloth(), c).find("ram_pairs = 17: must be in [1, 16]"), std::string::npos);
    c = {};
    c.subtree_builders = hw::HwConfig::kMaxSubtreeBuilders + 1;
    EXPECT_NE(error_of(cloth(), c).find("subtree_builders = 17: must be in [1, 16]"), std::string::npos);
    c = {};
    c.subtree_builders = 0;
    EXPECT_NE(error_of(cloth(), c).find("subtree_builders = 0"), std::string::npos);
    c = {};
    c.prim_record_bytes = 20;
    EXPECT_NE(error_of(cloth(), c).find("prim_record_bytes = 20"), std::string::npos);
    c.prim_record_bytes = 26;  // neither the side-band format nor room for a 32-bit ID
    EXPECT_NE(error_of(cloth(), c).find("prim_record_bytes = 26"), std::string::npos);
}

// The upper builder's stack has a depth too: a low hand-off threshold makes
// the upper levels deep enough to need more than one element.
TEST(HwErrors, AFullUpperStackStopsTheBuildByName) {
    test::expect_sc_reports("bvh/upper_control");
    const auto prims = prims_of("random-soup");
    hw::HwConfig c = config(2, 2, hw::Fidelity::transaction);
    c.handoff_threshold = 256;
    EXPECT_EQ(error_of(prims, c), "");  // the default depth holds it
    c.stack_depth = 1;
    const std::string e = error_of(prims, c);
    EXPECT_NE(e.find("upper.control: the stack is full"), std::string::npos) << e;
    EXPECT_NE(e.find("depth of 1 nodes (upper.stack_depth)"), std::string::npos) << e;
}

// The report's deepest stacks are the controls' own: the upper stack needs as
// many elements as the upper levels are deep, so a stack of exactly that depth
// holds the build and one less stops it.
TEST(HwStacks, DeepestStacksReportedAreWhatTheBuildNeeds) {
    test::expect_sc_reports("bvh/upper_control");
    const auto prims = prims_of("random-soup");
    hw::HwConfig c = config(2, 2, hw::Fidelity::transaction);
    c.handoff_threshold = 256;
    const hw::HwReport r = hw::run_hw(prims, c).report;
    EXPECT_GT(r.upper_max_stack_depth, 1u);
    EXPECT_GT(r.subtree_max_stack_depth, 1u);
    EXPECT_LE(r.subtree_max_stack_depth, c.subtree.stack_depth);
    c.stack_depth = unsigned(r.upper_max_stack_depth);
    EXPECT_EQ(error_of(prims, c), "");
    c.stack_depth = unsigned(r.upper_max_stack_depth) - 1;
    EXPECT_NE(error_of(prims, c).find("upper.control: the stack is full"), std::string::npos);
}

// The area model prices the stacks the builder is configured with, and its
// thread registers were sized for the default depth.
TEST(HwCostCounts, AreaModelTakesTheConfiguredStackDepths) {
    hw::HwConfig c;
    EXPECT_EQ(hw::cost_instantiation(c).stack_depth, cost::kStackDepthOf10KB);
    EXPECT_EQ(hw::cost_instantiation(c).upper_stack_depth, cost::kStackDepthOf10KB);
    c.subtree.stack_depth = 40;
    c.stack_depth = 12;
    EXPECT_EQ(hw::cost_instantiation(c).stack_depth, 40u);
    EXPECT_EQ(hw::cost_instantiation(c).upper_stack_depth, 12u);
}

TEST(HwElaboration, OnlyWhatTheSceneNeeds) {
    const auto small = prims_of("few-prims");
    const hw::HwReport r = hw::run_hw(small, config(4, 2, hw::Fidelity::transaction)).report;
    EXPECT_EQ(r.subtrees_per_builder.size(), 1u);  // one subtree, one builder
    ASSERT_EQ(r.left_out.size(), 2u);
    EXPECT_NE(r.left_out[0].find("3 of 4 subtree builders"), std::string::npos) << r.left_out[0];
    EXPECT_NE(r.left_out[1].find("6 binning units and SAH calculator pair"), std::string::npos) << r.left_out[1];
    const hw::HwReport big = hw::run_hw(cloth(), config(4, 2, hw::Fidelity::transaction)).report;
    EXPECT_EQ(big.subtrees_per_builder.size(), 4u);
    EXPECT_TRUE(big.left_out.empty());
}

// --- what the cost model is given (results/cost_counts.h) ----------------------------

// Every primitive passing a partitioning unit is read from its buffer and
// binned on three axes into one SAH calculator; every leaf's IDs are read once
// more; every primitive is written once when loaded and once per partition.
TEST(HwCostCounts, FollowTheWorkDone) {
    const auto prims = prims_of("random-soup");  // 10k: above one subtree builder's capacity
    for (hw::Fidelity f : {hw::Fidelity::transaction, hw::Fidelity::detailed}) {
        const hw::HwReport r = hw::run_hw(prims, config(2, 2, f)).report;
        const cost::ActivityCounts& a = r.activity;
        ASSERT_EQ(r.upper_oversize_leaves, 0u);
        EXPECT_GT(a.pu_prims, prims.size());
        EXPECT_EQ(a.binning_prims, 3 * a.pu_prims) << hw::to_string(f);
        EXPECT_EQ(a.sah_prims, a.pu_prims) << hw::to_string(f);
        EXPECT_EQ(a.buffer_reads, a.pu_prims + prims.size()) << hw::to_string(f);
        EXPECT_GT(a.buffer_writes, prims.size());
        EXPECT_LT(a.pu_partitioned, a.pu_prims);
        // The upper builder bins what it splits; it also streams what it hands off.
        EXPECT_EQ(a.upper_binning_prims % 3, 0u);
        EXPECT_LT(a.upper_binning_prims, 3 * a.upper_pu_prims);
        EXPECT_GE(a.upper_binning_prims, 3 * prims.size());  // the root's set-up pass bins every primitive
        // One evaluation per node of more than max_leaf primitives below a split.
        EXPECT_LE(a.sah_evaluations + a.upper_sah_evaluations, r.nodes);
        EXPECT_GT(a.sah_evaluations, r.leaves / 4);
        EXPECT_EQ(a.cycles, r.cycles);
        ASSERT_EQ(a.dram.size(), r.channels.size());
        for (std::size_t i = 0; i < a.dram.size(); ++i) {
            const auto& c = a.dram[i];
            // The DDR controller's own counts, not estimates.
            EXPECT_FALSE(c.estimated);
            EXPECT_EQ(c.bytes_read, r.channels[i].bytes_read);
            EXPECT_EQ(c.bytes_written, r.channels[i].bytes_written);
            EXPECT_EQ(c.read_bursts, r.channels[i].commands.read_bursts);
            EXPECT_EQ(c.activates, r.channels[i].commands.activates);
            EXPECT_GE(c.read_bursts * 96, c.bytes_read);  // six x16 devices, BL8: 96-byte bursts
            EXPECT_EQ(c.cycles, r.cycles);                // DRAM and builder both at 500 MHz
        }
    }
}

// --- limits at 10M triangles (issue 10, item 4) -------------------------------------

TEST(HwLimits, TenMillionTrianglesFitTheStandardInstantiation) {
    const hw::HwConfig c;
    EXPECT_EQ(c.dram.size_bytes, uint64_t(3) << 29);                            // 1.5 GiB: six x16 devices of 2 Gb
    EXPECT_TRUE(c.problems(10002828).empty()) << c.problems(10002828).front();  // scan:10M
    EXPECT_TRUE(c.problems(scenes::kDefaultMaxTriangles).empty());              // the default file limit
}

TEST(HwLimits, ChannelSizeBoundaryIsExact) {
    const uint64_t prims = 10002828;
    hw::HwConfig c;
    const uint64_t need = c.placement(prims).max_count() * c.prim_record_bytes;
    const uint64_t tree_need = (need + 63) / 64 * 64 + mem::TreeLayout::bytes(prims);
    c.dram.size_bytes = std::max(need, tree_need);
    EXPECT_TRUE(c.problems(prims).empty());
    c.dram.size_bytes -= 1;
    ASSERT_EQ(c.problems(prims).size(), 1u);
    EXPECT_NE(c.problems(prims).front().find("needs " + std::to_string(tree_need) + " bytes in a channel"),
              std::string::npos)
        << c.problems(prims).front();
}

TEST(HwLimits, TheTreeHeadersIdOffsetBoundsTheScene) {
    // The header's ID offset is a 32-bit field (memory/tree_layout.h): one
    // primitive more than it can point past is refused by name, not truncated
    // (issue 21, item 19).
    hw::HwConfig c;
    c.prim_record_bytes = 28;               // IDs inline: no side-band limit
    c.dram.size_bytes = uint64_t(1) << 40;  // room for everything: only the header is tested
    const auto has_offset_problem = [&](uint64_t prims) {
        for (const auto& p : c.problems(prims))
            if (p.find("32-bit ID offset") != std::string::npos) return true;
        return false;
    };
    EXPECT_FALSE(has_offset_problem(mem::TreeLayout::kMaxPrims));
    EXPECT_LT(mem::TreeLayout::ids_offset(mem::TreeLayout::kMaxPrims), uint64_t(1) << 32);
    EXPECT_TRUE(has_offset_problem(mem::TreeLayout::kMaxPrims + 1));
    EXPECT_GE(mem::TreeLayout::ids_offset(mem::TreeLayout::kMaxPrims + 1), uint64_t(1) << 32);
}

TEST(HwLimits, SidebandIdsHoldTwoToThe24Primitives) {
    hw::HwConfig c;
    c.dram.size_bytes = uint64_t(4) << 30;               // room for the scene: only the ID limit is tested
    EXPECT_TRUE(c.problems(uint64_t(1) << 24).empty());  // IDs 0 .. 2^24 - 1
    const auto over = c.problems((uint64_t(1) << 24) + 1);
    ASSERT_EQ(over.size(), 1u);
    EXPECT_NE(over.front().find("below 2^24 (16777216)"), std::string::npos) << over.front();
    c.prim_record_bytes = 28;  // the ID inline: 32 bits
    EXPECT_TRUE(c.problems((uint64_t(1) << 24) + 1).empty());
}
