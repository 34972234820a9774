// The one SAH cost function (paper §2):
//   C = K_T + K_I * (SA(L)/SA(V) * N_L + SA(R)/SA(V) * N_R)
// shared by the reference builder and the SAH calculators of the model.
//
// Assumption (the paper does not say how the evaluators avoid overflow): areas are
// taken of half extents normalised by 2^-e, e the exponent of the node's largest
// half extent. The normalised parent extents are in [0, 2), so no product
// overflows even when the true surface area exceeds FLT_MAX, and every cost is
// exactly invariant under scaling the scene by 2^k. A node whose normalised area
// is zero (zero extent on two or three axes) uses half perimeters instead: the
// limit of the area ratio as a box flattens to a line.
#pragma once

#include "core/aabb.h"
#include "core/build_params.h"

#include <cstdint>

namespace bvh::core {

struct SahScale {
    float scale = 0.0f;        // 2^-e
    bool perimeter = false;    // the node's area is zero: measure half perimeters
    float inv_measure = 0.0f;  // 1 / measure(node); 0 when the node is a point
    static SahScale of(const Aabb& node_box);
    // Area (or half perimeter) of a box inside the node, normalised.
    float measure(const Aabb& box) const {
        const glm::vec3 n = box.half_extent() * scale;
        if (perimeter) return n.x + n.y + n.z;
        return n.x * n.y + n.y * n.z + n.z * n.x;
    }
};

// Inline: best_split evaluates it 3 (B - 1) times per node, in both the
// reference builder and the SAH calculators (a call each cost as much as the
// arithmetic).
inline float sah_cost(const BuildParams& p, const SahScale& node, const Aabb& left, uint32_t n_left, const Aabb& right,
                      uint32_t n_right) {
    const float weighted =
        node.measure(left) * static_cast<float>(n_left) + node.measure(right) * static_cast<float>(n_right);
    return p.k_t + p.k_i * (weighted * node.inv_measure);
}

// Surface area in double, for reports (tree cost); never used for a decision.
double surface_area(const Aabb& box);

}  // namespace bvh::core
