// The report writers' fidelity rows and errors (report/fidelity_levels.h), as
// the subtree builder's and the whole builder's summaries and JSON write them.
#include "config/run_config.h"
#include "report/build_report.h"
#include "report/fidelity_levels.h"
#include "report/hw_report.h"
#include "report/hw_summary.h"

#include <gtest/gtest.h>

#include <set>
#include <sstream>

using namespace bvh;

namespace {

hw::SubtreeReport subtree_level(hw::Fidelity f, uint64_t cycles, double host_seconds) {
    hw::SubtreeReport r;
    r.config.fidelity = f;
    r.cycles = cycles;
    r.host_seconds = host_seconds;
    return r;
}

hw::HwReport hw_level(hw::Fidelity f, uint64_t cycles, double host_seconds) {
    hw::HwReport r;
    r.config.subtree.fidelity = f;
    r.cycles = cycles;
    r.host_seconds = host_seconds;
    return r;
}

}  // namespace

TEST(FidelityLevels, ErrorIsAgainstTheDetailedLevelWhereverItIs) {
    const std::vector<hw::SubtreeReport> levels = {subtree_level(hw::Fidelity::transaction, 1010, 0.1),
                                                   subtree_level(hw::Fidelity::detailed, 1000, 0.4)};
    EXPECT_EQ(report::detailed_level(levels), &levels[1]);
    ASSERT_TRUE(report::error_vs_detailed(levels[0], levels).has_value());
    EXPECT_DOUBLE_EQ(*report::error_vs_detailed(levels[0], levels), 1.0);
    EXPECT_FALSE(report::error_vs_detailed(levels[1], levels).has_value());
    // Faster than the detailed level: a negative error.
    const std::vector<hw::HwReport> hw = {hw_level(hw::Fidelity::detailed, 200, 1),
                                          hw_level(hw::Fidelity::transaction, 150, 1)};
    EXPECT_DOUBLE_EQ(*report::error_vs_detailed(hw[1], hw), -25.0);
}

TEST(FidelityLevels, NoDetailedLevelNoError) {
    const std::vector<hw::HwReport> one = {hw_level(hw::Fidelity::transaction, 100, 1)};
    EXPECT_EQ(report::detailed_level(one), nullptr);
    EXPECT_FALSE(report::error_vs_detailed(one[0], one).has_value());
    EXPECT_EQ(report::cycle_error_percent(5, 0), 0.0);  // a detailed run of no cycles
}

TEST(FidelityLevels, RowsAsTheSummaryPrintsThem) {
    const std::vector<hw::HwReport> levels = {hw_level(hw::Fidelity::transaction, 130769, 0.029),
                                              hw_level(hw::Fidelity::detailed, 129570, 0.098)};
    std::ostringstream out;
    out << std::fixed;  // as print_hw and print_subtree set it
    report::print_fidelity_rows(out, levels);
    EXPECT_EQ(out.str(),
              "  fidelity            transaction 130769 cycles, error +0.925 % vs detailed, host 0.0290 s\n"
              "                      detailed    129570 cycles, host 0.0980 s\n");
}

TEST(FidelityLevels, JsonHasTheErrorOnlyBesideTheDetailedLevel) {
    const std::vector<hw::SubtreeReport> levels = {subtree_level(hw::Fidelity::transaction, 1010, 0.1),
                                                   subtree_level(hw::Fidelity::detailed, 1000, 0.4)};
    const nlohmann::json j = report::subtree_json(levels);
    ASSERT_EQ(j.size(), 2u);
    EXPECT_EQ(j[0]["fidelity"], "transaction");
    EXPECT_DOUBLE_EQ(j[0]["error_percent_vs_detailed"].get<double>(), 1.0);
    EXPECT_EQ(j[1]["fidelity"], "detailed");
    EXPECT_FALSE(j[1].contains("error_percent_vs_detailed"));
    EXPECT_EQ(j[1]["cycles"], 1000u);
}

namespace {

std::set<std::string> keys_of(const nlohmann::json& j) {
    std::set<std::string> out;
    for (const auto& [k, v] : j.items()) out.insert(k);
    return out;
}

// The summary of one level, as the command prints it.
std::string summary_of(const hw::SubtreeReport& r) {
    std::ostringstream out;
    report::print_subtree(out, {r});
    return out.str();
}
std::string summary_of(const hw::HwReport& r) {
    std::ostringstream out;
    report::print_hw(out, {r});
    return out.str();
}
// Each of `counts` in the JSON block, with its value.
void expect_counts(const nlohmann::json& block, std::initializer_list<std::pair<const char*, uint64_t>> counts) {
    for (const auto& [key, value] : counts) EXPECT_EQ(block[key], value) << key;
}
// The summary of `r` holds `text` exactly as printed.
template <class Report>
void expect_in_summary(const Report& r, const std::string& text) {
    const std::string summary = summary_of(r);
    EXPECT_NE(summary.find(text), std::string::npos) << summary;
}

// A configuration unlike the default in every group the reports write.
config::RunConfig unusual_config() {
    config::RunConfig rc;
    rc.hw.ram_pairs = 3;
    rc.hw.subtree_builders = 5;
    rc.hw.handoff_threshold = 0;  // stands for the capacity
    rc.hw.quantum_cycles = 77;
    rc.hw.dram.model = mem::DramModel::simple;
    rc.hw.dram.ddr.cl = 13;
    rc.hw.dram.size_bytes = 123456789;
    rc.hw.subtree.partitioning_units = 6;
    rc.hw.subtree.threads = 3;
    rc.hw.subtree.clock_period_ns = 1.25;
    rc.hw.subtree.fifo_depth = 9;
    rc.hw.subtree.build.bins = 24;
    rc.hw.subtree.build.k_t = 0.5f;
    return rc;
}

}  // namespace

// The configuration blocks of the reports are written from run_config's field
// table: each key has the value --print-config (config::to_json) gives it, and
// each block has exactly the keys it had before the table was used (issue 14).
TEST(ReportConfig, HwBlockIsPrintConfigsValues) {
    const config::RunConfig rc = unusual_config();
    const nlohmann::json printed = config::to_json(rc);
    hw::HwReport r;
    r.config = rc.hw;
    const nlohmann::json block = report::hw_json({r})[0]["config"];
    EXPECT_EQ(keys_of(block),
              (std::set<std::string>{"ram_pairs", "subtree_builders", "handoff_threshold", "prim_record_bytes",
                                     "quantum_cycles", "read_ahead_bursts", "tree_channel", "dram", "subtree"}));
    EXPECT_EQ(block["dram"], printed["dram"]);
    EXPECT_EQ(keys_of(block["dram"]["ddr"]).size(), 19u);
    for (const auto& [k, v] : block.items()) {
        if (k == "dram" || k == "subtree" || k == "handoff_threshold") continue;
        EXPECT_EQ(v, printed["upper"][k]) << k;
    }
    // The threshold in effect: 0 is written as the subtree builders' capacity.
    EXPECT_EQ(printed["upper"]["handoff_threshold"], 0u);
    EXPECT_EQ(block["handoff_threshold"], rc.hw.subtree.capacity());
    EXPECT_EQ(keys_of(block["subtree"]),
              (std::set<std::string>{"partitioning_units", "threads", "buffer_capacity", "clock_period_ns"}));
    for (const auto& [k, v] : block["subtree"].items()) EXPECT_EQ(v, printed["subtree"][k]) << k;
    EXPECT_EQ(block["subtree"]["clock_period_ns"], 1.25);
}

TEST(ReportConfig, SubtreeBlockIsPrintConfigsValues) {
    const config::RunConfig rc = unusual_config();
    const nlohmann::json printed = config::to_json(rc);
    hw::SubtreeReport r;
    r.config = rc.hw.subtree;
    const nlohmann::json block = report::subtree_json({r})[0]["config"];
    EXPECT_EQ(keys_of(block),
              (std::set<std::string>{"partitioning_units", "threads", "buffer_capacity", "clock_period_ns",
                                     "buffer_latency_cycles", "binning_latency_cycles", "sah_eval_latency_cycles",
                                     "thread_switch_cycles", "load_prims_per_cycle", "fifo_depth"}));
    for (const auto& [k, v] : block.items()) EXPECT_EQ(v, printed["subtree"][k]) << k;
    EXPECT_EQ(block["fifo_depth"], 9u);
}

TEST(ReportConfig, BuildParamsArePrintConfigsBuildGroup) {
    const config::RunConfig rc = unusual_config();
    report::BuildReport b;
    b.params = rc.hw.subtree.build;
    const nlohmann::json params = b.to_json()["params"];
    EXPECT_EQ(params, config::to_json(rc)["build"]);
    EXPECT_EQ(keys_of(params), (std::set<std::string>{"bins", "max_leaf", "k_t", "k_i"}));
    EXPECT_EQ(params["bins"], 24u);
}

TEST(ReportConfig, GroupJsonRefusesWhatTheTableDoesNotHave) {
    const config::RunConfig rc;
    EXPECT_THROW(config::group_json(rc, "nonesuch"), std::logic_error);
    EXPECT_THROW(config::group_json(rc, "builder"), std::logic_error);  // a key, not a group
    EXPECT_THROW(config::group_json(rc, "upper", {"ram_pairs", "nonesuch"}), std::logic_error);
    EXPECT_EQ(config::group_json(rc, "upper", {"ram_pairs"}), (nlohmann::json{{"ram_pairs", 2u}}));
}

// The jobs row of the summary and the JSON's jobs block come from one table.
TEST(ReportStatistics, SubtreeJobsInTheSummaryAndTheJson) {
    hw::SubtreeReport r;
    r.jobs_partition = 5;
    r.jobs_leaf = 3;
    r.jobs_setup = 1;
    r.jobs_rebin = 2;
    const nlohmann::json j = report::subtree_json({r})[0];
    EXPECT_EQ(j["jobs"], (nlohmann::json{{"partition", 5u}, {"leaf", 3u}, {"setup", 1u}, {"rebin", 2u}}));
    for (const char* k : {"load_cycles", "setup_done_cycle", "sah_wait_cycles", "switch_cycles", "nodes", "leaves",
                          "oversize_leaves", "centre_fallbacks", "prim_visits", "tree_bytes"})
        EXPECT_EQ(j[k], 0u) << k;
    expect_in_summary(r, "  jobs                5 partition, 3 leaf, 1 setup, 2 re-bin\n");
}

// The threads row's counts and the JSON's threads block (the pops only there).
TEST(ReportStatistics, SubtreeThreadsInTheSummaryAndTheJson) {
    hw::SubtreeReport r;
    r.threads_spawned = 6;
    r.stack_pushes = 4;
    r.stack_pops = 3;
    r.max_stack_depth = 2;
    expect_in_summary(r, "; 6 spawned, 4 stack pushes (deepest 2)\n");
    const nlohmann::json threads = report::subtree_json({r})[0]["threads"];
    expect_counts(threads, {{"spawned", 6}, {"stack_pushes", 4}, {"stack_pops", 3}, {"max_stack_depth", 2}});
    EXPECT_EQ(threads.size(), 8u);
}

// The upper builder's row of the summary and the JSON's upper block come from
// the same tables: its work, then its stalls.
TEST(ReportStatistics, UpperBuilderWorkInTheSummaryAndTheJson) {
    hw::HwReport r;
    r.upper_inner_nodes = 7;
    r.handoffs = 8;
    r.upper_oversize_leaves = 1;
    expect_in_summary(r, "  upper builder       7 nodes split, 8 subtrees handed off, 1 oversize leaves; ");
    expect_counts(report::hw_json({r})[0]["upper"], {{"inner_nodes", 7}, {"handoffs", 8}, {"oversize_leaves", 1}});
}

TEST(ReportStatistics, UpperBuilderStallsInTheSummaryAndTheJson) {
    hw::HwReport r;
    r.upper_idle_wait_cycles = 30;
    r.upper_sah_wait_cycles = 40;
    r.upper_dram_stall_cycles = 50;
    expect_in_summary(r,
                      "; activity 0.0 %; stalls: 30 cycles for an idle subtree builder, 40 for splits, "
                      "50 unit-cycles for DRAM data\n");
    EXPECT_EQ(report::hw_json({r})[0]["upper"], (nlohmann::json{{"inner_nodes", 0u},
                                                                {"handoffs", 0u},
                                                                {"oversize_leaves", 0u},
                                                                {"centre_fallbacks", 0u},
                                                                {"idle_wait_cycles", 30u},
                                                                {"sah_wait_cycles", 40u},
                                                                {"dram_stall_cycles", 50u},
                                                                {"max_stack_depth", 0u},
                                                                {"activity", 0.0},
                                                                {"finish_cycle", 0u}}));
}

// How deep the stacks grew, against the depth configured, in the summary's
// upper and subtree builder rows and in the JSON.
TEST(ReportStatistics, DeepestStacksInTheSummaryAndTheJson) {
    hw::HwReport r;
    r.config.stack_depth = 40;
    r.config.subtree.stack_depth = 50;
    r.upper_max_stack_depth = 7;
    r.subtree_max_stack_depth = 11;
    r.subtrees_per_builder = {3};
    r.subtree_busy_cycles = {0};
    expect_in_summary(r, " oversize leaves; deepest stack 7 of 40; activity");
    expect_in_summary(r, "#0 3 subtrees (busy 0.0 %); deepest stack 11 of 50\n");
    const nlohmann::json j = report::hw_json({r})[0];
    EXPECT_EQ(j["upper"]["max_stack_depth"], 7u);
    EXPECT_EQ(j["subtree_builders"]["max_stack_depth"], 11u);
}

// The traversal block is written from one table of the report's figures: each
// key with its own value (the cycles are the pass's span), and no other key.
TEST(ReportStatistics, TraversalBlockHasEveryFigureOfTheReport) {
    vp::TraversalReport t;
    t.rays = 1, t.hits = 2, t.nodes_visited = 3, t.triangles_tested = 4, t.checked = 5, t.mismatches = 6;
    t.first_mismatch = "ray 7";
    t.bytes_read = 8, t.reads = 9, t.start_cycle = 10, t.end_cycle = 21, t.host_seconds = 0.5;
    EXPECT_EQ(report::traversal_json(t), (nlohmann::json{{"rays", 1u},
                                                         {"hits", 2u},
                                                         {"nodes_visited", 3u},
                                                         {"triangles_tested", 4u},
                                                         {"checked", 5u},
                                                         {"mismatches", 6u},
                                                         {"first_mismatch", "ray 7"},
                                                         {"bytes_read", 8u},
                                                         {"reads", 9u},
                                                         {"cycles", 11u},
                                                         {"host_seconds", 0.5}}));
}

// Over several frames the traversal figures are frame 1's tree's, but the
// platform's host time runs from frame 1's interrupt to the end of the run:
// the line and the block say which (issue 21 item 5: "host 27.39 s" for 61
// frames stood on frame 0's line as if it were that traversal's).
TEST(ReportStatistics, TraversalOfSeveralFramesSaysWhatItsHostTimeCovers) {
    vp::TraversalReport t;
    t.rays = 2048, t.hits = 612, t.nodes_visited = 4096, t.checked = 128, t.bytes_read = 1280000, t.reads = 41398;
    t.start_cycle = 10, t.end_cycle = 499068, t.host_seconds = 27.39;
    std::ostringstream one, many;
    report::print_traversal(one, t);
    report::print_traversal(many, t, 61);
    EXPECT_NE(one.str().find("traversal stub      2048 rays, 612 hits;"), std::string::npos) << one.str();
    EXPECT_NE(one.str().find("499058 cycles after the build; host 27.39 s\n"), std::string::npos) << one.str();
    EXPECT_NE(many.str().find("traversal stub      frame 1's tree: 2048 rays, 612 hits;"), std::string::npos)
        << many.str();
    EXPECT_NE(many.str().find("499058 cycles after the build; host 27.39 s for the rest of the run (every frame's "
                              "traversal, beside frames 2 to 61's builds)\n"),
              std::string::npos)
        << many.str();
    const nlohmann::json j = report::traversal_json(t, 61);
    EXPECT_EQ(j["frame"], 1);
    EXPECT_FALSE(j.contains("host_seconds"));
    EXPECT_EQ(j["host_seconds_rest_of_run"], 27.39);
    EXPECT_EQ(j["rays"], 2048u);
    EXPECT_EQ(report::traversal_json(t, 1)["host_seconds"], 27.39);
}

// The tree block: the tree's shape and cost, then the build's own counts.
TEST(ReportStatistics, TreeBlockHasTheShapeThenTheBuildsCounts) {
    report::BuildReport b;
    b.tree.nodes = 9, b.tree.inner_nodes = 4, b.tree.leaves = 5, b.tree.depth = 3, b.tree.max_leaf_size = 4;
    b.tree.mean_leaf_size = 2.5, b.tree.sah_cost = 12.25;
    b.stats.oversize_leaves = 1, b.stats.centre_fallbacks = 2, b.stats.prim_visits = 77;
    b.stats.inner_nodes = 100;  // the build's own node counts are not the tree block's
    EXPECT_EQ(b.to_json()["tree"], (nlohmann::json{{"nodes", 9u},
                                                   {"inner_nodes", 4u},
                                                   {"leaves", 5u},
                                                   {"depth", 3u},
                                                   {"max_leaf_size", 4u},
                                                   {"mean_leaf_size", 2.5},
                                                   {"sah_cost", 12.25},
                                                   {"oversize_leaves", 1u},
                                                   {"centre_fallbacks", 2u},
                                                   {"prim_visits", 77u}}));
}

// A channel's figures and its DDR commands, each key its own member's value.
TEST(ReportStatistics, ChannelBlockAndItsCommands) {
    hw::HwReport r;
    hw::ChannelTraffic ch;
    ch.bytes_read = 1, ch.bytes_written = 2, ch.busy_cycles = 3, ch.turnaround_cycles = 4, ch.transactions = 5;
    ch.dram_cycles = 6;
    ch.utilisation = 0.5;
    ch.commands.activates = 11, ch.commands.precharges = 12, ch.commands.read_bursts = 13;
    ch.commands.write_bursts = 14, ch.commands.refreshes = 15, ch.commands.row_hits = 16;
    ch.commands.row_misses = 17, ch.commands.row_conflicts = 18, ch.commands.refresh_stall_cycles = 19;
    ch.commands.queue_stall_cycles = 20;
    r.channels = {ch};
    EXPECT_EQ(report::hw_json({r})[0]["dram"]["channels"],
              (nlohmann::json::array({{{"bytes_read", 1u},
                                       {"bytes_written", 2u},
                                       {"busy_cycles", 3u},
                                       {"turnaround_cycles", 4u},
                                       {"transactions", 5u},
                                       {"dram_cycles", 6u},
                                       {"utilisation", 0.5},
                                       {"commands",
                                        {{"activates", 11u},
                                         {"precharges", 12u},
                                         {"read_bursts", 13u},
                                         {"write_bursts", 14u},
                                         {"refreshes", 15u},
                                         {"row_hits", 16u},
                                         {"row_misses", 17u},
                                         {"row_conflicts", 18u},
                                         {"refresh_stall_cycles", 19u},
                                         {"queue_stall_cycles", 20u}}}}})));
}

// The units' activity: one writer for the subtree builder's block and the whole
// builder's, the same row and the same JSON object.
TEST(ReportStatistics, UnitActivityInBothBuildersSummaryAndJson) {
    const std::vector<hw::UnitActivity> units = {{"partitioning_unit", 4, 100, 0.25}, {"binning_unit", 8, 50, 0.125}};
    const nlohmann::json want = {{"partitioning_unit", {{"instances", 4u}, {"busy_cycles", 100u}, {"activity", 0.25}}},
                                 {"binning_unit", {{"instances", 8u}, {"busy_cycles", 50u}, {"activity", 0.125}}}};
    hw::SubtreeReport s;
    s.units = units;
    hw::HwReport h;
    h.subtree_units = units;
    EXPECT_EQ(report::subtree_json({s})[0]["units"], want);
    EXPECT_EQ(report::hw_json({h})[0]["subtree_builders"]["units"], want);
    expect_in_summary(s, "  unit activity       partitioning_unit 25.0 %, binning_unit 12.5 %\n");
    expect_in_summary(h, "  unit activity       partitioning_unit 25.0 %, binning_unit 12.5 % (subtree builders)\n");
}

// The primitive buffers' row and the JSON's buffers block, from one table.
TEST(ReportStatistics, SubtreeBufferAccessesInTheSummaryAndTheJson) {
    hw::SubtreeReport r;
    r.buffer_reads = 12, r.buffer_writes = 34, r.max_port_accesses = 5;
    expect_in_summary(r, "  primitive buffers   12 reads, 34 writes (busiest port 5)\n");
    EXPECT_EQ(report::subtree_json({r})[0]["buffers"],
              (nlohmann::json{{"reads", 12u}, {"writes", 34u}, {"busiest_port", 5u}}));
}

// Every initiator's traffic, the builder's and the platform's others alike.
TEST(ReportStatistics, InitiatorsBlock) {
    EXPECT_EQ(report::initiators_json({{"host", 1, 2}, {"traversal", 3, 0}}),
              (nlohmann::json::array({{{"name", "host"}, {"bytes_read", 1u}, {"bytes_written", 2u}},
                                      {{"name", "traversal"}, {"bytes_read", 3u}, {"bytes_written", 0u}}})));
    EXPECT_EQ(report::initiators_json({}), nlohmann::json::array());
}
