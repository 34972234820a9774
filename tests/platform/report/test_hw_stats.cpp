// The statistics' registry (report/hw_stats.h, from results/hw_report_stats.def)
// is what a level's JSON and the "hardware_statistics" block hold: every
// statistic at its path with its value, each path described once, and the
// estimate level's unit-read statistics null.
#include "core/prim_ref.h"
#include "estimate/hw_estimate.h"
#include "harness/hw_run.h"
#include "report/hw_report.h"
#include "report/hw_stats.h"
#include "scenes/builtin_scenes.h"

#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>

using namespace bvh;

namespace {
nlohmann::json at(const nlohmann::json& j, std::string path) {
    for (char& c : path)
        if (c == '.') c = '/';
    return j.at(nlohmann::json::json_pointer("/" + path));
}

hw::HwResult few_prims(hw::Fidelity f) {
    const scenes::Scene scene = scenes::load_scene("few-prims");
    hw::HwConfig cfg;
    cfg.subtree.fidelity = f;
    return hw::run_hw(core::make_prim_refs(scene.vertices, scene.indices), cfg);
}
}  // namespace

TEST(HwStats, EveryStatisticIsInTheJsonAtItsPathWithItsValue) {
    const hw::HwReport r = few_prims(hw::Fidelity::transaction).report;
    ASSERT_GT(r.tree_writes, 0u);
    const nlohmann::json level = report::hw_json({r})[0];
    const nlohmann::json described = report::hw_stats_json();
    std::set<std::string> paths;
    for (const auto& s : report::hw_stats()) {
        if (!*s.path) continue;
        EXPECT_TRUE(paths.insert(s.path).second) << s.path << ": two statistics at one path";
        EXPECT_EQ(at(level, s.path), s.get(r)) << s.path;
        ASSERT_TRUE(described.contains(s.path)) << s.path;
        EXPECT_FALSE(described[s.path]["unit"].get<std::string>().empty()) << s.path;
        EXPECT_FALSE(described[s.path]["description"].get<std::string>().empty()) << s.path;
    }
    EXPECT_EQ(described.size(), paths.size());
    EXPECT_EQ(at(level, "dram.tree_writes"), r.tree_writes);
    EXPECT_EQ(described["dram.tree_writes"]["source"], "unit");
    EXPECT_EQ(described["dram.tree_writes"]["kind"], "counter");
}

TEST(HwStats, TheSummaryListsAStatisticWhereTheTableSays) {
    const hw::HwReport r = few_prims(hw::Fidelity::transaction).report;
    std::ostringstream out;
    report::print_hw(out, {r});
    EXPECT_NE(out.str().find("tree writer         " + std::to_string(r.tree_writes) + " writes posted\n"),
              std::string::npos)
        << out.str();
    EXPECT_NE(out.str().find(std::to_string(r.upper_inner_nodes) + " nodes split, " + std::to_string(r.handoffs) +
                             " subtrees handed off"),
              std::string::npos)
        << out.str();
}

TEST(HwStats, TheEstimateLevelDoesNotEstimateWhatIsReadFromAUnit) {
    const scenes::Scene scene = scenes::load_scene("few-prims");
    const auto prims = core::make_prim_refs(scene.vertices, scene.indices);
    hw::HwResult detailed = few_prims(hw::Fidelity::detailed);
    hw::HwConfig cfg;
    cfg.subtree.fidelity = hw::Fidelity::estimate;
    const hw::HwReport e = hw::estimate_hw(prims, detailed.bvh, cfg);
    const nlohmann::json level = report::hw_json({e})[0];
    for (const auto& s : report::hw_stats()) {
        if (s.from_unit && *s.path) {
            EXPECT_TRUE(at(level, s.path).is_null()) << s.path;
        }
    }
    EXPECT_TRUE(at(level, "dram.tree_writes").is_null());
}
