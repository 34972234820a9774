// The report writers' fidelity rows and errors (report/fidelity_levels.h), as
// the subtree builder's and the whole builder's summaries and JSON write them.
#include "report/fidelity_levels.h"
#include "report/hw_report.h"
#include "report/hw_summary.h"

#include <gtest/gtest.h>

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
    const std::vector<hw::HwReport> hw = {hw_level(hw::Fidelity::detailed, 200, 1), hw_level(hw::Fidelity::transaction, 150, 1)};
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
