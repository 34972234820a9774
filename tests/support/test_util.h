// Small builders of primitive sets for the core tests.
#pragma once

#include "core/prim_ref.h"

#include <cstdint>
#include <vector>

namespace bvh::test {

inline core::PrimRef box_prim(uint32_t id, glm::vec3 lo, glm::vec3 hi) { return core::PrimRef{core::Aabb{lo, hi}, id}; }

// Deterministic xorshift64* in [0, 1): the same numbers on every platform.
struct Rng {
    uint64_t s;
    explicit Rng(uint64_t seed) : s(seed * 0x9E3779B97F4A7C15ull + 1) {}
    double next() {
        s ^= s >> 12;
        s ^= s << 25;
        s ^= s >> 27;
        return double((s * 0x2545F4914F6CDD1Dull) >> 11) * (1.0 / 9007199254740992.0);
    }
    float uniform(float lo, float hi) { return lo + float(next()) * (hi - lo); }
};

// n small random boxes in [-1, 1]^3 (a triangle-soup-like set).
inline std::vector<core::PrimRef> random_soup(std::size_t n, uint64_t seed, float size = 0.05f) {
    Rng r(seed);
    std::vector<core::PrimRef> out;
    for (uint32_t i = 0; i < n; ++i) {
        const glm::vec3 c(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1));
        const glm::vec3 e(r.uniform(0, size), r.uniform(0, size), r.uniform(0, size));
        out.push_back(box_prim(i, c - e, c + e));
    }
    return out;
}

}  // namespace bvh::test
