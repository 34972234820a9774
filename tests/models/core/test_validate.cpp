#include "core/bvh_validate.h"
#include "core/canonical_tree.h"
#include "core/reference_builder.h"
#include "test_util.h"

#include <gtest/gtest.h>

using namespace bvh::core;

namespace {
struct Built {
    std::vector<PrimRef> prims = bvh::test::random_soup(200, 4);
    BuildParams params;
    Bvh bvh = build_reference(prims, params);
};
bool has_error(const ValidationReport& r, const std::string& needle) {
    for (const auto& e : r.errors)
        if (e.find(needle) != std::string::npos) return true;
    return false;
}
uint32_t first_inner(const Bvh& bvh) {
    for (uint32_t i = 0; i < bvh.nodes.size(); ++i)
        if (!bvh.nodes[i].is_leaf()) return i;
    return 0;
}
uint32_t first_leaf(const Bvh& bvh) {
    for (uint32_t i = 0; i < bvh.nodes.size(); ++i)
        if (bvh.nodes[i].is_leaf()) return i;
    return 0;
}
}  // namespace

TEST(Validate, AcceptsBuiltTree) {
    Built b;
    EXPECT_TRUE(validate(b.bvh, b.prims, b.params).ok());
}

TEST(Validate, CatchesChildOutsideParent) {
    Built b;
    const uint32_t c = b.bvh.nodes[first_inner(b.bvh)].left;
    b.bvh.nodes[c].box.hi.x += 10.0f;
    EXPECT_TRUE(has_error(validate(b.bvh, b.prims, b.params), "not inside the parent"));
}

TEST(Validate, CatchesPrimitiveOutsideLeaf) {
    Built b;
    b.bvh.nodes[first_leaf(b.bvh)].box.hi = b.bvh.nodes[first_leaf(b.bvh)].box.lo;
    EXPECT_TRUE(has_error(validate(b.bvh, b.prims, b.params), "outside the leaf box"));
}

TEST(Validate, CatchesDuplicateAndMissingPrimitive) {
    Built b;
    b.bvh.prim_ids[1] = b.bvh.prim_ids[0];
    const ValidationReport r = validate(b.bvh, b.prims, b.params);
    EXPECT_TRUE(has_error(r, "appears 2 times"));
    EXPECT_TRUE(has_error(r, "appears 0 times"));
}

TEST(Validate, CatchesSharedChild) {
    Built b;
    BvhNode& n = b.bvh.nodes[first_inner(b.bvh)];
    n.right = n.left;
    EXPECT_TRUE(has_error(validate(b.bvh, b.prims, b.params), "reached twice"));
}

TEST(Validate, CatchesOversizeLeafWithDistinctCentres) {
    Built b;
    BuildParams strict = b.params;
    strict.max_leaf = 1;
    EXPECT_TRUE(has_error(validate(b.bvh, b.prims, strict), "distinct centres"));
}

TEST(Validate, CatchesOutOfRangeIndices) {
    Built b;
    b.bvh.nodes[first_inner(b.bvh)].left = 1u << 30;
    EXPECT_TRUE(has_error(validate(b.bvh, b.prims, b.params), "out of range"));
}

TEST(CanonicalTree, IgnoresNodeNumberingAndLeafOrder) {
    Built b;
    Bvh shuffled = b.bvh;
    // Swap the storage slots of two nodes and fix the references to them.
    const uint32_t i = 1, j = static_cast<uint32_t>(shuffled.nodes.size() - 1);
    std::swap(shuffled.nodes[i], shuffled.nodes[j]);
    for (BvhNode& n : shuffled.nodes) {
        if (n.is_leaf()) continue;
        for (uint32_t* c : {&n.left, &n.right}) *c = *c == i ? j : *c == j ? i : *c;
    }
    const BvhNode& leaf = shuffled.nodes[first_leaf(shuffled)];
    std::reverse(shuffled.prim_ids.begin() + leaf.first, shuffled.prim_ids.begin() + leaf.first + leaf.count);
    EXPECT_EQ(first_difference(canonical_form(b.bvh), canonical_form(shuffled)), "");
}

TEST(CanonicalTree, SeesABoxChange) {
    Built b;
    Bvh other = b.bvh;
    other.nodes.back().box.lo.y -= 1.0f;
    EXPECT_NE(first_difference(canonical_form(b.bvh), canonical_form(other)), "");
}

// tree_difference gives first_difference of the canonical forms, word for
// word, without making them: for equal trees stored in another order, and for
// a change of box, of leaf primitives and of shape.
TEST(CanonicalTree, TreeDifferenceIsFirstDifferenceOfTheCanonicalForms) {
    Built b;
    auto both_say = [&](const Bvh& other) {
        const std::string expected = first_difference(canonical_form(b.bvh), canonical_form(other));
        EXPECT_EQ(tree_difference(b.bvh, other), expected);
        EXPECT_EQ(tree_difference(other, b.bvh), first_difference(canonical_form(other), canonical_form(b.bvh)));
        return expected;
    };
    EXPECT_EQ(both_say(b.bvh), "");
    Bvh reordered = b.bvh;  // the leaf's ids in another order: the same tree
    const BvhNode& leaf = reordered.nodes[first_leaf(reordered)];
    std::reverse(reordered.prim_ids.begin() + leaf.first, reordered.prim_ids.begin() + leaf.first + leaf.count);
    EXPECT_EQ(both_say(reordered), "");

    Bvh box = b.bvh;
    box.nodes.back().box.lo.y -= 1.0f;
    EXPECT_NE(both_say(box).find("box"), std::string::npos);

    Bvh prims = b.bvh;
    const uint32_t l = first_leaf(prims);
    prims.prim_ids[prims.nodes[l].first] = 100000;  // another primitive in that leaf
    EXPECT_NE(both_say(prims).find("leaf prims"), std::string::npos);

    // Another shape: leaves of at most 1 against 4 primitives.
    BuildParams one = b.params;
    one.max_leaf = 1;
    const std::string shape = both_say(build_reference(b.prims, one));
    EXPECT_NE(shape.find("children"), std::string::npos) << shape;
}
