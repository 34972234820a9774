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
    float measure(const Aabb& box) const;
};

float sah_cost(const BuildParams& p, const SahScale& node, const Aabb& left, uint32_t n_left,
               const Aabb& right, uint32_t n_right);

// Surface area in double, for reports (tree cost); never used for a decision.
double surface_area(const Aabb& box);

}  // namespace bvh::core
