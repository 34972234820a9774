#include "core/bvh_validate.h"
#include "core/canonical_tree.h"
#include "core/reference_builder.h"
#include "core/sweep_builder.h"
#include "core/tree_metrics.h"
#include "test_util.h"

#include <gtest/gtest.h>

using namespace bvh::core;
using bvh::test::box_prim;

TEST(SweepBuilder, FindsSplitInsideABin) {
    // The sweep evaluates every position between sorted centres: {0,1} | {2},
    // then {0} | {1}; with two bins over [0, 8] binning sees 0.1 and 0.2 in one bin.
    std::vector<PrimRef> prims{box_prim(0, {0.0f, 0, 0}, {0.2f, 1, 1}), box_prim(1, {0.1f, 0, 0}, {0.3f, 1, 1}),
                               box_prim(2, {7.8f, 0, 0}, {8.0f, 1, 1})};
    BuildParams p;
    p.max_leaf = 1;
    p.bins = 2;
    const Bvh sweep = build_sweep(prims, p);
    EXPECT_TRUE(validate(sweep, prims, p).ok());
    const CanonicalTree t = canonical_form(sweep);
    ASSERT_EQ(t.size(), 5u);
    EXPECT_EQ(t[1].box, (Aabb{{0, 0, 0}, {0.3f, 1, 1}}));
    EXPECT_EQ(t[4].prims, std::vector<uint32_t>{2});
}

TEST(SweepBuilder, NeverWorseThanBinnedOnRandomSoup) {
    const auto prims = bvh::test::random_soup(4000, 21);
    const BuildParams p;
    const Bvh sweep = build_sweep(prims, p);
    const Bvh binned = build_reference(prims, p);
    EXPECT_TRUE(validate(sweep, prims, p).ok());
    const double cs = measure_tree(sweep, p).sah_cost, cb = measure_tree(binned, p).sah_cost;
    EXPECT_LE(cs, cb * 1.01) << "sweep " << cs << " binned " << cb;
    EXPECT_GT(cs, 0.0);
}

TEST(SweepBuilder, IdenticalBoxesAreHalvedNotPeeled) {
    std::vector<PrimRef> prims;
    for (uint32_t i = 0; i < 1024; ++i) prims.push_back(box_prim(i, {0, 0, 0}, {1, 1, 1}));
    BuildParams p;
    BuildStats st;
    const Bvh bvh = build_sweep(prims, p, &st);
    EXPECT_TRUE(validate(bvh, prims, p).ok());
    EXPECT_EQ(st.max_depth, 8u);  // 1024 -> 4 by halving
}
