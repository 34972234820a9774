// The platform end to end: the builder builds the reference tree of every
// shared scene, and the traversal stub, reading that tree from DRAM, finds the
// closest hits brute force finds; a corrupted tree in DRAM is caught.
#include "core/canonical_tree.h"
#include "core/reference_builder.h"
#include "memory/dram_channel.h"
#include "memory/tree_layout.h"
#include "scenes/builtin_scenes.h"
#include "scenes/gltf_loader.h"
#include "traversal/ray_query.h"
#include "traversal/software_traversal.h"
#include "vp/platform_top.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>

using namespace bvh;
namespace fs = std::filesystem;

namespace {

vp::TraversalConfig rays(unsigned side, unsigned random, unsigned check_every) {
    vp::TraversalConfig t;
    t.width = t.height = side;
    t.random_rays = random;
    t.check_every = check_every;
    return t;
}

std::vector<std::string> shared_scenes() {
    std::vector<std::string> out;
    if (fs::exists(BVHSIM_SHARED_SCENES))
        for (const auto& e : fs::directory_iterator(BVHSIM_SHARED_SCENES))
            if (e.path().extension() == ".glb") out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    if (out.empty()) out.push_back("none.glb");  // keeps the suite instantiated; the test skips
    return out;
}

class EverySharedScene : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(EverySharedScene, ReferenceTreeAndBruteForceHits) {
    const std::string path = std::string(BVHSIM_SHARED_SCENES) + "/" + GetParam();
    if (!fs::exists(path)) GTEST_SKIP() << path << " not found";
    const scenes::Scene s = scenes::load_gltf(path);
    const auto prims = core::make_prim_refs(s.vertices, s.indices);
    const auto tc = rays(12, 96, prims.size() > 300000 ? 8 : 2);
    const vp::PlatformResult r = vp::run_platform(s, hw::HwConfig{}, &tc);
    EXPECT_EQ(core::first_difference(core::canonical_form(core::build_reference(prims, core::BuildParams{})),
                                     core::canonical_form(r.build.bvh)),
              "");
    ASSERT_TRUE(r.traversed);
    EXPECT_EQ(r.traversal.rays, 12u * 12u + 96u);
    EXPECT_GE(r.traversal.checked, r.traversal.rays / tc.check_every);
    EXPECT_EQ(r.traversal.mismatches, 0u) << r.traversal.first_mismatch;
    EXPECT_GT(r.traversal.hits, 0u);
    EXPECT_GT(r.traversal.bytes_read, 0u);
    // Every node fetch is a record, every leaf fetch its IDs.
    EXPECT_GE(r.traversal.bytes_read, r.traversal.nodes_visited * mem::TreeLayout::kNodeBytes);
}

INSTANTIATE_TEST_SUITE_P(Shared, EverySharedScene, ::testing::ValuesIn(shared_scenes()), [](const auto& i) {
    std::string n = i.param.substr(0, i.param.find('.'));
    for (char& ch : n)
        if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return n;
});

TEST(Platform, CorruptedTreeInDramIsCaught) {
    const scenes::Scene s = scenes::load_scene("cloth");
    const auto tc = rays(16, 256, 1);
    // Shrink the root's second child's box to a point: the rays into it find nothing.
    const auto corrupt = [](mem::DramChannel& ch, uint64_t tree) {
        uint8_t root[32];
        ch.backdoor_read(tree + mem::TreeLayout::kHeaderBytes, root, 32);
        uint32_t right;
        std::memcpy(&right, root + 28, 4);
        uint8_t node[32];
        const uint64_t at = tree + mem::TreeLayout::kHeaderBytes + uint64_t(right) * 32;
        ch.backdoor_read(at, node, 32);
        std::memcpy(node + 12, node, 12);  // max = min
        ch.backdoor_write(at, node, 32);
    };
    const vp::PlatformResult bad = vp::run_platform(s, hw::HwConfig{}, &tc, nullptr, nullptr, corrupt);
    EXPECT_GT(bad.traversal.mismatches, 0u);
    EXPECT_NE(bad.traversal.first_mismatch.find("brute force"), std::string::npos);
    const vp::PlatformResult good = vp::run_platform(s, hw::HwConfig{}, &tc);
    EXPECT_EQ(good.traversal.mismatches, 0u) << good.traversal.first_mismatch;
}

TEST(Platform, TraversalTrafficIsNotCountedAsBuildTraffic) {
    const scenes::Scene s = scenes::load_scene("scan-100k");
    const auto tc = rays(8, 64, 4);
    const vp::PlatformResult with = vp::run_platform(s, hw::HwConfig{}, &tc);
    const vp::PlatformResult without = vp::run_platform(s, hw::HwConfig{}, nullptr);
    EXPECT_EQ(with.build.report.bytes_read, without.build.report.bytes_read);
    EXPECT_EQ(with.build.report.cycles, without.build.report.cycles);
    EXPECT_FALSE(without.traversed);
    EXPECT_GT(with.traversal.end_cycle, with.build.report.cycles);
}

TEST(Platform, HostUploadsTheSceneOverTlm) {
    const scenes::Scene s = scenes::load_scene("scan-100k");
    const vp::PlatformResult r = vp::run_platform(s, hw::HwConfig{}, nullptr);
    EXPECT_EQ(r.host_bytes_written, s.triangle_count() * 24u);              // 24-byte records
    EXPECT_GT(r.host_upload_cycles, s.triangle_count() * 24u / (2 * 24u));  // two channels at one word per cycle
    ASSERT_EQ(r.frame_cycles.size(), 1u);
    EXPECT_EQ(r.frame_cycles[0], r.build.report.cycles);
    // The host is listed apart with its writes; the builder's initiators add up to its totals.
    ASSERT_EQ(r.platform_initiators.size(), 2u);
    EXPECT_EQ(r.platform_initiators[0].name, "host");
    EXPECT_EQ(r.platform_initiators[0].bytes_written, r.host_bytes_written);
    ASSERT_EQ(r.build.report.initiators.size(), 2u * 2u + 1u);  // R = 2 pairs of two ports, the tree writer
    uint64_t builder = 0;
    for (const auto& i : r.build.report.initiators) {
        EXPECT_NE(i.name, "host");
        EXPECT_NE(i.name, "traversal_stub");
        builder += i.bytes_read + i.bytes_written;
    }
    EXPECT_EQ(builder, r.build.report.bytes_read + r.build.report.bytes_written);
}

// The traversal stub's DRAM traffic, counted by the channels over the whole
// run, is what the stub reports reading (it runs past the build's figures).
TEST(Platform, TraversalStubTrafficIsListedApartAndComplete) {
    const scenes::Scene s = scenes::load_scene("default");
    const auto tc = rays(8, 64, 8);
    const vp::PlatformResult r = vp::run_platform(s, hw::HwConfig{}, &tc);
    ASSERT_EQ(r.platform_initiators.size(), 2u);
    EXPECT_EQ(r.platform_initiators[1].name, "traversal_stub");
    EXPECT_GT(r.traversal.bytes_read, 0u);
    EXPECT_EQ(r.platform_initiators[1].bytes_read, r.traversal.bytes_read);
    EXPECT_EQ(r.platform_initiators[1].bytes_written, 0u);
}

// Frame k builds into the buffer of frame k-2, whose tree the traversal stub
// may still be reading: the host waits for it, so every frame's tree (each
// traced beside the next frame's build, the last after it) gives the hits of
// a single frame, every ray agrees with brute force, and every tree read back
// is the reference tree.
TEST(Platform, LaterFramesDoNotOverwriteTheTreeBeingTraversed) {
    const std::string lego = std::string(BVHSIM_SHARED_SCENES) + "/legocar_tinybvh.glb";
    const scenes::Scene s = fs::exists(lego) ? scenes::load_gltf(lego) : scenes::load_scene("default");
    hw::HwConfig cfg;
    const auto tc = rays(32, 1024, 1);
    const vp::PlatformResult one = vp::run_platform(s, cfg, &tc, nullptr, nullptr, {}, 1);
    ASSERT_EQ(one.traversal.mismatches, 0u) << one.traversal.first_mismatch;
    const auto prims = core::make_prim_refs(s.vertices, s.indices);
    const core::CanonicalTree want = core::canonical_form(core::build_reference(prims, cfg.subtree.build));
    for (unsigned frames : {3u, 5u}) {
        vp::FrameSource source;
        source.count = frames;
        unsigned trees = 0;
        source.on_tree = [&](unsigned frame, const core::Bvh& tree, const std::vector<core::PrimRef>&,
                             const scenes::Scene&) {
            EXPECT_EQ(frame, trees++);
            EXPECT_TRUE(core::canonical_form(tree) == want) << "frame " << frame;
        };
        const vp::PlatformResult r = vp::run_platform(s, cfg, &tc, nullptr, nullptr, {}, source);
        EXPECT_EQ(trees, frames);
        ASSERT_EQ(r.frame_cycles.size(), frames);
        ASSERT_EQ(r.frames.size(), frames);
        for (unsigned k = 0; k < frames; ++k) {
            const vp::TraversalReport& t = r.frames[k].traversal;
            const std::string at = std::to_string(frames) + " frames, frame " + std::to_string(k);
            EXPECT_EQ(t.checked, t.rays) << at;
            EXPECT_EQ(t.mismatches, 0u) << at << ": " << t.first_mismatch;
            EXPECT_EQ(t.hits, one.traversal.hits) << at;
            EXPECT_EQ(t.nodes_visited, one.traversal.nodes_visited) << at;
            EXPECT_GT(r.frames[k].bytes_written, 0u) << at;  // each frame writes its tree
            EXPECT_EQ(r.frames[k].bytes_read, r.frames[0].bytes_read) << at;
            EXPECT_EQ(r.frames[k].upload_bytes, r.host_bytes_written) << at;
            // Traced once the tree is there, beside the next frame's build, and
            // done before the frame two on overwrites it.
            EXPECT_GE(t.start_cycle, r.frames[k].done_cycle) << at;
            if (k + 1 < frames) {
                EXPECT_LT(t.start_cycle, r.frames[k + 1].done_cycle) << at;
            }
            if (k + 2 < frames) {
                EXPECT_LE(t.end_cycle, r.frames[k + 2].start_cycle) << at;
            }
        }
        EXPECT_EQ(r.traversal.hits, one.traversal.hits);
    }
}

// The build beside the traversal (frame 2) is a few percent slower than alone
// (frame 1): it shares the DRAM. At the detailed level the channels serve in
// simulated-time order (memory/time_order.h), so neither the builder's quantum
// nor the stub's changes a cycle of it. At the transaction level they serve in
// arrival order, and a stub running ahead would book the channel before the
// builder's requests of earlier cycles; while a build runs the stub syncs
// after every read, so its own quantum changes that build by little.
TEST(Platform, TheBuildBesideTheTraversalDoesNotDependOnAQuantum) {
    const std::string lego = std::string(BVHSIM_SHARED_SCENES) + "/legocar_tinybvh.glb";
    const scenes::Scene s = fs::exists(lego) ? scenes::load_gltf(lego) : scenes::load_scene("default");
    vp::FrameSource source;
    source.count = 2;
    const auto beside = [&](hw::Fidelity level, unsigned builder_quantum, unsigned stub_quantum) {
        vp::TraversalConfig tc = rays(32, 1024, 1);
        tc.quantum_cycles = stub_quantum;
        hw::HwConfig cfg;
        cfg.subtree.fidelity = level;
        cfg.quantum_cycles = builder_quantum;
        const vp::PlatformResult r = vp::run_platform(s, cfg, &tc, nullptr, nullptr, {}, source);
        EXPECT_EQ(r.frame_cycles.size(), 2u);
        return r.frame_cycles;
    };
    const std::vector<uint64_t> detailed = beside(hw::Fidelity::detailed, 128, 1);
    ASSERT_EQ(detailed.size(), 2u);
    EXPECT_GT(detailed[1], detailed[0]);  // it shares the DRAM
    EXPECT_LT(detailed[1], detailed[0] * 11 / 10);
    EXPECT_EQ(beside(hw::Fidelity::detailed, 1, 1), detailed);
    EXPECT_EQ(beside(hw::Fidelity::detailed, 1024, 512), detailed);
    const std::vector<uint64_t> tl = beside(hw::Fidelity::transaction, 128, 1);
    const std::vector<uint64_t> tl_ahead = beside(hw::Fidelity::transaction, 128, 512);
    ASSERT_EQ(tl_ahead.size(), 2u);
    EXPECT_LT(std::abs(double(tl_ahead[1]) - double(tl[1])), 0.01 * double(tl[1]));
    EXPECT_LT(std::abs(double(tl[1]) - double(detailed[1])), 0.02 * double(detailed[1]));
}

// The software walk (used for the refitted trees the platform never builds)
// counts what the stub counts for the same tree in DRAM.
TEST(Platform, SoftwareTraversalCountsWhatTheStubCounts) {
    const scenes::Scene s = scenes::load_scene("default");
    const auto tc = rays(16, 256, 1);
    const vp::PlatformResult r = vp::run_platform(s, hw::HwConfig{}, &tc);
    const vp::SoftwareTraversal sw = vp::trace_in_software(r.build.bvh, s.vertices, s.indices, tc);
    EXPECT_EQ(sw.rays, r.traversal.rays);
    EXPECT_EQ(sw.hits, r.traversal.hits);
    EXPECT_EQ(sw.nodes_visited, r.traversal.nodes_visited);
    EXPECT_EQ(sw.triangles_tested, r.traversal.triangles_tested);
}

// An animation on the platform: each frame uploads its own primitives, the
// tree of every frame is that frame's reference tree, and the traversal of
// each frame's tree (with that frame's triangles) agrees with brute force.
TEST(Platform, AnimatedFramesBuildEachFramesReferenceTree) {
    scenes::Scene s = scenes::load_scene("default");
    const auto moved = [&s](unsigned frame) {
        scenes::Scene f = s;
        // A shear that grows with the frame: the trees differ frame to frame.
        for (auto& v : f.vertices) v.x += 0.3f * float(frame) * v.y;
        return f;
    };
    hw::HwConfig cfg;
    const auto tc = rays(16, 256, 1);
    vp::FrameSource source;
    source.count = 4;
    source.scene = moved;
    std::vector<core::CanonicalTree> trees;
    source.on_tree = [&](unsigned frame, const core::Bvh& tree, const std::vector<core::PrimRef>& prims,
                         const scenes::Scene& geometry) {
        EXPECT_EQ(geometry.vertices.front(), moved(frame).vertices.front()) << "frame " << frame;
        const scenes::Scene f = moved(frame);
        const auto want = core::make_prim_refs(f.vertices, f.indices);
        ASSERT_EQ(prims.size(), want.size());
        EXPECT_TRUE(prims.front().box == want.front().box) << "frame " << frame << " was built from other primitives";
        EXPECT_TRUE(core::canonical_form(tree) == core::canonical_form(core::build_reference(want, cfg.subtree.build)))
            << "frame " << frame;
        trees.push_back(core::canonical_form(tree));
    };
    const vp::PlatformResult r = vp::run_platform(s, cfg, &tc, nullptr, nullptr, {}, source);
    ASSERT_EQ(trees.size(), 4u);
    EXPECT_FALSE(trees[0] == trees[3]);  // the geometry moved enough to change the tree
    for (unsigned k = 0; k < 4; ++k) {
        EXPECT_EQ(r.frames[k].traversal.mismatches, 0u)
            << "frame " << k << ": " << r.frames[k].traversal.first_mismatch;
        EXPECT_EQ(r.frames[k].traversal.checked, r.frames[k].traversal.rays);
    }
    EXPECT_TRUE(core::canonical_form(r.build.bvh) == trees[0]);
}

// A leaf of 4096 identical triangles: its IDs (16 KiB) are read in bursts the
// channel accepts (at most burst_words x bytes_per_cycle each).
TEST(Platform, TraversalReadsALargeLeafInLegalBursts) {
    const scenes::Scene s = scenes::load_scene("degenerate-identical");
    const auto tc = rays(8, 64, 1);
    hw::HwConfig cfg;
    vp::PlatformResult r;
    ASSERT_NO_THROW(r = vp::run_platform(s, cfg, &tc));
    ASSERT_TRUE(r.traversed);
    EXPECT_EQ(r.traversal.mismatches, 0u) << r.traversal.first_mismatch;
    EXPECT_GT(r.traversal.hits, 0u);
    const uint64_t burst = uint64_t(cfg.dram.burst_words) * cfg.dram.bytes_per_cycle;
    // Every visit of the leaf reads its 16 KiB of IDs in ceil(16384 / burst) reads.
    const uint64_t id_reads = r.traversal.reads - 1 - r.traversal.nodes_visited;  // 1: the header
    EXPECT_EQ(r.traversal.triangles_tested % s.triangle_count(), 0u);
    EXPECT_EQ(id_reads,
              r.traversal.triangles_tested / s.triangle_count() * ((4 * s.triangle_count() + burst - 1) / burst));
}

TEST(Platform, TraversalBesideTheNextBuildContendsForDram) {
    const scenes::Scene s = scenes::load_scene("cloth");
    const auto tc = rays(32, 4096, 64);
    const vp::PlatformResult alone = vp::run_platform(s, hw::HwConfig{}, nullptr, nullptr, nullptr, {}, 2);
    const vp::PlatformResult shared = vp::run_platform(s, hw::HwConfig{}, &tc, nullptr, nullptr, {}, 2);
    ASSERT_EQ(alone.frame_cycles.size(), 2u);
    ASSERT_EQ(shared.frame_cycles.size(), 2u);
    EXPECT_EQ(alone.frame_cycles[0], shared.frame_cycles[0]);  // nothing else runs during frame 0
    EXPECT_GT(shared.frame_cycles[1], alone.frame_cycles[1]);  // frame 1 shares the tree channel with the traversal
    EXPECT_EQ(shared.traversal.mismatches, 0u) << shared.traversal.first_mismatch;
}

// The platform's two double-buffered trees beside the scene in the tree
// channel: a channel of exactly what they need builds, one byte less is
// refused with the need named (issue 10, item 4).
TEST(Platform, TwoTreesFitTheTreeChannelToTheByte) {
    const scenes::Scene scene = scenes::load_scene("random-soup");
    hw::HwConfig cfg;
    cfg.subtree.fidelity = hw::Fidelity::transaction;
    cfg.dram.size_bytes = 1 << 20;  // holds the scene and one tree, not two
    std::string msg;
    try {
        vp::run_platform(scene, cfg, nullptr);
    } catch (const std::invalid_argument& e) {
        msg = e.what();
    }
    const std::string key = "the scene and two trees need ";
    ASSERT_NE(msg.find(key), std::string::npos) << msg;
    const uint64_t need = std::stoull(msg.substr(msg.find(key) + key.size()));
    EXPECT_NE(msg.find("dram.size_bytes is 1048576"), std::string::npos) << msg;
    cfg.dram.size_bytes = need - 1;
    EXPECT_THROW(vp::run_platform(scene, cfg, nullptr), std::invalid_argument);
    cfg.dram.size_bytes = need;
    const vp::PlatformResult r = vp::run_platform(scene, cfg, nullptr);
    EXPECT_EQ(core::canonical_form(r.build.bvh),
              core::canonical_form(
                  core::build_reference(core::make_prim_refs(scene.vertices, scene.indices), core::BuildParams{})));
}
