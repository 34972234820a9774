// The software refit (core/refit.h): boxes recomputed bottom-up for moved
// primitives, topology kept, SAH drifting as the geometry moves.
#include "core/bvh_validate.h"
#include "core/canonical_tree.h"
#include "core/reference_builder.h"
#include "core/refit.h"
#include "core/tree_metrics.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace bvh::core;
using bvh::test::box_prim;

namespace {

std::vector<PrimRef> four_boxes(float shift) {
    return {box_prim(0, {0, 0, 0}, {1, 1, 1}), box_prim(1, {1, 0, 0}, {2, 1, 1}),
            box_prim(2, {6 + shift, 0, 0}, {7 + shift, 1, 1}), box_prim(3, {7, 0, 0}, {8, 1, 1})};
}

BuildParams one_per_leaf() {
    BuildParams p;
    p.bins = 8;
    p.max_leaf = 1;
    return p;
}

}  // namespace

TEST(Refit, SameGeometryGivesTheSameTree) {
    const auto prims = four_boxes(0);
    const Bvh built = build_reference(prims, one_per_leaf());
    EXPECT_EQ(canonical_form(refit(built, prims)), canonical_form(built));
}

TEST(Refit, BoxesFollowTheMovedPrimitiveUpToTheRoot) {
    const Bvh built = build_reference(four_boxes(0), one_per_leaf());
    // Primitive 2 moves 6 to the left, onto primitive 0: the tree keeps {0,1}, {2,3}.
    const auto moved = four_boxes(-6);
    const Bvh r = refit(built, moved);
    const CanonicalTree t = canonical_form(r);
    ASSERT_EQ(t.size(), 7u);
    EXPECT_EQ(t[0].box, (Aabb{{0, 0, 0}, {8, 1, 1}}));
    EXPECT_EQ(t[1].box, (Aabb{{0, 0, 0}, {2, 1, 1}}));
    EXPECT_EQ(t[4].box, (Aabb{{0, 0, 0}, {8, 1, 1}}));  // {2, 3} now spans the whole scene
    EXPECT_EQ(t[5].prims, std::vector<uint32_t>{2});
    EXPECT_EQ(t[5].box, (Aabb{{0, 0, 0}, {1, 1, 1}}));
    EXPECT_TRUE(validate(r, moved, one_per_leaf()).ok());
    // Worse than a rebuild for the moved scene, which the refit cannot beat.
    const double refit_sah = measure_tree(r, one_per_leaf()).sah_cost;
    const double rebuild_sah = measure_tree(build_reference(moved, one_per_leaf()), one_per_leaf()).sah_cost;
    // By hand: root area 2*(8+8+1)=34; inner {0,1}: 10/34, {2,3}: 34/34; leaves 4 x 6/34 each.
    EXPECT_DOUBLE_EQ(refit_sah, 1.0 + (10.0 + 34.0) / 34.0 + 4 * 6.0 / 34.0);
    EXPECT_GT(refit_sah, rebuild_sah);
}

TEST(Refit, UnknownPrimitiveIsRefused) {
    const Bvh built = build_reference(four_boxes(0), one_per_leaf());
    auto three = four_boxes(0);
    three.pop_back();
    EXPECT_THROW(refit(built, three), std::invalid_argument);
}
