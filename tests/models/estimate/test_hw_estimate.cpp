// The estimate level (estimate/hw_estimate.h) held to issue 24's bounds
// against the detailed level, run here on the same scene: cycles within
// +-10 %, DRAM bytes within +-5 % (and per channel), on three small scenes
// the fit did not see (it used the Dragon and the cloth only); the counts it
// takes from the tree exactly; its refusals.
#include "core/reference_builder.h"
#include "estimate/hw_estimate.h"
#include "harness/hw_run.h"
#include "sc_report_hook.h"
#include "scenes/builtin_scenes.h"
#include "scenes/gltf_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace bvh;

namespace {

std::vector<core::PrimRef> prims_of(const std::string& scene) {
    const bool file = scene.size() > 4 && scene.substr(scene.size() - 4) == ".glb";
    const scenes::Scene s =
        file ? scenes::load_gltf(std::string(BVHSIM_SHARED_SCENES) + "/" + scene) : scenes::load_scene(scene);
    return core::make_prim_refs(s.vertices, s.indices);
}

double percent(double x, double ref) { return 100.0 * (x - ref) / ref; }

struct Both {
    hw::HwReport estimate, detailed;
};

Both both(const std::string& scene, hw::HwConfig cfg = {}) {
    const auto prims = prims_of(scene);
    cfg.subtree.fidelity = hw::Fidelity::detailed;
    Both b;
    b.detailed = hw::run_hw(prims, cfg).report;
    const core::Bvh tree = core::build_reference(prims, cfg.subtree.build);
    b.estimate = hw::estimate_hw(prims, tree, cfg);
    return b;
}

void expect_within_bounds(const Both& b, const std::string& what) {
    const double cyc = percent(double(b.estimate.cycles), double(b.detailed.cycles));
    EXPECT_LE(std::abs(cyc), 10.0) << what << ": estimate " << b.estimate.cycles << " vs detailed " << b.detailed.cycles
                                   << " cycles";
    const double bytes = percent(double(b.estimate.bytes_read + b.estimate.bytes_written),
                                 double(b.detailed.bytes_read + b.detailed.bytes_written));
    EXPECT_LE(std::abs(bytes), 5.0) << what;
    ASSERT_EQ(b.estimate.channels.size(), b.detailed.channels.size());
    for (std::size_t c = 0; c < b.detailed.channels.size(); ++c) {
        const auto& e = b.estimate.channels[c];
        const auto& d = b.detailed.channels[c];
        if (d.bytes_read + d.bytes_written == 0) {
            EXPECT_EQ(e.bytes_read + e.bytes_written, 0u) << what << " channel " << c;
            continue;
        }
        EXPECT_LE(std::abs(percent(double(e.bytes_read + e.bytes_written), double(d.bytes_read + d.bytes_written))),
                  5.0)
            << what << " channel " << c;
    }
    // What it takes from the tree and the schedule: the same as the hardware's.
    EXPECT_EQ(b.estimate.nodes, b.detailed.nodes) << what;
    EXPECT_EQ(b.estimate.leaves, b.detailed.leaves) << what;
    EXPECT_EQ(b.estimate.upper_inner_nodes, b.detailed.upper_inner_nodes) << what;
    EXPECT_EQ(b.estimate.handoffs, b.detailed.handoffs) << what;
    EXPECT_EQ(b.estimate.tree_bytes, b.detailed.tree_bytes) << what;
    EXPECT_EQ(b.estimate.config.subtree.fidelity, hw::Fidelity::estimate);
    EXPECT_FALSE(b.estimate.not_estimated.empty());
    // The phases add up to the build, as collect_report's do.
    EXPECT_EQ(b.estimate.phase_upper_cycles + b.estimate.phase_parallel_cycles + b.estimate.phase_tail_cycles,
              b.estimate.cycles)
        << what;
}

}  // namespace

// Three held-out scenes of 5k to 20k triangles: one subtree (no upper
// builder), and two with an upper builder and both subtree builders.
TEST(HwEstimate, WithinBoundsOfTheDetailedLevelOnDefault) { expect_within_bounds(both("default"), "default"); }
TEST(HwEstimate, WithinBoundsOfTheDetailedLevelOnLegocar) {
    expect_within_bounds(both("legocar_tinybvh.glb"), "legocar");
}
TEST(HwEstimate, WithinBoundsOfTheDetailedLevelOnBigben) {
    expect_within_bounds(both("bigben_bvharticle.glb"), "bigben");
}

// Another instantiation (one RAM pair, one subtree builder, P 2, T 2): the
// schedule follows the parameters, not the standard instantiation's numbers.
TEST(HwEstimate, WithinBoundsOnASmallInstantiation) {
    hw::HwConfig cfg;
    cfg.ram_pairs = 1;
    cfg.subtree_builders = 1;
    cfg.subtree.partitioning_units = 2;
    cfg.subtree.threads = 2;
    expect_within_bounds(both("legocar_tinybvh.glb", cfg), "legocar R1 S1 P2 T2");
}

TEST(HwEstimate, RefusesATreeOfAnotherScene) {
    const auto prims = prims_of("default");
    const core::Bvh other = core::build_reference(prims_of("few-prims"), core::BuildParams{});
    EXPECT_THROW(hw::estimate_hw(prims, other, hw::HwConfig{}), std::invalid_argument);
    hw::HwConfig bad;
    bad.ram_pairs = 0;
    EXPECT_THROW(hw::estimate_hw(prims, core::build_reference(prims, core::BuildParams{}), bad), std::invalid_argument);
}
