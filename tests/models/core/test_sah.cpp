#include "core/bins.h"
#include "core/sah.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace bvh::core;
using bvh::test::box_prim;

TEST(Sah, UnitCubeHalvedByHand) {
    // SA(L)/SA(V) = (0.5+1+0.5)/3 = 2/3 for both halves: C = 1 + (2/3*2 + 2/3*2) = 11/3.
    const Aabb v{{0, 0, 0}, {1, 1, 1}};
    const Aabb l{{0, 0, 0}, {0.5f, 1, 1}}, r{{0.5f, 0, 0}, {1, 1, 1}};
    const BuildParams p;
    EXPECT_FLOAT_EQ(sah_cost(p, SahScale::of(v), l, 2, r, 2), 11.0f / 3.0f);
}

TEST(Sah, ConstantsEnterLinearly) {
    const Aabb v{{0, 0, 0}, {1, 1, 1}};
    const Aabb l{{0, 0, 0}, {0.5f, 1, 1}}, r{{0.5f, 0, 0}, {1, 1, 1}};
    BuildParams p;
    p.k_t = 2.0f;
    p.k_i = 3.0f;
    EXPECT_FLOAT_EQ(sah_cost(p, SahScale::of(v), l, 2, r, 2), 2.0f + 3.0f * 8.0f / 3.0f);
}

TEST(Sah, OverflowingSurfaceAreaGivesTheUnitScaleCost) {
    // SA of a 2e30 cube is 2.4e61, far above FLT_MAX; the cost must not notice.
    const float s = 0x1p100f;  // exact scaling
    const Aabb v{{0, 0, 0}, {1, 1, 1}}, l{{0, 0, 0}, {0.25f, 1, 1}}, r{{0.5f, 0, 0}, {1, 1, 1}};
    const Aabb vs{v.lo * s, v.hi * s}, ls{l.lo * s, l.hi * s}, rs{r.lo * s, r.hi * s};
    const BuildParams p;
    const float c = sah_cost(p, SahScale::of(v), l, 3, r, 5);
    const float cs = sah_cost(p, SahScale::of(vs), ls, 3, rs, 5);
    EXPECT_TRUE(std::isfinite(cs));
    EXPECT_EQ(c, cs);
}

TEST(Sah, LineUsesHalfPerimeters) {
    // Zero extent on y and z: C = 1 + (1/4 * 1 + 2/4 * 3) = 2.75.
    const Aabb v{{0, 0, 0}, {4, 0, 0}}, l{{0, 0, 0}, {1, 0, 0}}, r{{2, 0, 0}, {4, 0, 0}};
    const SahScale s = SahScale::of(v);
    EXPECT_TRUE(s.perimeter);
    EXPECT_FLOAT_EQ(sah_cost(BuildParams{}, s, l, 1, r, 3), 2.75f);
}

TEST(Sah, PlaneKeepsAreas) {
    const SahScale s = SahScale::of(Aabb{{0, 0, 0}, {4, 2, 0}});
    EXPECT_FALSE(s.perimeter);
    // Area of the plane 4x2 is 8; a 2x2 half has 4: ratio 1/2.
    EXPECT_FLOAT_EQ(sah_cost(BuildParams{}, s, Aabb{{0, 0, 0}, {2, 2, 0}}, 1, Aabb{{2, 0, 0}, {4, 2, 0}}, 1), 2.0f);
}

namespace {
// Four unit boxes along x at 0, 1, 6, 7 in a node [0, 8] x [0, 1] x [0, 1].
std::vector<PrimRef> four_boxes() {
    return {box_prim(0, {0, 0, 0}, {1, 1, 1}), box_prim(1, {1, 0, 0}, {2, 1, 1}), box_prim(2, {6, 0, 0}, {7, 1, 1}),
            box_prim(3, {7, 0, 0}, {8, 1, 1})};
}
}  // namespace

TEST(BestSplit, FourBoxesByHand) {
    const auto prims = four_boxes();
    const Aabb node = bounds_of(prims.data(), prims.size());
    const BinMapping m = BinMapping::of_node(node, 8);
    const BinSet bins = bin_prims(prims.data(), prims.size(), m);
    EXPECT_EQ(bins.bin[0][0].count, 1u);
    EXPECT_EQ(bins.bin[0][1].count, 1u);
    EXPECT_EQ(bins.bin[0][6].count, 1u);
    EXPECT_EQ(bins.bin[0][7].count, 1u);
    EXPECT_EQ(bins.bin[1][4].count, 4u);  // all centres at y = 0.5: bin 4 of 8
    const SplitResult s = best_split(bins, m, BuildParams{});
    ASSERT_TRUE(s.valid);
    // Boundaries 2..6 tie at C = 1 + (5*2 + 5*2)/17; the lowest boundary wins.
    EXPECT_EQ(s.axis, 0);
    EXPECT_EQ(s.bin, 2u);
    EXPECT_FLOAT_EQ(s.cost, 1.0f + 20.0f / 17.0f);
    EXPECT_EQ(s.left_count, 2u);
    EXPECT_EQ(s.right_count, 2u);
    EXPECT_EQ(s.left_box, (Aabb{{0, 0, 0}, {2, 1, 1}}));
    EXPECT_EQ(s.right_box, (Aabb{{6, 0, 0}, {8, 1, 1}}));
    for (const PrimRef& p : prims) EXPECT_EQ(s.goes_left(p, 8), p.id < 2);
}

TEST(BestSplit, NoSeparatingBoundaryIsInvalid) {
    // All centres at x = 8.x share bin 8 of 16 because one big box stretches the node.
    std::vector<PrimRef> prims{box_prim(0, {0, 0, 0}, {16, 16, 16})};
    for (uint32_t i = 1; i <= 5; ++i) {
        const float c = 8.0f + 0.1f * i;
        prims.push_back(box_prim(i, {c, c, c}, {c, c, c}));
    }
    const Aabb node = bounds_of(prims.data(), prims.size());
    const BinMapping m = BinMapping::of_node(node, 16);
    const BinSet bins = bin_prims(prims.data(), prims.size(), m);
    const SplitResult s = best_split(bins, m, BuildParams{});
    EXPECT_FALSE(s.valid);
    EXPECT_TRUE(needs_centre_fallback(s, bins));
    const BinMapping mc = BinMapping::of_centres(bins.centre_bounds, 16);
    const SplitResult f = best_split(bin_prims(prims.data(), prims.size(), mc), mc, BuildParams{});
    EXPECT_TRUE(f.valid);
}

TEST(BestSplit, MergedPartialBinsEqualOneBinning) {
    // What the SAH calculator's merge units do (Fig. 2 (2)): partial sets from
    // several binning units merge into exactly the single-pass result.
    const auto prims = bvh::test::random_soup(1000, 3);
    const Aabb node = bounds_of(prims.data(), prims.size());
    const BinMapping m = BinMapping::of_node(node, 16);
    const BinSet whole = bin_prims(prims.data(), prims.size(), m);
    BinSet merged;
    for (std::size_t part = 0; part < 4; ++part) merged.merge(bin_prims(prims.data() + 250 * part, 250, m), 16);
    for (int a = 0; a < 3; ++a)
        for (unsigned b = 0; b < 16; ++b) {
            EXPECT_EQ(whole.bin[a][b].count, merged.bin[a][b].count);
            EXPECT_EQ(whole.bin[a][b].box, merged.bin[a][b].box);
        }
    const SplitResult s1 = best_split(whole, m, BuildParams{}), s2 = best_split(merged, m, BuildParams{});
    EXPECT_EQ(s1.axis, s2.axis);
    EXPECT_EQ(s1.bin, s2.bin);
    EXPECT_EQ(s1.cost, s2.cost);
}
