// The energy model (models/cost/energy_model): operations per SAH evaluation
// counted by hand, SRAM access energies, and its sums.
#include "cost/energy_model.h"
#include "fp_cores_check.h"

#include <gtest/gtest.h>

using namespace bvh::cost;
using bvh::test::expect_cores;

// One evaluation at P = 4, B = 16, counted by hand: per axis 30 sweep steps
// (6 CMP, 3 SUB, 4 MUL, 2 ADD each), 15 side sums (ADD) and 15 minimum
// compares, 48 merge unions (6 CMP); two global compares.
TEST(EnergyModel, OperationsPerSahEvaluation) {
    expect_cores(ops_per_sah_evaluation(4, 16), 3 * (60 + 15), 3 * 90, 3 * 120, 0, 3 * (6 * (48 + 30) + 15) + 2);
    expect_cores(ops_per_sah_evaluation(1, 2), 3 * 5, 3 * 6, 3 * 8, 0, 3 * (6 * 2 + 1) + 2);
}

TEST(EnergyModel, SramAccessFromHorowitzScaledTo65nm) {
    const EnergyLibrary lib;
    EXPECT_NEAR(lib.sram_access_pj(8192, 64), 10.0 * lib.scale_45_to_65, 1e-9);
    EXPECT_NEAR(lib.sram_access_pj(1 << 20, 64), 100.0 * lib.scale_45_to_65, 0.1);
    EXPECT_NEAR(lib.sram_access_pj(32768, 64) / lib.scale_45_to_65, 20.0, 0.8);
    EXPECT_NEAR(lib.sram_access_pj(55296, 216), 180.2, 0.1);
    EXPECT_NEAR(lib.fp_pj(FpClass::mul), 3.7 * 2.1578, 1e-3);
}

TEST(EnergyModel, SumsLinearlyAndDividesByTimeAndTriangles) {
    const Instantiation in;
    const DramRank r = dram_rank_for(24, 2.0);
    ActivityCounts c;
    c.pu_prims = 1500;
    c.pu_partitioned = 1000;
    c.pu_jobs = 10;
    c.binning_prims = 3000;
    c.sah_prims = 1000;
    c.sah_evaluations = 5;
    c.buffer_reads = 1000;
    c.buffer_writes = 1200;
    c.dram = {estimate_dram_commands(28000, 0, 2000, r), estimate_dram_commands(0, 3200, 2000, r)};
    c.cycles = 2000;
    c.primitives = 250;
    const EnergyBreakdown a = energy_of(c, in, 31.88, r);
    EXPECT_TRUE(a.dram_estimated);
    EXPECT_NEAR(a.buffers_nj, 2200 * 180.2e-3, 0.3);
    EXPECT_NEAR(a.seconds, 4e-6, 1e-15);
    EXPECT_NEAR(a.leakage_nj, 0.015 * 31.88 * 4e-6 * 1e9, 1e-6);
    EXPECT_NEAR(a.total_nj, a.fp_nj_total + a.buffers_nj + a.dram.total_nj() + a.leakage_nj, 1e-9);
    EXPECT_NEAR(a.average_power_w, a.total_nj * 1e-9 / 4e-6, 1e-12);
    EXPECT_NEAR(a.nj_per_triangle, a.total_nj / 250, 1e-12);
    double sum = 0;
    for (double x : a.fp_nj) sum += x;
    EXPECT_NEAR(sum, a.fp_nj_total, 1e-9);
    EXPECT_EQ(a.ops[FpClass::add], 1000 + 3000 + 5 * ops_per_sah_evaluation(4, 16)[FpClass::add]);
    EXPECT_EQ(a.ops[FpClass::inv], 10 + 30u);
    EXPECT_EQ(a.ops[FpClass::cmp], 18 * 1000 + 5 * ops_per_sah_evaluation(4, 16)[FpClass::cmp]);
    // Twice the work doubles the operations' energy.
    ActivityCounts d = c;
    d.pu_partitioned *= 2, d.pu_jobs *= 2, d.binning_prims *= 2, d.sah_prims *= 2, d.sah_evaluations *= 2;
    EXPECT_NEAR(energy_of(d, in, 31.88, r).fp_nj_total, 2 * a.fp_nj_total, 1e-9);
    // Off-chip bytes cost more than on-chip ones, by more than an order of magnitude.
    EXPECT_GT(a.dram_pj_per_byte_dynamic, 10 * a.buffer_pj_per_byte);
}

// Idle channels draw background power and refresh too: `all` charges every
// channel, `used` only those the build read or wrote; the background is apart.
TEST(EnergyModel, DramChannelsAllOrOnlyThoseTheBuildUsed) {
    const Instantiation in;
    const DramRank r = dram_rank_for(24, 2.0);
    ActivityCounts c;
    c.cycles = 20000;
    c.primitives = 10;
    const DramCommandCounts busy = estimate_dram_commands(96000, 48000, 20000, r);
    const DramCommandCounts idle = estimate_dram_commands(0, 0, 20000, r);
    c.dram = {busy, idle, busy, idle};
    const EnergyBreakdown all = energy_of(c, in, 31.88, r);
    const EnergyBreakdown used = energy_of(c, in, 31.88, r, {}, DramChannels::used);
    EXPECT_EQ(all.dram_channels, DramChannels::all);
    EXPECT_EQ(used.dram_channels, DramChannels::used);
    EXPECT_EQ(all.dram_channels_priced, 4u);
    EXPECT_EQ(used.dram_channels_priced, 2u);
    EXPECT_EQ(all.dram_channels_used, 2u);
    EXPECT_EQ(used.dram_channels_used, 2u);
    EXPECT_EQ(all.dram_channels_total, 4u);
    const DramEnergy one_idle = dram_energy(idle, r);
    EXPECT_GT(one_idle.background_nj, 0.0);
    EXPECT_NEAR(all.dram.background_nj, 2 * used.dram.background_nj, 1e-9);
    EXPECT_NEAR(all.total_nj - used.total_nj, 2 * one_idle.total_nj(), 1e-9);
    EXPECT_NEAR(all.dram.dynamic_nj(), used.dram.dynamic_nj(), 1e-9);  // the accesses are the same
    EXPECT_NEAR(all.total_without_dram_background_nj(), all.total_nj - all.dram.background_nj, 1e-12);
    EXPECT_NEAR(all.total_without_dram_background_nj() - used.total_without_dram_background_nj(),
                2 * one_idle.refresh_nj, 1e-9);
}

// The other pricing of a build from the first (cost::priced_dram) is a run of
// the whole model with those channels, to the bit, both ways: what the DRAM
// sets starts again (an idle channel's estimated commands, priced by `all`
// only, leave `used` unestimated), the logic's figures stay.
TEST(EnergyModel, RepricingTheDramIsARunWithThoseChannels) {
    const Instantiation in;
    const DramRank r = dram_rank_for(24, 2.0);
    ActivityCounts c;
    c.cycles = 20000;
    c.primitives = 10;
    c.buffer_reads = 700;
    c.pu_jobs = 5;
    DramCommandCounts busy = estimate_dram_commands(96000, 48000, 20000, r);
    busy.estimated = false;
    busy.bytes_read = 96000;
    DramCommandCounts idle = estimate_dram_commands(0, 0, 20000, r);
    idle.estimated = true;
    c.dram = {busy, idle, busy, idle};
    auto expect_same = [](const EnergyBreakdown& a, const EnergyBreakdown& b) {
        EXPECT_EQ(a.dram_channels, b.dram_channels);
        EXPECT_EQ(a.dram_channels_priced, b.dram_channels_priced);
        EXPECT_EQ(a.dram_channels_used, b.dram_channels_used);
        EXPECT_EQ(a.dram_channels_total, b.dram_channels_total);
        EXPECT_EQ(a.dram_estimated, b.dram_estimated);
        EXPECT_EQ(a.dram.total_nj(), b.dram.total_nj());
        EXPECT_EQ(a.dram.background_nj, b.dram.background_nj);
        EXPECT_EQ(a.total_nj, b.total_nj);
        EXPECT_EQ(a.fp_nj_total, b.fp_nj_total);
        EXPECT_EQ(a.buffers_nj, b.buffers_nj);
        EXPECT_EQ(a.leakage_nj, b.leakage_nj);
        EXPECT_EQ(a.average_power_w, b.average_power_w);
        EXPECT_EQ(a.nj_per_triangle, b.nj_per_triangle);
        EXPECT_EQ(a.dram_pj_per_byte, b.dram_pj_per_byte);
        EXPECT_EQ(a.dram_pj_per_byte_dynamic, b.dram_pj_per_byte_dynamic);
        EXPECT_EQ(a.units.size(), b.units.size());
    };
    const EnergyBreakdown all = energy_of(c, in, 31.88, r);
    const EnergyBreakdown used = energy_of(c, in, 31.88, r, {}, DramChannels::used);
    ASSERT_TRUE(all.dram_estimated);
    ASSERT_FALSE(used.dram_estimated);
    ASSERT_NE(all.total_nj, used.total_nj);
    expect_same(priced_dram(all, c, r, DramChannels::used), used);
    expect_same(priced_dram(used, c, r, DramChannels::all), all);
    expect_same(priced_dram(all, c, r, DramChannels::all), all);
}
