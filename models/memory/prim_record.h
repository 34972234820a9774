// A primitive reference as stored in DRAM: six float32 bounds and a 32-bit ID,
// little endian, padded to `record_bytes`. Assumption: 28 bytes, the buffers'
// 216-bit word (six floats and a 24-bit ID, §4) with the ID widened to 32 bits
// for scenes above 16M primitives. The paper's Dragon footprint (about 40 MB
// for 2x the scene, §4.2) suggests about 24 bytes; `record_bytes` is
// configurable to study that.
#pragma once

#include "core/prim_ref.h"

#include <cstdint>
#include <cstring>

namespace bvh::mem {

inline constexpr unsigned kPrimRecordMinBytes = 28;

inline void encode_prim(const core::PrimRef& p, uint8_t* out) {
    const float f[6] = {p.box.lo.x, p.box.lo.y, p.box.lo.z, p.box.hi.x, p.box.hi.y, p.box.hi.z};
    std::memcpy(out, f, sizeof f);
    std::memcpy(out + 24, &p.id, 4);
}

inline core::PrimRef decode_prim(const uint8_t* in) {
    float f[6];
    core::PrimRef p;
    std::memcpy(f, in, sizeof f);
    std::memcpy(&p.id, in + 24, 4);
    p.box = core::Aabb{{f[0], f[1], f[2]}, {f[3], f[4], f[5]}};
    return p;
}

}  // namespace bvh::mem
