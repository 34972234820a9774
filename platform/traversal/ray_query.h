// Ray queries shared by the traversal stub and its brute-force check: the same
// triangle test in both, so any disagreement comes from the tree alone.
#pragma once

#include "core/aabb.h"

#include <glm/vec3.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace bvh::vp {

struct Ray {
    glm::dvec3 origin, dir, inv_dir;
    static Ray make(const glm::dvec3& o, const glm::dvec3& d) { return Ray{o, d, 1.0 / d}; }
};

struct Hit {
    double t = std::numeric_limits<double>::infinity();
    uint32_t triangle = ~0u;
    bool hit() const { return triangle != ~0u; }
};

// Möller-Trumbore in double; t in (1e-9, t_max], closed above so that a hit at
// the closest distance so far still reaches closest_hit's ID comparison.
inline bool intersect_triangle(const Ray& r, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                               double t_max, double& t_out) {
    const glm::dvec3 e1 = b - a, e2 = c - a;
    const glm::dvec3 p =
        glm::dvec3(r.dir.y * e2.z - r.dir.z * e2.y, r.dir.z * e2.x - r.dir.x * e2.z, r.dir.x * e2.y - r.dir.y * e2.x);
    const double det = e1.x * p.x + e1.y * p.y + e1.z * p.z;
    if (det == 0.0 || !std::isfinite(det)) return false;
    const double inv = 1.0 / det;
    const glm::dvec3 s = r.origin - a;
    const double u = (s.x * p.x + s.y * p.y + s.z * p.z) * inv;
    if (u < 0.0 || u > 1.0) return false;
    const glm::dvec3 q(s.y * e1.z - s.z * e1.y, s.z * e1.x - s.x * e1.z, s.x * e1.y - s.y * e1.x);
    const double v = (r.dir.x * q.x + r.dir.y * q.y + r.dir.z * q.z) * inv;
    if (v < 0.0 || u + v > 1.0) return false;
    const double t = (e2.x * q.x + e2.y * q.y + e2.z * q.z) * inv;
    if (!(t > 1e-9 && t <= t_max) || !std::isfinite(t)) return false;
    t_out = t;
    return true;
}

// Triangle `id` of an indexed mesh against the closest hit so far: a nearer hit
// replaces it, and of two at the same distance the lower ID wins, so the tree
// walk and the brute force pick the same triangle of those they both test,
// whatever order they test in (a walk may still cull a tied triangle in another
// leaf whose box rounding puts just beyond best.t).
inline void closest_hit(const Ray& r, const std::vector<glm::vec3>& vertices, const std::vector<uint32_t>& indices,
                        uint32_t id, Hit& best) {
    double t;
    if (intersect_triangle(r, glm::dvec3(vertices[indices[3 * id]]), glm::dvec3(vertices[indices[3 * id + 1]]),
                           glm::dvec3(vertices[indices[3 * id + 2]]), best.t, t) &&
        (t < best.t || (t == best.t && id < best.triangle)))
        best = Hit{t, id};
}

// Slab test, conservative: the far distance is widened by a few ulps so that
// rounding never culls a box the ray touches (Ize, "Robust BVH ray traversal").
inline bool intersect_box(const Ray& r, const core::Aabb& b, double t_max, double& t_near) {
    double t0 = 0.0, t1 = t_max;
    for (int a = 0; a < 3; ++a) {
        double lo = (double(b.lo[a]) - r.origin[a]) * r.inv_dir[a];
        double hi = (double(b.hi[a]) - r.origin[a]) * r.inv_dir[a];
        if (lo > hi) std::swap(lo, hi);
        if (std::isnan(lo) || std::isnan(hi)) continue;  // ray in the slab's plane, along it
        hi *= 1.0 + 4 * std::numeric_limits<double>::epsilon();
        t0 = std::max(t0, lo);
        t1 = std::min(t1, hi);
        if (t0 > t1) return false;
    }
    t_near = t0;
    return true;
}

}  // namespace bvh::vp
