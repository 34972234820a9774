#include "core/prim_ref.h"

namespace bvh::core {

std::vector<PrimRef> make_prim_refs(const std::vector<glm::vec3>& vertices, const std::vector<uint32_t>& indices) {
    std::vector<PrimRef> refs(indices.size() / 3);
    for (std::size_t t = 0; t < refs.size(); ++t) {
        Aabb box;
        for (int k = 0; k < 3; ++k) box.extend(vertices[indices[3 * t + k]]);
        refs[t] = PrimRef{box, static_cast<uint32_t>(t)};
    }
    return refs;
}

Aabb bounds_of(const PrimRef* refs, std::size_t count) {
    Aabb box;
    for (std::size_t i = 0; i < count; ++i) box.extend(refs[i].box);
    return box;
}

}  // namespace bvh::core
