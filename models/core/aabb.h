// Axis-aligned bounding box in float32, as the hardware holds it (paper §3.1:
// the builder works on primitive AABBs only).
#pragma once

#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <limits>

namespace bvh::core {

struct Aabb {
    // An empty box has lo = +inf and hi = -inf, so that extending it by any box
    // gives that box: min/max are exact, so unions never round.
    glm::vec3 lo{std::numeric_limits<float>::infinity()};
    glm::vec3 hi{-std::numeric_limits<float>::infinity()};

    static Aabb empty() { return Aabb{}; }

    bool is_empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }

    void extend(const Aabb& b) {
        lo = glm::vec3(std::min(lo.x, b.lo.x), std::min(lo.y, b.lo.y), std::min(lo.z, b.lo.z));
        hi = glm::vec3(std::max(hi.x, b.hi.x), std::max(hi.y, b.hi.y), std::max(hi.z, b.hi.z));
    }

    void extend(const glm::vec3& p) { extend(Aabb{p, p}); }

    bool contains(const Aabb& b) const {
        return lo.x <= b.lo.x && lo.y <= b.lo.y && lo.z <= b.lo.z && hi.x >= b.hi.x && hi.y >= b.hi.y && hi.z >= b.hi.z;
    }

    // Half of the extent, computed as hi/2 - lo/2 so that it never overflows,
    // even for a box spanning -FLT_MAX..FLT_MAX. Multiplying by 0.5 is exact for
    // normal floats, so the result scales exactly with the scene (2^k scaling).
    glm::vec3 half_extent() const { return hi * 0.5f - lo * 0.5f; }

    friend bool operator==(const Aabb& a, const Aabb& b) { return a.lo == b.lo && a.hi == b.hi; }
    friend bool operator!=(const Aabb& a, const Aabb& b) { return !(a == b); }
};

inline Aabb merge(Aabb a, const Aabb& b) {
    a.extend(b);
    return a;
}

// The six floats of a box in the order every memory image of it uses (a
// primitive record, a tree node, the ROOT_BOX registers): min x y z, max x y z.
inline std::array<float, 6> to_floats(const Aabb& b) { return {b.lo.x, b.lo.y, b.lo.z, b.hi.x, b.hi.y, b.hi.z}; }
inline Aabb from_floats(const float* f) { return Aabb{{f[0], f[1], f[2]}, {f[3], f[4], f[5]}}; }

}  // namespace bvh::core
