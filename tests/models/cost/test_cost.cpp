// The cost model (models/cost/): paper Tables 3 and 4 for the standard
// instantiation, how area scales with the parameters, TN-41-01's DRAM
// energies on hand-computed cases, the energy model's sums.
#include "cost/area_model.h"
#include "cost/dram_energy.h"
#include "cost/energy_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace bvh::cost;

namespace {

double round2(double x) { return std::round(x * 100.0) / 100.0; }

const UnitResources& unit(const BuilderResources& r, const std::string& name) {
    for (const auto& u : r.units)
        if (u.unit == name) return u;
    throw std::runtime_error("no unit " + name);
}

void expect_cores(const FpCores& c, uint64_t add, uint64_t sub, uint64_t mul, uint64_t inv, uint64_t cmp) {
    EXPECT_EQ(c[FpClass::add], add);
    EXPECT_EQ(c[FpClass::sub], sub);
    EXPECT_EQ(c[FpClass::mul], mul);
    EXPECT_EQ(c[FpClass::inv], inv);
    EXPECT_EQ(c[FpClass::cmp], cmp);
}

}  // namespace

// Table 3: per unit, units used, totals.
TEST(AreaModel, Table3ForTheStandardInstantiation) {
    const BuilderResources r = subtree_builder_resources(Instantiation{});
    const auto& pu = unit(r, "partitioning_unit");
    const auto& bu = unit(r, "binning_units");
    const auto& sah = unit(r, "sah_calculator");
    EXPECT_EQ(pu.count, 4u);
    EXPECT_EQ(bu.count, 4u);
    EXPECT_EQ(sah.count, 16u);
    expect_cores(pu.cores_each, 1, 3, 2, 1, 0);
    expect_cores(bu.cores_each, 3, 9, 6, 3, 0);
    expect_cores(sah.cores_each, 9, 9, 12, 0, 144);
    EXPECT_EQ(pu.register_bytes_each, 80u * 1024);
    EXPECT_EQ(bu.register_bytes_each, 4u * 1024);
    EXPECT_EQ(sah.register_bytes_each, 9u * 1024);
    expect_cores(r.total_cores(), 160, 192, 224, 16, 2304);
    EXPECT_EQ(r.register_bytes(), 480u * 1024);
    EXPECT_EQ(r.buffers, 8u);
    EXPECT_EQ(r.buffer_bytes_each, 55296u);  // the paper's CACTI cache size
}

// Table 4 row by row as printed (two decimals), and the total 31.88
// (unrounded 31.882, paper_figures.json rounding_note).
TEST(AreaModel, Table4ForTheStandardInstantiation) {
    const AreaBreakdown a = area_of(subtree_builder_resources(Instantiation{}));
    EXPECT_EQ(round2(a.fp_mm2[0]), 0.48);
    EXPECT_EQ(round2(a.fp_mm2[1]), 0.58);
    EXPECT_EQ(round2(a.fp_mm2[2]), 2.24);
    EXPECT_EQ(round2(a.fp_mm2[3]), 1.76);
    EXPECT_EQ(round2(a.fp_mm2[4]), 1.66);
    EXPECT_DOUBLE_EQ(a.register_files, 120.0);
    EXPECT_EQ(round2(a.registers_mm2), 2.28);
    EXPECT_EQ(a.buffers, 8u);
    EXPECT_EQ(round2(a.buffers_mm2), 7.52);
    EXPECT_EQ(round2(a.control_mm2), 2.35);
    EXPECT_EQ(round2(a.wiring_mm2), 13.02);
    EXPECT_EQ(round2(a.total_mm2), 31.88);
    EXPECT_NEAR(a.fp_total_mm2, 6.71488, 1e-9);
    EXPECT_NEAR(a.total_mm2, 31.882, 5e-4);
}

// The upper builder, "about another 5mm2" (§4.5) for R = 2: ours from its units.
TEST(AreaModel, UpperBuilderNearThePapersFive) {
    const InstantiationArea a = instantiation_area(Instantiation{});
    const BuilderResources u = upper_builder_resources(Instantiation{});
    EXPECT_EQ(unit(u, "partitioning_unit").count, 2u);
    EXPECT_EQ(unit(u, "binning_units").count, 2u);
    EXPECT_EQ(unit(u, "sah_calculator").count, 2u);
    EXPECT_EQ(u.buffers, 0u);
    EXPECT_GT(a.upper_builder.total_mm2, 3.0);
    EXPECT_LT(a.upper_builder.total_mm2, 6.0);
    EXPECT_DOUBLE_EQ(a.total_mm2, 2 * a.subtree_builder.total_mm2 + a.upper_builder.total_mm2);
}

TEST(AreaModel, DoublingPDoublesThePartitioningSideAndTheBuffers) {
    Instantiation in;
    const BuilderResources a = subtree_builder_resources(in);
    in.partitioning_units = 8;
    const BuilderResources b = subtree_builder_resources(in);
    EXPECT_EQ(unit(b, "partitioning_unit").count, 2 * unit(a, "partitioning_unit").count);
    EXPECT_EQ(unit(b, "binning_units").count, 2 * unit(a, "binning_units").count);
    EXPECT_EQ(b.buffers, 2 * a.buffers);
    // The SAH calculators listen to twice the blocks: twice the comparators,
    // the same evaluator arithmetic, the same number of calculators.
    EXPECT_EQ(unit(b, "sah_calculator").count, unit(a, "sah_calculator").count);
    EXPECT_EQ(unit(b, "sah_calculator").cores_each[FpClass::cmp], 2 * unit(a, "sah_calculator").cores_each[FpClass::cmp]);
    EXPECT_EQ(unit(b, "sah_calculator").cores_each[FpClass::mul], unit(a, "sah_calculator").cores_each[FpClass::mul]);
    EXPECT_EQ(b.total_cores()[FpClass::inv], 2 * a.total_cores()[FpClass::inv]);
    EXPECT_EQ(b.total_cores()[FpClass::cmp], 2 * a.total_cores()[FpClass::cmp]);
    EXPECT_GT(area_of(b).total_mm2, area_of(a).total_mm2);
    EXPECT_LT(area_of(b).total_mm2, 2 * area_of(a).total_mm2);  // the SAH calculators' arithmetic stays
}

TEST(AreaModel, DoublingTDoublesTheSahCalculatorsAndThreadState) {
    Instantiation in;
    const BuilderResources a = subtree_builder_resources(in);
    in.threads = 16;
    const BuilderResources b = subtree_builder_resources(in);
    EXPECT_EQ(unit(b, "sah_calculator").count, 32u);
    EXPECT_EQ(unit(b, "partitioning_unit").register_bytes_each, 2 * unit(a, "partitioning_unit").register_bytes_each);
    EXPECT_EQ(unit(b, "partitioning_unit").cores_each.n, unit(a, "partitioning_unit").cores_each.n);
    EXPECT_EQ(b.buffers, a.buffers);
    EXPECT_EQ(b.total_cores()[FpClass::cmp], 2 * a.total_cores()[FpClass::cmp]);
}

TEST(AreaModel, BuffersLinearInBitsAndBinsOnlyInRegisters) {
    Instantiation in;
    const AreaBreakdown a = area_of(subtree_builder_resources(in));
    in.buffer_capacity = 4096;
    const AreaBreakdown b = area_of(subtree_builder_resources(in));
    EXPECT_DOUBLE_EQ(b.buffers_mm2, 2 * a.buffers_mm2);
    EXPECT_DOUBLE_EQ(b.fp_total_mm2, a.fp_total_mm2);
    in = Instantiation{};
    in.bins = 32;
    const BuilderResources c = subtree_builder_resources(in);
    EXPECT_EQ(c.total_cores().n, subtree_builder_resources(Instantiation{}).total_cores().n);
    EXPECT_EQ(unit(c, "sah_calculator").register_bytes_each, 2u * 9 * 1024);
}

TEST(AreaModel, SubtreeBuildersAndRamPairs) {
    Instantiation in;
    const InstantiationArea a = instantiation_area(in);
    in.subtree_builders = 4;
    const InstantiationArea b = instantiation_area(in);
    EXPECT_DOUBLE_EQ(b.total_mm2 - a.total_mm2, 2 * a.subtree_builder.total_mm2);
    in = Instantiation{};
    in.ram_pairs = 4;
    const InstantiationArea c = instantiation_area(in);
    EXPECT_DOUBLE_EQ(c.subtree_builder.total_mm2, a.subtree_builder.total_mm2);
    EXPECT_GT(c.upper_builder.total_mm2, a.upper_builder.total_mm2);
    EXPECT_EQ(upper_builder_resources(in).units[0].count, 4u);
}

TEST(AreaModel, RefusesAnImpossibleInstantiationNamingTheParameter) {
    Instantiation in;
    in.partitioning_units = 0;
    try {
        instantiation_area(in);
        FAIL() << "no error";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("partitioning_units = 0"), std::string::npos) << e.what();
    }
    in = Instantiation{};
    in.bins = 1;
    EXPECT_THROW(instantiation_area(in), std::invalid_argument);
}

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
    EXPECT_NEAR(refresh_energy_nj(r), 6 * 0.115 * 1.5 * 110.7, 1e-9);   // (160 - 45) mA for tRFC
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
