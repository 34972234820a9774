#include "core/bvh_validate.h"
#include "core/canonical_tree.h"
#include "core/reference_builder.h"
#include "core/tree_metrics.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace bvh::core;
using bvh::test::box_prim;

namespace {
std::vector<PrimRef> four_boxes() {
    return {box_prim(0, {0, 0, 0}, {1, 1, 1}), box_prim(1, {1, 0, 0}, {2, 1, 1}), box_prim(2, {6, 0, 0}, {7, 1, 1}),
            box_prim(3, {7, 0, 0}, {8, 1, 1})};
}
BuildParams params(unsigned bins, unsigned max_leaf) {
    BuildParams p;
    p.bins = bins;
    p.max_leaf = max_leaf;
    return p;
}
}  // namespace

TEST(ReferenceBuilder, FourBoxesSplitByHand) {
    BuildStats st;
    const Bvh bvh = build_reference(four_boxes(), params(8, 1), &st);
    const CanonicalTree t = canonical_form(bvh);
    // root -> ({0,1} -> {0}, {1}), ({2,3} -> {2}, {3}) in pre-order.
    ASSERT_EQ(t.size(), 7u);
    EXPECT_EQ(t[0].box, (Aabb{{0, 0, 0}, {8, 1, 1}}));
    EXPECT_EQ(t[1].box, (Aabb{{0, 0, 0}, {2, 1, 1}}));
    EXPECT_EQ(t[2].prims, std::vector<uint32_t>{0});
    EXPECT_EQ(t[3].prims, std::vector<uint32_t>{1});
    EXPECT_EQ(t[4].box, (Aabb{{6, 0, 0}, {8, 1, 1}}));
    EXPECT_EQ(t[5].prims, std::vector<uint32_t>{2});
    EXPECT_EQ(t[6].prims, std::vector<uint32_t>{3});
    EXPECT_EQ(st.inner_nodes, 3u);
    EXPECT_EQ(st.leaves, 4u);
    EXPECT_EQ(st.max_depth, 2u);
    EXPECT_EQ(st.prim_visits, 4u + 2u + 2u);
}

TEST(ReferenceBuilder, SmallNodeIsOneLeaf) {
    const Bvh bvh = build_reference(four_boxes(), params(16, 4));
    ASSERT_EQ(bvh.nodes.size(), 1u);
    EXPECT_TRUE(bvh.nodes[0].is_leaf());
    EXPECT_EQ(bvh.nodes[0].count, 4u);
}

TEST(ReferenceBuilder, SinglePrimitive) {
    const Bvh bvh = build_reference({box_prim(0, {1, 2, 3}, {4, 5, 6})}, params(16, 4));
    ASSERT_EQ(bvh.nodes.size(), 1u);
    EXPECT_EQ(bvh.prim_ids, std::vector<uint32_t>{0});
}

TEST(ReferenceBuilder, IdenticalCentresMakeOneOversizeLeaf) {
    std::vector<PrimRef> prims;
    for (uint32_t i = 0; i < 10; ++i) prims.push_back(box_prim(i, {0, 0, 0}, {1, 1, 1}));
    BuildStats st;
    const Bvh bvh = build_reference(prims, params(16, 4), &st);
    ASSERT_EQ(bvh.nodes.size(), 1u);
    EXPECT_EQ(bvh.nodes[0].count, 10u);
    EXPECT_EQ(st.oversize_leaves, 1u);
    const ValidationReport r = validate(bvh, prims, params(16, 4));
    EXPECT_TRUE(r.ok());
    EXPECT_EQ(r.oversize_leaves, 1u);
}

TEST(ReferenceBuilder, CentreFallbackSeparatesClusteredCentres) {
    std::vector<PrimRef> prims{box_prim(0, {0, 0, 0}, {16, 16, 16})};
    for (uint32_t i = 1; i <= 8; ++i) {
        const float c = 8.0f + 0.1f * i;
        prims.push_back(box_prim(i, {c, c, c}, {c, c, c}));
    }
    BuildStats st;
    const Bvh bvh = build_reference(prims, params(16, 1), &st);
    EXPECT_GE(st.centre_fallbacks, 1u);
    EXPECT_EQ(st.oversize_leaves, 0u);
    EXPECT_EQ(st.leaves, prims.size());
    EXPECT_TRUE(validate(bvh, prims, params(16, 1)).ok());
}

TEST(ReferenceBuilder, MoreBinsThanPrimitives) {
    const auto prims = bvh::test::random_soup(5, 11);
    const Bvh bvh = build_reference(prims, params(64, 1));
    EXPECT_TRUE(validate(bvh, prims, params(64, 1)).ok());
    EXPECT_EQ(measure_tree(bvh, params(64, 1)).leaves, 5u);
}

TEST(ReferenceBuilder, DeterministicAndOrderIndependent) {
    // Invariant 1: the tree depends only on the set of primitives in a node.
    auto prims = bvh::test::random_soup(3000, 5);
    const CanonicalTree a = canonical_form(build_reference(prims, params(16, 4)));
    std::reverse(prims.begin(), prims.end());
    const CanonicalTree b = canonical_form(build_reference(prims, params(16, 4)));
    EXPECT_EQ(first_difference(a, b), "");
}

TEST(ReferenceBuilder, ValidOnRandomSoupForManyBinCounts) {
    const auto prims = bvh::test::random_soup(5000, 9);
    for (unsigned bins : {2u, 4u, 16u, 32u, 64u}) {
        BuildStats st;
        const Bvh bvh = build_reference(prims, params(bins, 4), &st);
        const ValidationReport r = validate(bvh, prims, params(bins, 4));
        EXPECT_TRUE(r.ok()) << "bins " << bins << ": " << (r.ok() ? "" : r.errors.front());
        EXPECT_EQ(st.oversize_leaves, 0u);
    }
}

TEST(ReferenceBuilder, RejectsBadParameters) {
    const auto prims = four_boxes();
    EXPECT_THROW(build_reference(prims, params(1, 4)), std::invalid_argument);
    EXPECT_THROW(build_reference(prims, params(65, 4)), std::invalid_argument);
    EXPECT_THROW(build_reference(prims, params(16, 0)), std::invalid_argument);
    EXPECT_THROW(build_reference({}, params(16, 4)), std::invalid_argument);
}

TEST(TreeMetrics, CostOfFourBoxTreeByHand) {
    const Bvh bvh = build_reference(four_boxes(), params(8, 1));
    const TreeMetrics m = measure_tree(bvh, params(8, 1));
    // SA: root 2(8+1+8) = 34, inner [0,2] 2(2+1+2) = 10 (twice), unit leaves 6 (four times).
    EXPECT_DOUBLE_EQ(m.sah_cost, (34.0 + 10.0 + 10.0 + 4 * 6.0) / 34.0);
    EXPECT_EQ(m.depth, 2u);
    EXPECT_EQ(m.leaves, 4u);
    EXPECT_EQ(m.inner_nodes, 3u);
}
