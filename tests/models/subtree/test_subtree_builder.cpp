// The whole subtree builder against the reference builder (DESIGN.md
// invariant 1) on real and extreme geometry, and its timing held to
// inequalities.
#include "core/bvh_validate.h"
#include "core/canonical_tree.h"
#include "core/reference_builder.h"
#include "core/tree_metrics.h"
#include "harness/subtree_run.h"
#include "sc_report_hook.h"
#include "scenes/builtin_scenes.h"
#include "scenes/gltf_loader.h"
#include "subtree/control_timing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <tuple>

using namespace bvh;

namespace {

constexpr std::size_t kCapacity = 8192;  // the standard instantiation's 4 x 2048

// The first kCapacity triangles of a scene, as primitive references.
std::vector<core::PrimRef> first_prims(const scenes::Scene& s) {
    std::vector<core::PrimRef> p = core::make_prim_refs(s.vertices, s.indices);
    if (p.size() > kCapacity) p.resize(kCapacity);
    return p;
}

hw::SubtreeConfig config(unsigned P, unsigned T, unsigned B, hw::Fidelity f, std::size_t n) {
    hw::SubtreeConfig c;
    c.partitioning_units = P;
    c.threads = T;
    c.build.bins = B;
    c.fidelity = f;
    c.buffer_capacity = static_cast<unsigned>(std::max<std::size_t>((n + P - 1) / P, c.build.max_leaf));
    return c;
}

std::string shared(const std::string& file) { return std::string(BVHSIM_SHARED_SCENES) + "/" + file; }
bool is_file(const std::string& scene) { return scene.size() > 4 && scene.substr(scene.size() - 4) == ".glb"; }

// A scene's first primitives, loaded once per process (a process runs a
// group of the matrix's cases: tests/models/subtree/CMakeLists.txt).
const std::vector<core::PrimRef>& scene_prims(const std::string& scene) {
    static std::map<std::string, std::vector<core::PrimRef>> loaded;
    auto it = loaded.find(scene);
    if (it == loaded.end())
        it = loaded
                 .emplace(scene,
                          first_prims(is_file(scene) ? scenes::load_gltf(shared(scene)) : scenes::load_scene(scene)))
                 .first;
    return it->second;
}

// scene, level, P, T, B: every point of the matrix is a test of its
// own, so one failure hides none of the others.
using MatrixPoint = std::tuple<std::string, hw::Fidelity, unsigned, unsigned, unsigned>;
class SameTreeAsReference : public ::testing::TestWithParam<MatrixPoint> {};

}  // namespace

TEST_P(SameTreeAsReference, ForEveryInstantiation) {
    const auto& [scene, f, P, T, B] = GetParam();
    if (is_file(scene) && !std::filesystem::exists(shared(scene))) GTEST_SKIP() << shared(scene) << " not found";
    const std::vector<core::PrimRef>& prims = scene_prims(scene);
    core::BuildParams bp;
    bp.bins = B;
    const core::CanonicalTree ref = core::canonical_form(core::build_reference(prims, bp));
    const hw::SubtreeResult r = hw::run_subtree(prims, config(P, T, B, f, prims.size()));
    const core::ValidationReport v = core::validate(r.bvh, prims, bp);
    ASSERT_TRUE(v.ok()) << v.errors.front();
    EXPECT_EQ(core::first_difference(ref, core::canonical_form(r.bvh)), "");
}

// scene_transaction_P1_T8_B16: the groups of CMakeLists.txt select on the suffix.
std::string matrix_point_name(const ::testing::TestParamInfo<MatrixPoint>& i) {
    const auto& [scene, f, P, T, B] = i.param;
    std::string n = scene.substr(0, scene.find('.'));
    for (char& ch : n)
        if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return n + "_" + hw::to_string(f) + "_P" + std::to_string(P) + "_T" + std::to_string(T) + "_B" + std::to_string(B);
}

// The values of P and T and the levels are also those of the groups in
// tests/models/subtree/CMakeLists.txt: change both together.
INSTANTIATE_TEST_SUITE_P(
    Matrix, SameTreeAsReference,
    ::testing::Combine(::testing::Values("legocar_tinybvh.glb", "bigben_bvharticle.glb", "armadillo_bvharticle_30k.glb",
                                         "oa_minia_q3map.glb", "single", "few-prims", "degenerate-identical",
                                         "degenerate-plane", "degenerate-line", "huge-coords", "tiny-coords",
                                         "area-overflow", "teapot-stadium", "random-soup"),
                       ::testing::Values(hw::Fidelity::transaction, hw::Fidelity::detailed),
                       ::testing::Values(1u, 2u, 4u, 8u), ::testing::Values(1u, 2u, 8u),
                       ::testing::Values(4u, 16u, 32u)),
    matrix_point_name);

// --- timing, as inequalities -------------------------------------------------

namespace {
const std::vector<core::PrimRef>& timing_scene() {
    static const std::vector<core::PrimRef> prims = first_prims(scenes::load_scene("cloth"));
    return prims;
}
hw::SubtreeReport timed(unsigned P, unsigned T) {
    return hw::run_subtree(timing_scene(), config(P, T, 16, hw::Fidelity::transaction, kCapacity)).report;
}
uint64_t build_cycles(const hw::SubtreeReport& r) { return r.cycles - r.load_cycles; }
}  // namespace

TEST(SubtreeTiming, TimingSceneFillsTheBuilder) { ASSERT_EQ(timing_scene().size(), kCapacity); }

TEST(SubtreeTiming, DoublingPartitioningUnitsSpeedsUpTheBuild) {
    // The data-parallel partitioning alone, with a control that costs nothing.
    const auto free_control = [](unsigned P) {
        hw::SubtreeConfig c = config(P, 8, 16, hw::Fidelity::transaction, kCapacity);
        c.control_datapath_bits = 0;
        return build_cycles(hw::run_subtree(timing_scene(), c).report);
    };
    const uint64_t p1 = free_control(1), p2 = free_control(2), p4 = free_control(4);
    EXPECT_GE(double(p1) / double(p2), 1.6) << p1 << " vs " << p2;
    // Past two units the small nodes at the bottom, bound by the SAH latency
    // that 8 threads only partly hide, keep the gain below 2x.
    EXPECT_GE(double(p2) / double(p4), 1.3) << p2 << " vs " << p4;
    // With the standard control every node costs its sequencer's transfers,
    // which no number of units shortens: more units still help, by less.
    const uint64_t c1 = build_cycles(timed(1, 8)), c4 = build_cycles(timed(4, 8));
    EXPECT_GT(c1, c4);
    EXPECT_LT(double(c1) / double(c4), double(p1) / double(p4));
}

TEST(SubtreeTiming, TheControlPaysForEveryRecordItMoves) {
    const hw::SubtreeConfig cfg = config(4, 8, 16, hw::Fidelity::transaction, kCapacity);
    const hw::SubtreeReport r = timed(4, 8);
    const hw::ControlTiming ct = hw::ControlTiming::of(cfg.control_datapath_bits, 4, 12, 14, 16);
    // 707-bit elements (split 6, node AABB 192, child AABBs 384, counts 2 x 14,
    // ranges 4 x 2 x 12, side 1) over 64 bits; 418-bit results; 256-bit nodes.
    EXPECT_EQ(hw::ControlTiming::stack_element_bits(4, 12, 14, 16), 707u);
    EXPECT_EQ(ct.context_load, 12u);
    EXPECT_EQ(ct.split_result, 7u);
    EXPECT_EQ(ct.node_write, 4u);
    const uint64_t jobs = r.jobs_setup + r.jobs_partition + r.jobs_rebin + r.jobs_leaf;
    const uint64_t want =
        jobs * ct.context_load + r.leaves * ct.node_write + (r.jobs_setup + r.jobs_rebin) * ct.split_result +
        r.inner_nodes * (2 * ct.split_result + ct.node_write + ct.stack_push) + r.stack_pops * ct.stack_pop;
    EXPECT_EQ(r.control_busy_cycles, want);
    EXPECT_GE(build_cycles(r), r.control_busy_cycles);  // one sequencer: its operations never overlap
    EXPECT_EQ(r.stack_pops, r.stack_pushes);            // every pushed node comes back
}

TEST(SubtreeTiming, EightThreadsBeatOne) {
    for (unsigned P : {1u, 4u}) EXPECT_LT(timed(P, 8).cycles, timed(P, 1).cycles) << "P=" << P;
}

TEST(SubtreeTiming, NeverBelowTheWorkOrLatencyBound) {
    for (unsigned P : {1u, 2u, 4u, 8u})
        for (unsigned T : {1u, 2u, 8u}) {
            const hw::SubtreeConfig cfg = config(P, T, 16, hw::Fidelity::transaction, kCapacity);
            const hw::SubtreeResult r = hw::run_subtree(timing_scene(), cfg);
            const core::TreeMetrics m = core::measure_tree(r.bvh, cfg.build);
            const uint64_t work = r.report.prim_visits / P;
            const uint64_t latency =
                uint64_t(m.depth) * (cfg.binning_latency_cycles + cfg.build.bins + cfg.sah_eval_latency_cycles);
            EXPECT_GE(build_cycles(r.report), work) << "P=" << P << " T=" << T;
            EXPECT_GE(build_cycles(r.report), latency) << "P=" << P << " T=" << T;
            EXPECT_LE(r.report.max_active_threads, T);
        }
}

TEST(SubtreeTiming, LevelsAgreeClosely) {
    const auto& prims = timing_scene();
    const auto t = hw::run_subtree(prims, config(4, 8, 16, hw::Fidelity::transaction, kCapacity)).report;
    const auto d = hw::run_subtree(prims, config(4, 8, 16, hw::Fidelity::detailed, kCapacity)).report;
    EXPECT_NE(t.cycles, 0u);
    EXPECT_NEAR(double(t.cycles) / double(d.cycles), 1.0, 0.05);
    EXPECT_EQ(t.buffer_reads, d.buffer_reads);
    EXPECT_EQ(t.buffer_writes, d.buffer_writes);
    EXPECT_EQ(t.tree_bytes, d.tree_bytes);
}

// One leaf of 4096 identical triangles: its IDs cost the writer the words they
// fill at both levels (-49.4 % before, when the detailed level paid a word per ID).
TEST(SubtreeTiming, LevelsAgreeOnAnOversizeLeaf) {
    constexpr double kStatedBoundPercent = 2.0;  // README "Fidelity levels"
    const scenes::Scene s = scenes::load_scene("degenerate-identical");
    const auto prims = core::make_prim_refs(s.vertices, s.indices);
    const auto t = hw::run_subtree(prims, config(4, 8, 16, hw::Fidelity::transaction, prims.size())).report;
    const auto d = hw::run_subtree(prims, config(4, 8, 16, hw::Fidelity::detailed, prims.size())).report;
    EXPECT_EQ(t.oversize_leaves, 1u);
    EXPECT_LE(std::fabs(100.0 * (double(t.cycles) - double(d.cycles)) / double(d.cycles)), kStatedBoundPercent)
        << t.cycles << " vs " << d.cycles;
}

// --- the main control's threads and stack ------------------------------------

TEST(SubtreeControl, OneThreadUsesOnlyTheStack) {
    const auto r = hw::run_subtree(timing_scene(), config(4, 1, 16, hw::Fidelity::transaction, kCapacity)).report;
    EXPECT_EQ(r.threads_spawned, 0u);
    EXPECT_EQ(r.max_active_threads, 1u);
    EXPECT_EQ(r.stack_pushes, r.inner_nodes);  // every right child waits on the stack
    EXPECT_GE(r.max_stack_depth, 11u);         // at least log2(8192 / 4)
}

// The wide stacks have the hardware's depth (DESIGN.md invariant 4: an
// exhausted stack fails by name). One thread on 8192 primitives needs at least
// 11 elements; a stack of 4 stops the build, naming the thread and the key.
TEST(SubtreeControl, AFullStackStopsTheBuildByName) {
    test::expect_sc_reports("bvh/main_control");
    for (hw::Fidelity f : {hw::Fidelity::transaction, hw::Fidelity::detailed}) {
        hw::SubtreeConfig c = config(4, 1, 16, f, kCapacity);
        c.stack_depth = 4;
        std::string error;
        try {
            hw::run_subtree(timing_scene(), c);
        } catch (const std::runtime_error& e) {
            error = e.what();
        }
        EXPECT_NE(error.find("thread 0's wide stack is full"), std::string::npos) << error;
        EXPECT_NE(error.find("depth of 4 elements (subtree.stack_depth)"), std::string::npos) << error;
        EXPECT_EQ(error.find("In file"), std::string::npos) << error;  // no SystemC source lines
    }
}

// The default depth holds the built-in scene with the deepest stacks (the
// exponentially spread area-overflow, whole in one subtree builder), with one
// thread too; a depth one short of what it used fails.
TEST(SubtreeControl, TheDefaultStackHoldsTheDeepestBuiltinScene) {
    test::expect_sc_reports("bvh/main_control");  // one element less than the scene needs fails by name
    const scenes::Scene s = scenes::load_scene("area-overflow");
    const auto prims = core::make_prim_refs(s.vertices, s.indices);
    for (unsigned T : {8u, 1u}) {
        hw::SubtreeConfig c = config(4, T, 16, hw::Fidelity::transaction, prims.size());
        ASSERT_EQ(c.stack_depth, 462u);
        const hw::SubtreeReport r = hw::run_subtree(prims, c).report;
        EXPECT_GT(r.max_stack_depth, 4u);
        EXPECT_LE(r.max_stack_depth, c.stack_depth);
        c.stack_depth = r.max_stack_depth - 1;
        EXPECT_THROW(hw::run_subtree(prims, c), std::runtime_error) << "T " << T;
    }
}

TEST(SubtreeControl, ThreadsSpawnUntilTExist) {
    // The paper's words (§3.2.3): new threads until T exist, then the stacks.
    const auto r = hw::run_subtree(timing_scene(), config(4, 8, 16, hw::Fidelity::transaction, kCapacity)).report;
    EXPECT_EQ(r.max_active_threads, 8u);
    EXPECT_EQ(r.threads_spawned, 7u);
    EXPECT_EQ(r.threads_spawned + r.stack_pushes, r.inner_nodes);
    // Refilling free contexts spawns more, and the builder is busier for it.
    hw::SubtreeConfig c = config(4, 8, 16, hw::Fidelity::transaction, kCapacity);
    c.spawn_policy = hw::SpawnPolicy::refill;
    const auto refill = hw::run_subtree(timing_scene(), c).report;
    EXPECT_GT(refill.threads_spawned, 7u);
    EXPECT_GT(refill.mean_active_threads, r.mean_active_threads);
    EXPECT_EQ(refill.threads_spawned + refill.stack_pushes, refill.inner_nodes);
    EXPECT_EQ(r.jobs_partition, r.inner_nodes);
    EXPECT_EQ(r.jobs_leaf, r.leaves);
    EXPECT_EQ(r.jobs_setup, 1u);
}

TEST(SubtreeControl, CentreFallbackRunsARebinJob) {
    // One big box stretches the node; the others' centres share one bin.
    std::vector<core::PrimRef> prims{{core::Aabb{glm::vec3(0), glm::vec3(16)}, 0}};
    for (uint32_t i = 1; i <= 20; ++i) {
        const float c = 8.0f + 0.01f * i;
        prims.push_back({core::Aabb{glm::vec3(c), glm::vec3(c)}, i});
    }
    core::BuildParams bp;
    core::BuildStats st;
    const core::CanonicalTree ref = core::canonical_form(core::build_reference(prims, bp, &st));
    for (hw::Fidelity f : {hw::Fidelity::transaction, hw::Fidelity::detailed}) {
        const hw::SubtreeResult r = hw::run_subtree(prims, config(4, 8, 16, f, prims.size()));
        EXPECT_EQ(core::first_difference(ref, core::canonical_form(r.bvh)), "");
        EXPECT_EQ(r.report.jobs_rebin, st.centre_fallbacks);
        EXPECT_GE(r.report.jobs_rebin, 1u);
    }
}

TEST(SubtreeConfig, BadValuesNameTheParameter) {
    const auto has = [](const hw::SubtreeConfig& c, const std::string& what) {
        for (const auto& p : c.problems())
            if (p.find(what) != std::string::npos) return true;
        return false;
    };
    hw::SubtreeConfig c;
    EXPECT_TRUE(c.problems().empty());
    c.partitioning_units = 0;
    EXPECT_TRUE(has(c, "partitioning_units = 0"));
    c = {};
    c.threads = 17;
    EXPECT_TRUE(has(c, "threads = 17"));
    c = {};
    c.build.bins = 1;
    EXPECT_TRUE(has(c, "bins = 1"));
    c = {};
    c.buffer_capacity = 3;
    EXPECT_TRUE(has(c, "buffer_capacity = 3"));
}

TEST(SubtreeConfig, SceneAboveCapacityIsRefused) {
    std::vector<core::PrimRef> prims(9, core::PrimRef{core::Aabb{glm::vec3(0), glm::vec3(1)}, 0});
    hw::SubtreeConfig c;
    c.partitioning_units = 2;
    c.buffer_capacity = 4;
    try {
        hw::run_subtree(prims, c);
        FAIL() << "expected an error";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("capacity of 8"), std::string::npos) << e.what();
    }
}
