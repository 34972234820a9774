#include "core/sah.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace bvh::core {

SahScale SahScale::of(const Aabb& node_box) {
    SahScale s;
    const glm::vec3 ext = node_box.half_extent();
    const float m = std::max(ext.x, std::max(ext.y, ext.z));
    if (!(m > 0.0f)) return s;  // a point: no split has a cost
    const int e = std::max(std::ilogb(m), FLT_MIN_EXP - 2);
    s.scale = std::ldexp(1.0f, -e);
    const glm::vec3 n = ext * s.scale;
    float measure = n.x * n.y + n.y * n.z + n.z * n.x;
    if (!(measure > 0.0f)) {
        s.perimeter = true;
        measure = n.x + n.y + n.z;
    }
    s.inv_measure = 1.0f / measure;
    return s;
}

double surface_area(const Aabb& box) {
    const double x = double(box.hi.x) - double(box.lo.x);
    const double y = double(box.hi.y) - double(box.lo.y);
    const double z = double(box.hi.z) - double(box.lo.z);
    return 2.0 * (x * y + y * z + z * x);
}

}  // namespace bvh::core
