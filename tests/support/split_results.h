// Hand-made SAH calculator results for the tests of the two controls: what a
// pair of calculators sends back for a node, with or without a split. The
// controls check that a split's children agree with the results (count and
// box), so a test builds both from the same numbers here.
#pragma once

#include "core/bin_mapping.h"
#include "protocol/tokens.h"

#include <gtest/gtest.h>

namespace bvh::test {

// A unit-high slab from x = lo to x = hi: the tests' nodes lie along x.
inline core::Aabb slab(float lo, float hi) { return core::Aabb{{lo, 0, 0}, {hi, 1, 1}}; }

// `count` primitives in `box` that no boundary splits (a child too small to
// evaluate, or centres in one bin: then `needs_fallback` with their bounds).
inline hw::SplitTok no_split(uint32_t count, const core::Aabb& box, bool needs_fallback = false,
                             const core::Aabb& centre_bounds = {}) {
    hw::SplitTok t;
    t.count = count;
    t.box = box;
    t.needs_fallback = needs_fallback;
    t.centre_bounds = centre_bounds;
    return t;
}

// `left + right` primitives in `box` split on x at boundary `bin` into the slabs
// [box.lo.x, at] and [at, box.hi.x].
inline hw::SplitTok split_at(uint32_t left, uint32_t right, const core::Aabb& box, float at, unsigned bin,
                             unsigned bins) {
    hw::SplitTok t = no_split(left + right, box);
    t.split.valid = true;
    t.split.axis = 0;
    t.split.bin = bin;
    t.split.cost = 1.0f;
    t.split.left_box = slab(box.lo.x, at);
    t.split.right_box = slab(at, box.hi.x);
    t.split.left_count = left;
    t.split.right_count = right;
    t.split.mapping = core::BinMapping::of_node(box, bins).axis[0];
    return t;
}

inline void expect_same_mapping(const core::BinMapping& got, const core::BinMapping& want) {
    EXPECT_EQ(got.bins, want.bins);
    for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(got.axis[a].origin, want.axis[a].origin) << "axis " << a;
        EXPECT_EQ(got.axis[a].scale, want.axis[a].scale) << "axis " << a;
        EXPECT_EQ(got.axis[a].inv, want.axis[a].inv) << "axis " << a;
        EXPECT_EQ(got.axis[a].valid, want.axis[a].valid) << "axis " << a;
    }
}

}  // namespace bvh::test
