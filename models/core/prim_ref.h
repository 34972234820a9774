// Primitive reference: a primitive's AABB plus its ID, the word that moves
// through the primitive buffers (paper §3.2, §4: 216 bits = six float32 bounds
// and a 24-bit ID in the standard instantiation; the model keeps a 32-bit ID).
#pragma once

#include "core/aabb.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace bvh::core {

struct PrimRef {
    Aabb box;
    uint32_t id = 0;

    // Half of the AABB centre, lo/4 + hi/4. Binning works in "half coordinates"
    // (x/2) throughout so that no intermediate can overflow (see bin_mapping.h).
    glm::vec3 centre_half() const { return box.lo * 0.25f + box.hi * 0.25f; }
};

// One PrimRef per triangle: the AABB of its three vertices, id = triangle index.
// `indices` holds 3 * triangle_count vertex indices; the caller has checked them.
std::vector<PrimRef> make_prim_refs(const std::vector<glm::vec3>& vertices, const std::vector<uint32_t>& indices);

// Union of the boxes of refs[begin, end).
Aabb bounds_of(const PrimRef* refs, std::size_t count);

}  // namespace bvh::core
