#include "core/bin_mapping.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace bvh::core {

AxisMapping AxisMapping::make(float origin_half, float extent_half, unsigned bins) {
    AxisMapping m;
    m.origin = origin_half;
    if (!(extent_half > 0.0f)) return m;  // zero extent: no boundary can separate centres
    // Clamp the exponent so that 2^-e stays a float; for a subnormal extent the
    // normalised extent is then below 1 and the reciprocal still finite.
    const int e = std::max(std::ilogb(extent_half), FLT_MIN_EXP - 2);  // >= -126
    m.scale = std::ldexp(1.0f, -e);
    m.inv = static_cast<float>(bins) / (extent_half * m.scale);
    m.valid = true;
    return m;
}

BinMapping BinMapping::of_node(const Aabb& node_box, unsigned bins) {
    BinMapping m;
    m.bins = bins;
    const glm::vec3 lo = node_box.lo * 0.5f;
    const glm::vec3 ext = node_box.half_extent();
    for (int a = 0; a < 3; ++a) m.axis[a] = AxisMapping::make(lo[a], ext[a], bins);
    return m;
}

BinMapping BinMapping::of_centres(const Aabb& centre_half_bounds, unsigned bins) {
    BinMapping m;
    m.bins = bins;
    for (int a = 0; a < 3; ++a)
        m.axis[a] =
            AxisMapping::make(centre_half_bounds.lo[a], centre_half_bounds.hi[a] - centre_half_bounds.lo[a], bins);
    return m;
}

}  // namespace bvh::core
