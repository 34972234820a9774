// Trace dumps end to end: the files agree with the DRAM counters.
#include "scenes/builtin_scenes.h"
#include "trace/trace_writer.h"
#include "upper/hw_builder.h"
#include "upper/hw_run.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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
        trace::TraceWriter t(dir.string(), hw::initiator_names(cfg), cfg.channels(), cfg.subtree.clock_period_ns, window);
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
