// Trace dumps end to end: the files agree with the DRAM counters.
#include "harness/hw_builder.h"
#include "harness/hw_run.h"
#include "scenes/builtin_scenes.h"
#include "trace/trace_writer.h"
#include "vp/platform_top.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace bvh;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const char* name) {
    const fs::path d = fs::temp_directory_path() / (std::string("bvhsim_trace_") + name + std::to_string(::getpid()));
    fs::remove_all(d);
    return d;
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
    std::ifstream in(p);
    std::vector<std::vector<std::string>> rows;
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::stringstream ss(line);
        std::string c;
        while (std::getline(ss, c, ',')) cells.push_back(c);
        rows.push_back(cells);
    }
    return rows;
}

struct Traced {
    hw::HwConfig cfg;
    fs::path dir;
    hw::HwReport report;
    Traced(const char* name, uint64_t window) : dir(fresh_dir(name)) {
        cfg.handoff_threshold = 2048;  // the upper builder works several levels
        const scenes::Scene s = scenes::load_scene("scan-100k");
        auto prims = core::make_prim_refs(s.vertices, s.indices);
        prims.resize(20000);
        trace::TraceWriter t(dir.string(), hw::initiator_names(cfg), cfg.channels(), cfg.subtree.clock_period_ns,
                             window);
        report = hw::run_hw(prims, cfg, &t, &t).report;
        t.finish();
    }
    ~Traced() { fs::remove_all(dir); }
};

}  // namespace

TEST(Trace, TransactionCsvSumsToTheCounters) {
    Traced t("csv", 1000);
    std::vector<uint64_t> rd(t.cfg.channels(), 0), wr(t.cfg.channels(), 0);
    for (const auto& r : read_csv(t.dir / "transactions.csv")) {
        ASSERT_EQ(r.size(), 9u);
        (r[6] == "W" ? wr : rd)[std::stoul(r[4])] += std::stoull(r[8]);
    }
    for (unsigned c = 0; c < t.cfg.channels(); ++c) {
        EXPECT_EQ(rd[c], t.report.channels[c].bytes_read) << "channel " << c;
        EXPECT_EQ(wr[c], t.report.channels[c].bytes_written) << "channel " << c;
    }
}

TEST(Trace, WindowedSeriesIntegratesToTheSameBytesAndStaysUnderPeak) {
    const uint64_t window = 500;
    Traced t("bw", window);
    std::vector<uint64_t> rd(t.cfg.channels(), 0), wr(t.cfg.channels(), 0);
    const uint64_t peak = window * t.cfg.dram.bytes_per_cycle;
    for (const auto& r : read_csv(t.dir / "bandwidth.csv")) {
        ASSERT_EQ(r.size(), 7u);
        const unsigned c = std::stoul(r[2]);
        rd[c] += std::stoull(r[3]);
        wr[c] += std::stoull(r[4]);
        EXPECT_LE(std::stoull(r[3]) + std::stoull(r[4]), peak) << "window at cycle " << r[0] << ", channel " << c;
    }
    uint64_t total = 0;
    for (unsigned c = 0; c < t.cfg.channels(); ++c) {
        EXPECT_EQ(rd[c], t.report.channels[c].bytes_read);
        EXPECT_EQ(wr[c], t.report.channels[c].bytes_written);
        total += rd[c] + wr[c];
    }
    EXPECT_EQ(total, t.report.bytes_read + t.report.bytes_written);
}

TEST(Trace, ActivityIsATraceEventDocument) {
    Traced t("json", 1000);
    std::ifstream in(t.dir / "activity.json");
    const auto j = nlohmann::json::parse(in);
    ASSERT_TRUE(j["traceEvents"].is_array());
    std::size_t spans = 0, counters = 0, names = 0;
    for (const auto& e : j["traceEvents"]) {
        const std::string ph = e["ph"];
        spans += ph == "X";
        counters += ph == "C";
        names += ph == "M";
        if (ph == "X") {
            EXPECT_GE(e["dur"].get<double>(), 0.0);
        }
    }
    EXPECT_GT(spans, t.report.handoffs);  // at least a hand-off and a build per subtree
    EXPECT_GT(counters, 0u);
    EXPECT_GE(names, 2u + t.cfg.subtree_builders);
}

namespace {
nlohmann::json read_json(const fs::path& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in);
}
// A trace-event time (microseconds) in whole picoseconds.
int64_t picoseconds(const nlohmann::json& e, const char* key) { return std::llround(e[key].get<double>() * 1e6); }
}  // namespace

// Late in a long run six significant digits would round to 100 ns (50 cycles):
// timestamps must stay exact to the cycle however late they are.
TEST(Trace, TimestampsAreExactLateInALongRun) {
    const fs::path d = fresh_dir("exact");
    {
        trace::TraceWriter t(d.string(), {"host"}, 1, 2.0, 100);
        t.span("unit", "late", 123456789, 123456790);
        t.instant("unit", "mark", 987654321);
        t.finish();
    }
    const auto j = read_json(d / "activity.json");
    bool span = false, mark = false;
    for (const auto& e : j["traceEvents"]) {
        if (e["ph"] == "X") {
            span = true;
            EXPECT_EQ(picoseconds(e, "ts"), 123456789LL * 2000);
            EXPECT_EQ(picoseconds(e, "dur"), 2000);
        }
        if (e["ph"] == "i") {
            mark = true;
            EXPECT_EQ(e["name"], "mark");
            EXPECT_EQ(picoseconds(e, "ts"), 987654321LL * 2000);
        }
    }
    EXPECT_TRUE(span && mark);
    // transactions.csv is exact too (start_ns).
    fs::remove_all(d);
    {
        trace::TraceWriter t(d.string(), {"host"}, 1, 2.0, 100);
        t.record(mem::TransactionRecord{0, 123456789, 123456790, 0, 0, false, 0, 24});
        t.finish();
    }
    const auto rows = read_csv(d / "transactions.csv");
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0][3], "246913578.000");
    fs::remove_all(d);
}

// On the platform the trace names its processes and threads and marks the
// host's side: START and the interrupt of every frame, at the cycles the run
// reports, and the traversal's span.
TEST(Trace, PlatformTraceMarksTheFramesAndTheTraversal) {
    const fs::path d = fresh_dir("platform");
    scenes::Scene s = scenes::load_scene("scan-100k");
    s.indices.resize(3 * 6000);  // enough for a few levels, quick to build
    hw::HwConfig cfg;
    vp::TraversalConfig tc;
    tc.width = tc.height = 8;
    tc.random_rays = 64;
    vp::PlatformResult r;
    {
        trace::TraceWriter t(d.string(), vp::platform_initiators(cfg), cfg.channels(), cfg.subtree.clock_period_ns,
                             1000);
        r = vp::run_platform(s, cfg, &tc, &t, &t, {}, 2);
        t.finish();
    }
    ASSERT_EQ(r.frame_cycles.size(), 2u);
    ASSERT_TRUE(r.traversed);
    const int64_t ps = 2000;  // per cycle at 500 MHz
    std::map<std::string, int64_t> instants;
    std::map<std::string, std::string> processes;
    bool host_thread = false;
    std::size_t rays = 0;
    const nlohmann::json trace = read_json(d / "activity.json");
    for (const auto& e : trace["traceEvents"]) {
        if (e["ph"] == "i") instants[e["name"]] = picoseconds(e, "ts");
        if (e["ph"] == "M" && e["name"] == "process_name")
            processes[std::to_string(e["pid"].get<int>())] = e["args"]["name"];
        if (e["ph"] == "M" && e["name"] == "thread_name" && e["args"]["name"] == "host") host_thread = true;
        if (e["ph"] == "X" && e["name"] == "trace rays") {  // one span per frame's tree, in order
            ASSERT_LT(rays, r.frames.size());
            const vp::TraversalReport& t = r.frames[rays++].traversal;
            EXPECT_EQ(picoseconds(e, "ts"), int64_t(t.start_cycle) * ps);
            EXPECT_EQ(picoseconds(e, "ts") + picoseconds(e, "dur"), int64_t(t.end_cycle) * ps);
        }
    }
    EXPECT_EQ(processes.size(), 2u);
    EXPECT_TRUE(host_thread);
    EXPECT_EQ(rays, 2u);
    EXPECT_EQ(r.frames[0].traversal.start_cycle, r.traversal.start_cycle);
    ASSERT_EQ(instants.size(), 4u);
    EXPECT_EQ(instants["START frame 1"], int64_t(r.host_upload_cycles) * ps);
    for (int k = 1; k <= 2; ++k) {
        const std::string f = " frame " + std::to_string(k);
        EXPECT_EQ(instants["interrupt" + f] - instants["START" + f], int64_t(r.frame_cycles[k - 1]) * ps) << f;
    }
    EXPECT_GT(instants["START frame 2"], instants["interrupt frame 1"]);
    fs::remove_all(d);
}

TEST(Trace, UnfinishedTraceLeavesNothing) {
    const fs::path d = fresh_dir("abandon");
    {
        trace::TraceWriter t(d.string(), {"host"}, 2, 2.0, 100);
        t.record(mem::TransactionRecord{0, 0, 4, 0, 0, false, 0, 96});
    }
    EXPECT_TRUE(fs::is_empty(d));
    fs::remove_all(d);
}

TEST(Trace, UnwritableFolderIsNamed) {
    try {
        trace::TraceWriter t("/proc/bvhsim-no", {"host"}, 2, 2.0, 100);
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("/proc/bvhsim-no"), std::string::npos);
    }
}
