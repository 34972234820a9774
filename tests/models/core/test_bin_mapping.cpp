#include "core/bin_mapping.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>
#include <vector>

using namespace bvh::core;
using bvh::test::box_prim;

namespace {
PrimRef point(float x, float y = 0.5f, float z = 0.5f) { return box_prim(0, {x, y, z}, {x, y, z}); }
const Aabb kNode{{0, 0, 0}, {16, 1, 1}};
}  // namespace

TEST(BinMapping, CentreOfEachBinLandsInIt) {
    const BinMapping m = BinMapping::of_node(kNode, 16);
    for (unsigned b = 0; b < 16; ++b) EXPECT_EQ(m.bin(point(b + 0.5f), 0), b);
}

TEST(BinMapping, BoundaryGoesToUpperBin) {
    const BinMapping m = BinMapping::of_node(kNode, 16);
    EXPECT_EQ(m.bin(point(8.0f), 0), 8u);
    EXPECT_EQ(m.bin(point(1.0f), 0), 1u);
    EXPECT_EQ(m.bin(point(std::nextafter(8.0f, 0.0f)), 0), 7u);
}

TEST(BinMapping, MinAndMaxFacesClampIntoRange) {
    const BinMapping m = BinMapping::of_node(kNode, 16);
    EXPECT_EQ(m.bin(point(0.0f), 0), 0u);
    EXPECT_EQ(m.bin(point(16.0f), 0), 15u);
}

TEST(BinMapping, CentreOfBoxNotCorner) {
    const BinMapping m = BinMapping::of_node(kNode, 16);
    // Box [2, 6] on x has its centre at 4: bin 4, although its corners are in bins 2 and 6.
    EXPECT_EQ(m.bin(box_prim(0, {2, 0, 0}, {6, 1, 1}), 0), 4u);
}

TEST(BinMapping, ZeroExtentAxisPutsAllInBinZero) {
    const BinMapping m = BinMapping::of_node(kNode, 16);
    const Aabb flat{{0, 3, 0}, {16, 3, 1}};
    const BinMapping f = BinMapping::of_node(flat, 16);
    EXPECT_FALSE(f.axis[1].valid);
    EXPECT_EQ(f.bin(point(5, 3, 0.5f), 1), 0u);
    EXPECT_TRUE(m.axis[1].valid);
}

TEST(BinMapping, FullFloatRangeStaysFinite) {
    const Aabb huge{{-FLT_MAX, -FLT_MAX, -FLT_MAX}, {FLT_MAX, FLT_MAX, FLT_MAX}};
    const BinMapping m = BinMapping::of_node(huge, 16);
    ASSERT_TRUE(m.axis[0].valid);
    EXPECT_TRUE(std::isfinite(m.axis[0].inv));
    EXPECT_EQ(m.bin(point(0.0f), 0), 8u);
    EXPECT_EQ(m.bin(point(FLT_MAX), 0), 15u);
    EXPECT_EQ(m.bin(point(-FLT_MAX), 0), 0u);
    EXPECT_EQ(m.bin(point(0.3125f * FLT_MAX), 0), 10u);  // t = 10.5: mid-bin
}

TEST(BinMapping, SubnormalExtentStaysFinite) {
    const float d = FLT_MIN / 8;  // subnormal
    const Aabb tiny{{0, 0, 0}, {d, d, d}};
    const BinMapping m = BinMapping::of_node(tiny, 16);
    ASSERT_TRUE(m.axis[0].valid);
    EXPECT_TRUE(std::isfinite(m.axis[0].inv));
    EXPECT_EQ(m.bin(point(0, 0, 0), 0), 0u);
    EXPECT_EQ(m.bin(point(d, 0, 0), 0), 15u);
}

TEST(BinMapping, InvariantUnderPowerOfTwoScaling) {
    const auto prims = bvh::test::random_soup(500, 7);
    const Aabb node = bounds_of(prims.data(), prims.size());
    const BinMapping m = BinMapping::of_node(node, 16);
    for (int k = -60; k <= 60; k += 7) {
        const float s = std::ldexp(1.0f, k);
        const BinMapping ms = BinMapping::of_node(Aabb{node.lo * s, node.hi * s}, 16);
        for (const PrimRef& p : prims) {
            const PrimRef q = box_prim(p.id, p.box.lo * s, p.box.hi * s);
            for (int a = 0; a < 3; ++a) ASSERT_EQ(m.bin(p, a), ms.bin(q, a)) << "k=" << k;
        }
    }
}

TEST(BinMapping, CentreBoundsSeparateExtremes) {
    const Aabb cb{{1.0f, 2.0f, 3.0f}, {1.0f + 1e-6f, 2.0f, 3.0f}};  // in half coordinates
    const BinMapping m = BinMapping::of_centres(cb, 16);
    EXPECT_EQ(m.axis[0].bin(cb.lo.x, 16), 0u);
    EXPECT_EQ(m.axis[0].bin(cb.hi.x, 16), 15u);
    EXPECT_FALSE(m.axis[1].valid);
}

// bin_run (four centres at a time on x86-64) against bin() for each centre, on
// centres inside, on and beyond the node's faces, infinite and NaN ones, for
// run lengths that leave every tail of the vector loop, and a zero-extent axis.
TEST(BinMapping, BinRunIsBinForEveryCentre) {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<PrimRef> prims = bvh::test::random_soup(301, 5);
    for (float x : {-1.0f, 0.0f, -0.0f, 8.0f, 16.0f, 17.0f, std::nextafter(16.0f, 0.0f), inf, -inf, nan, FLT_MAX})
        prims.push_back(box_prim(0, {x, 0, 0}, {x, 1, 1}));
    prims.push_back(box_prim(0, {-inf, 0, 0}, {inf, 1, 1}));  // centre NaN
    for (unsigned bins : {1u, 2u, 16u, 64u})
        for (const Aabb& node : {kNode, Aabb{{-3, 2, 0}, {5, 2, 0.25f}}}) {
            const BinMapping m = BinMapping::of_node(node, bins);  // the second has a zero-extent y
            for (int a = 0; a < 3; ++a)
                for (uint32_t start : {0u, 1u, 2u, 3u})
                    for (uint32_t n : {0u, 1u, 3u, 4u, 5u, 8u, static_cast<uint32_t>(prims.size()) - start}) {
                        std::vector<uint8_t> got(n + 1, 0xee);
                        m.axis[a].bin_run(a, prims.data() + start, n, bins, got.data());
                        for (uint32_t k = 0; k < n; ++k)
                            ASSERT_EQ(got[k], m.bin(prims[start + k], a))
                                << "bins " << bins << " axis " << a << " start " << start << " k " << k;
                        EXPECT_EQ(got[n], 0xee) << "wrote past the run";
                    }
        }
}
