// DESIGN.md "Numerical robustness": every case builds a valid tree with finite
// costs, and power-of-two scaling leaves the canonical tree unchanged.
#include "core/bvh_validate.h"
#include "core/canonical_tree.h"
#include "core/reference_builder.h"
#include "core/sweep_builder.h"
#include "core/tree_metrics.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

using namespace bvh::core;
using bvh::test::box_prim;

namespace {

std::vector<PrimRef> scaled(const std::vector<PrimRef>& in, float s) {
    std::vector<PrimRef> out = in;
    for (PrimRef& p : out) p.box = Aabb{p.box.lo * s, p.box.hi * s};
    return out;
}

// Builds with both builders, checks validity and finite costs, returns the binned stats.
BuildStats check_valid(const std::vector<PrimRef>& prims, const std::string& what) {
    const BuildParams p;
    BuildStats st;
    const Bvh bvh = build_reference(prims, p, &st);
    const ValidationReport r = validate(bvh, prims, p);
    EXPECT_TRUE(r.ok()) << what << ": " << (r.ok() ? "" : r.errors.front());
    EXPECT_TRUE(std::isfinite(measure_tree(bvh, p).sah_cost)) << what;
    const Bvh sweep = build_sweep(prims, p);
    EXPECT_TRUE(validate(sweep, prims, p).ok()) << what << " (sweep)";
    EXPECT_TRUE(std::isfinite(measure_tree(sweep, p).sah_cost)) << what << " (sweep)";
    return st;
}

std::vector<PrimRef> teapot_in_stadium() {
    auto prims = bvh::test::random_soup(3000, 17, 0.01f);  // the teapot, |x| <= 1
    bvh::test::Rng r(99);
    for (uint32_t i = 0; i < 60; ++i) {  // the stadium: big panels on a 1e5 ring
        const float a = 6.2831853f * i / 60.0f;
        const glm::vec3 c(1e5f * std::cos(a), r.uniform(0, 2e4f), 1e5f * std::sin(a));
        prims.push_back(box_prim(3000 + i, c - glm::vec3(5e3f), c + glm::vec3(5e3f)));
    }
    return prims;
}

}  // namespace

TEST(Robustness, PowerOfTwoScalingKeepsTheTree) {
    const auto base = bvh::test::random_soup(2000, 1);
    const CanonicalTree ref = canonical_form(build_reference(base, BuildParams{}));
    for (int k = -60; k <= 60; ++k) {
        const float s = std::ldexp(1.0f, k);
        CanonicalTree t = canonical_form(build_reference(scaled(base, s), BuildParams{}));
        for (CanonicalNode& n : t) n.box = Aabb{n.box.lo / s, n.box.hi / s};  // exact
        ASSERT_EQ(first_difference(ref, t), "") << "k = " << k;
    }
}

TEST(Robustness, TeapotInStadiumScalesToo) {
    const auto base = teapot_in_stadium();
    const CanonicalTree ref = canonical_form(build_reference(base, BuildParams{}));
    for (int k : {-40, -13, 7, 30, 40}) {
        const float s = std::ldexp(1.0f, k);
        CanonicalTree t = canonical_form(build_reference(scaled(base, s), BuildParams{}));
        for (CanonicalNode& n : t) n.box = Aabb{n.box.lo / s, n.box.hi / s};
        ASSERT_EQ(first_difference(ref, t), "") << "k = " << k;
    }
}

TEST(Robustness, TeapotInStadiumIsValid) {
    const BuildStats st = check_valid(teapot_in_stadium(), "teapot in stadium");
    EXPECT_EQ(st.oversize_leaves, 0u);
}

TEST(Robustness, CoordinatesNear1e30) {
    check_valid(scaled(bvh::test::random_soup(2000, 2), 1e30f), "1e30");
    auto shifted = bvh::test::random_soup(2000, 2);
    for (PrimRef& p : shifted) p.box = Aabb{p.box.lo * 1e28f + 1e30f, p.box.hi * 1e28f + 1e30f};
    check_valid(shifted, "1e30 offset");
}

TEST(Robustness, CoordinatesNear1e30Negative) { check_valid(scaled(bvh::test::random_soup(2000, 3), -1e30f), "-1e30"); }

TEST(Robustness, CoordinatesNear1eMinus30) { check_valid(scaled(bvh::test::random_soup(2000, 4), 1e-30f), "1e-30"); }

TEST(Robustness, SurfaceAreaOverflowsFloat) {
    // Boxes up to +-1e37: every surface area above FLT_MAX.
    auto prims = scaled(bvh::test::random_soup(1500, 5, 0.5f), 1e37f);
    prims.push_back(box_prim(1500, glm::vec3(-FLT_MAX), glm::vec3(FLT_MAX)));
    check_valid(prims, "area overflow");
}

TEST(Robustness, ZeroExtentOnOneAxis) {
    auto prims = bvh::test::random_soup(2000, 6);
    for (PrimRef& p : prims) p.box.lo.y = p.box.hi.y = 0.25f;
    const BuildStats st = check_valid(prims, "plane");
    EXPECT_EQ(st.oversize_leaves, 0u);
}

TEST(Robustness, ZeroExtentOnTwoAxes) {
    auto prims = bvh::test::random_soup(2000, 7);
    for (PrimRef& p : prims) p.box.lo.y = p.box.hi.y = p.box.lo.z = p.box.hi.z = -3.0f;
    const BuildStats st = check_valid(prims, "line");
    EXPECT_EQ(st.oversize_leaves, 0u);
}

TEST(Robustness, AllCentresIdentical) {
    std::vector<PrimRef> prims;
    for (uint32_t i = 0; i < 500; ++i)
        prims.push_back(box_prim(i, glm::vec3(-1.0f - i), glm::vec3(1.0f + i)));  // nested, one centre
    const BuildStats st = check_valid(prims, "identical centres");
    EXPECT_EQ(st.oversize_leaves, 1u);
    EXPECT_EQ(st.leaves, 1u);
}

TEST(Robustness, IdenticalClustersBesideDistinctOnes) {
    auto prims = bvh::test::random_soup(300, 8);
    for (uint32_t i = 0; i < 40; ++i) prims.push_back(box_prim(300 + i, {2, 2, 2}, {3, 3, 3}));
    const BuildStats st = check_valid(prims, "cluster");
    EXPECT_EQ(st.oversize_leaves, 1u);
}

TEST(Robustness, SubnormalSizedScene) {
    // Extents down in the subnormal range still give a valid tree (no NaN, no loop).
    check_valid(scaled(bvh::test::random_soup(500, 10), 1e-36f), "subnormal");
}
