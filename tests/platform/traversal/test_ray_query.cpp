// The ray queries the traversal stub, its brute-force check and the software
// walk share (platform/traversal/ray_query.h).
#include "traversal/ray_query.h"

#include <gtest/gtest.h>

#include <vector>

namespace bvh {
namespace {

// The closest-hit rule both walks and the brute force share: a nearer hit wins
// over a lower ID, and of two at the same distance the lower ID, whichever
// order they are tested in.
TEST(RayQuery, ClosestHitTiesGoToTheLowerId) {
    // Triangles 0 and 1 coincide at z = 1; triangle 2 is nearer, at z = 0.5.
    const std::vector<glm::vec3> vs = {{-1, -1, 1}, {1, -1, 1}, {0, 1, 1}, {-1, -1, 0.5f}, {1, -1, 0.5f}, {0, 1, 0.5f}};
    const std::vector<uint32_t> is = {0, 1, 2, 0, 1, 2, 3, 4, 5};
    const vp::Ray r = vp::Ray::make({0, 0, 0}, {0, 0, 1});
    vp::Hit forward, backward;
    for (uint32_t id : {0u, 1u}) vp::closest_hit(r, vs, is, id, forward);
    for (uint32_t id : {1u, 0u}) vp::closest_hit(r, vs, is, id, backward);
    EXPECT_EQ(forward.triangle, 0u);
    EXPECT_EQ(backward.triangle, 0u);
    EXPECT_DOUBLE_EQ(backward.t, 1.0);
    vp::closest_hit(r, vs, is, 2, backward);
    EXPECT_EQ(backward.triangle, 2u);
    EXPECT_DOUBLE_EQ(backward.t, 0.5);
    vp::closest_hit(r, vs, is, 0, backward);  // farther, lower ID: no change
    EXPECT_EQ(backward.triangle, 2u);
}

}  // namespace
}  // namespace bvh
