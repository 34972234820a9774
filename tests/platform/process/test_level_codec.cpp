// A level's outcome survives the trip from a child process: the report gives
// the same JSON (every figure the command prints or writes, its cost model
// included), the tree is the same, and bytes cut short are refused.
#include "core/prim_ref.h"
#include "harness/hw_run.h"
#include "process/level_codec.h"
#include "report/hw_report.h"
#include "scenes/builtin_scenes.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace bvh;

TEST(LevelCodec, AReportAndItsTreeComeBackTheSame) {
    const scenes::Scene scene = scenes::load_scene("random-soup");
    hw::HwConfig cfg;
    cfg.subtree.fidelity = hw::Fidelity::detailed;
    cfg.handoff_threshold = 512;  // several subtrees: every per-builder vector has entries
    process::LevelOutcome out;
    out.build = hw::run_hw(core::make_prim_refs(scene.vertices, scene.indices), cfg);
    ASSERT_GT(out.build.report.handoffs, 1u);
    ASSERT_FALSE(out.build.report.limiters.empty());
    out.build.report.dram_channels_priced = cost::DramChannels::used;  // not the default: it must come back

    const process::LevelOutcome back = process::decode_level(process::encode_level(out));
    EXPECT_EQ(back.exit_code, 0);
    EXPECT_EQ(report::hw_json({back.build.report}).dump(), report::hw_json({out.build.report}).dump());
    EXPECT_EQ(back.build.report.dram_channels_priced, cost::DramChannels::used);
    EXPECT_EQ(back.build.report.nodes, out.build.report.nodes);
    EXPECT_EQ(back.build.report.leaves, out.build.report.leaves);
    ASSERT_GT(out.build.report.tree_writes, 0u);  // a statistic read from a unit (results/hw_report_stats.def)
    EXPECT_EQ(back.build.report.tree_writes, out.build.report.tree_writes);
    EXPECT_EQ(back.build.report.activity.dram.size(), out.build.report.activity.dram.size());
    EXPECT_EQ(back.build.bvh.root, out.build.bvh.root);
    ASSERT_EQ(back.build.bvh.nodes.size(), out.build.bvh.nodes.size());
    EXPECT_EQ(back.build.bvh.prim_ids, out.build.bvh.prim_ids);
    for (std::size_t i = 0; i < out.build.bvh.nodes.size(); ++i) {
        const auto &a = back.build.bvh.nodes[i], &b = out.build.bvh.nodes[i];
        EXPECT_TRUE(a.left == b.left && a.right == b.right && a.first == b.first && a.count == b.count &&
                    a.box.lo == b.box.lo && a.box.hi == b.box.hi)
            << "node " << i;
    }
}

TEST(LevelCodec, AFailureComesBackWithItsCodeAndMessage) {
    process::LevelOutcome failed;
    failed.exit_code = 2;
    failed.error = "cloth: dram.size_bytes = 1024 (--config): too small";
    const process::LevelOutcome back = process::decode_level(process::encode_level(failed));
    EXPECT_EQ(back.exit_code, 2);
    EXPECT_EQ(back.error, failed.error);
}

TEST(LevelCodec, BytesCutShortOrTooLongAreRefused) {
    const scenes::Scene scene = scenes::load_scene("few-prims");
    process::LevelOutcome out;
    out.build = hw::run_hw(core::make_prim_refs(scene.vertices, scene.indices), hw::HwConfig{});
    const std::string bytes = process::encode_level(out);
    for (std::size_t cut : {std::size_t(1), std::size_t(7), bytes.size() / 2, bytes.size() - 1})
        EXPECT_THROW(process::decode_level(bytes.substr(0, cut)), std::runtime_error) << cut;
    EXPECT_THROW(process::decode_level(bytes + "x"), std::runtime_error);
}
