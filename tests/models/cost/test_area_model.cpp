// The area model (models/cost/area_model): paper Tables 3 and 4 for the
// standard instantiation, how the counts and the area scale with the
// parameters, the upper builder near the paper's 5 mm2.
#include "cost/area_model.h"
#include "fp_cores_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace bvh::cost;
using bvh::test::expect_cores;

namespace {

double round2(double x) { return std::round(x * 100.0) / 100.0; }

const UnitResources& unit(const BuilderResources& r, const std::string& name) {
    for (const auto& u : r.units)
        if (u.unit == name) return u;
    throw std::runtime_error("no unit " + name);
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
    EXPECT_EQ(unit(b, "sah_calculator").cores_each[FpClass::cmp],
              2 * unit(a, "sah_calculator").cores_each[FpClass::cmp]);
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

// The thread registers hold the wide stack: 10 KB per thread at the depth they
// were sized for, in proportion to the elements (depth + 1 with the context)
// at any other, rounded up; the upper builder's by its own stack.
TEST(AreaModel, ThreadRegistersFollowTheStackDepth) {
    EXPECT_EQ(partitioning_unit_register_bytes(8), 8 * 10240u);
    EXPECT_EQ(partitioning_unit_register_bytes(8, kStackDepthOf10KB), 8 * 10240u);
    EXPECT_EQ(partitioning_unit_register_bytes(1, 2 * kStackDepthOf10KB + 1), 2 * 10240u);
    EXPECT_EQ(partitioning_unit_register_bytes(1, 40), (41 * 10240u + 462) / 463);  // 907 bytes
    Instantiation in;
    const AreaBreakdown standard = area_of(subtree_builder_resources(in));
    const InstantiationArea whole = instantiation_area(in);
    in.stack_depth = 40;
    const AreaBreakdown shallow = area_of(subtree_builder_resources(in));
    EXPECT_LT(shallow.registers_mm2, standard.registers_mm2);
    EXPECT_DOUBLE_EQ(shallow.fp_total_mm2, standard.fp_total_mm2);
    EXPECT_DOUBLE_EQ(shallow.buffers_mm2, standard.buffers_mm2);
    EXPECT_EQ(unit(upper_builder_resources(in), "partitioning_unit").register_bytes_each, 10240u);
    in.upper_stack_depth = 40;
    EXPECT_EQ(unit(upper_builder_resources(in), "partitioning_unit").register_bytes_each, 907u);
    EXPECT_LT(instantiation_area(in).total_mm2, whole.total_mm2);
    in.stack_depth = 0;
    EXPECT_THROW(subtree_builder_resources(in), std::invalid_argument);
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
