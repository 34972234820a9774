// The bin accumulators and the split sweep against plain definitions, bit for
// bit: on x86-64 they run in SSE2 registers, and any difference in operand
// order or arithmetic would change trees.
#include "core/bins.h"
#include "core/sah.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <vector>

using namespace bvh::core;
using bvh::test::box_prim;
using bvh::test::random_soup;

namespace {

std::vector<uint32_t> bits(const Aabb& b) {
    std::vector<uint32_t> out(6);
    const auto f = to_floats(b);
    std::memcpy(out.data(), f.data(), sizeof(float) * 6);
    return out;
}

// Boxes whose faces tie: -0 against +0, equal values, and a NaN face, where
// min/max operand order decides which value is kept.
std::vector<PrimRef> tie_prims() {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    return {box_prim(0, {0.0f, -0.0f, 1}, {0.0f, -0.0f, 2}), box_prim(1, {-0.0f, 0.0f, 1}, {-0.0f, 0.0f, 2}),
            box_prim(2, {0.0f, 0.0f, nan}, {nan, 0.0f, 2}), box_prim(3, {-0.0f, -0.0f, 1}, {0.0f, 0.0f, 3}),
            box_prim(4, {-1, -0.0f, 0.5f}, {-0.0f, 4, 2})};
}

}  // namespace

TEST(Bins, AddToBinIsExtendBitForBit) {
    for (const auto& prims : {tie_prims(), random_soup(200, 7)}) {
        Bin b;
        b.count = 5;
        Aabb want;
        for (const PrimRef& p : prims) {
            add_to_bin(b, p);
            want.extend(p.box);
            ASSERT_EQ(bits(b.box), bits(want));
        }
        EXPECT_EQ(b.count, 5u + prims.size());
    }
}

TEST(Bins, SummaryRunIsAddSummaryBitForBit) {
    for (const auto& prims : {tie_prims(), random_soup(300, 11)}) {
        BinSet run, one;
        run.add_summary_run(prims.data(), 2);  // two runs, as two tokens of one node
        run.add_summary_run(prims.data() + 2, static_cast<uint32_t>(prims.size() - 2));
        for (const PrimRef& p : prims) one.add_summary(p);
        EXPECT_EQ(bits(run.box), bits(one.box));
        EXPECT_EQ(bits(run.centre_bounds), bits(one.centre_bounds));
        EXPECT_EQ(run.count, one.count);
    }
}

TEST(Bins, AxisRunIsAddAxis) {
    const auto prims = random_soup(100, 3);
    std::vector<uint8_t> bin_of(prims.size());
    for (std::size_t k = 0; k < prims.size(); ++k) bin_of[k] = static_cast<uint8_t>(k * 7 % 16);
    BinSet run, one;
    run.add_axis_run(1, prims.data(), bin_of.data(), static_cast<uint32_t>(prims.size()));
    for (std::size_t k = 0; k < prims.size(); ++k) one.add_axis(1, prims[k], bin_of[k]);
    for (unsigned b = 0; b < 16; ++b) {
        EXPECT_EQ(bits(run.bin[1][b].box), bits(one.bin[1][b].box)) << b;
        EXPECT_EQ(run.bin[1][b].count, one.bin[1][b].count) << b;
        EXPECT_EQ(run.bin[0][b].count, 0u);
    }
}

// best_split against its definition written out the slow way: every boundary's
// two sides merged bin by bin, sah_cost, the first strict minimum.
TEST(Bins, BestSplitIsTheFirstMinimumOfSahCost) {
    BuildParams p;
    const float flat = 0.0f;
    int checked = 0, perimeters = 0;
    for (uint64_t seed = 1; seed <= 40; ++seed) {
        p.bins = 2 + static_cast<unsigned>(seed % 31);
        auto prims = random_soup(5 + seed * 3, seed, seed % 3 ? 0.05f : 0.5f);
        if (seed % 5 == 0)  // a plane: areas of flat boxes
            for (auto& r : prims) r.box.lo.z = r.box.hi.z = flat;
        if (seed % 10 == 0)  // a line: half perimeters
            for (auto& r : prims) r.box.lo.y = r.box.hi.y = flat;
        const BinMapping m = BinMapping::of_node(bounds_of(prims.data(), prims.size()), p.bins);
        const BinSet set = bin_prims(prims.data(), prims.size(), m);
        const SplitResult got = best_split(set, m, p);
        const SahScale scale = SahScale::of(set.box);
        perimeters += scale.perimeter;
        SplitResult want;
        for (int a = 0; a < 3; ++a) {
            if (!m.axis[a].valid) continue;
            for (unsigned j = 1; j < p.bins; ++j) {
                Aabb l, r;
                uint32_t lc = 0, rc = 0;
                for (unsigned b = 0; b < j; ++b) l.extend(set.bin[a][b].box), lc += set.bin[a][b].count;
                for (unsigned b = p.bins - 1; b >= j; --b) r.extend(set.bin[a][b].box), rc += set.bin[a][b].count;
                if (!lc || !rc) continue;
                const float c = sah_cost(p, scale, l, lc, r, rc);
                if (want.valid && !(c < want.cost)) continue;
                want = SplitResult{true, a, j, c, l, r, lc, rc, m.axis[a], false};
            }
        }
        ASSERT_EQ(got.valid, want.valid) << seed;
        if (!want.valid) continue;
        ++checked;
        uint32_t gc, wc;
        std::memcpy(&gc, &got.cost, 4);
        std::memcpy(&wc, &want.cost, 4);
        EXPECT_EQ(gc, wc) << seed;
        EXPECT_EQ(got.axis, want.axis) << seed;
        EXPECT_EQ(got.bin, want.bin) << seed;
        EXPECT_EQ(bits(got.left_box), bits(want.left_box)) << seed;
        EXPECT_EQ(bits(got.right_box), bits(want.right_box)) << seed;
        EXPECT_EQ(got.left_count, want.left_count) << seed;
        EXPECT_EQ(got.right_count, want.right_count) << seed;
    }
    EXPECT_EQ(checked, 40);
    EXPECT_EQ(perimeters, 4);
}
