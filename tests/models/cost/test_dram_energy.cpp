// DRAM energy (models/cost/dram_energy): TN-41-01's per-command energies and
// the estimate from bytes, on hand-computed cases.
#include "cost/dram_energy.h"

#include <gtest/gtest.h>

using namespace bvh::cost;

// TN-41-01 with the MT41J64M16 -187E figures, worked by hand: six x16
// devices make a 96-bit beat (24 bytes per 500 MHz clock).
TEST(DramEnergy, Tn4101PerCommandEnergies) {
    const DramRank r = dram_rank_for(24, 2.0);
    EXPECT_EQ(r.devices, 6u);
    EXPECT_EQ(r.burst_bytes(), 96u);
    EXPECT_EQ(r.row_bytes(), 12288u);
    // ACT: (75 - (45 x 37.52 + 35 x 13.13) / 50.65) mA x 1.5 V x 50.65 ns = 2.4762 nJ per device.
    EXPECT_NEAR(activate_energy_nj(r), 6 * 2.4762, 6e-3);
    EXPECT_NEAR(read_burst_energy_nj(r), 6 * 0.095 * 1.5 * 8.0, 1e-9);   // (140 - 45) mA, 4 clocks of 2 ns
    EXPECT_NEAR(write_burst_energy_nj(r), 6 * 0.110 * 1.5 * 8.0, 1e-9);  // (155 - 45) mA
    EXPECT_NEAR(refresh_energy_nj(r), 6 * 0.115 * 1.5 * 110.7, 1e-9);    // (160 - 45) mA for tRFC
    EXPECT_NEAR(background_power_w(r), 6 * 0.045 * 1.5, 1e-12);
}

TEST(DramEnergy, EstimateFromBytesAndSum) {
    const DramRank r = dram_rank_for(24, 2.0);
    const DramCommandCounts c = estimate_dram_commands(960, 97, 10000, r);
    EXPECT_TRUE(c.estimated);
    EXPECT_EQ(c.read_bursts, 10u);
    EXPECT_EQ(c.write_bursts, 2u);  // 97 bytes take two bursts
    EXPECT_EQ(c.activates, 1u);
    EXPECT_EQ(c.refreshes, 2u);  // 20 us / 7.804 us
    const DramEnergy e = dram_energy(c, r);
    EXPECT_NEAR(e.read_nj, 10 * read_burst_energy_nj(r), 1e-9);
    EXPECT_NEAR(e.write_nj, 2 * write_burst_energy_nj(r), 1e-9);
    EXPECT_NEAR(e.background_nj, background_power_w(r) * 20000.0, 1e-6);
    EXPECT_NEAR(e.total_nj(), e.activate_nj + e.read_nj + e.write_nj + e.refresh_nj + e.background_nj, 1e-9);
    const DramCommandCounts t = estimate_random_reads(100, 3200, 0, r);
    EXPECT_EQ(t.activates, 100u);
    EXPECT_EQ(t.read_bursts, 100u);
}
