// A primitive reference as stored in DRAM: six float32 bounds and its ID,
// little endian. Two formats:
// - 24 bytes (the default): the six floats are one 192-bit DRAM word, as the
//   paper's footprint implies ("2x the scene size, which corresponds to about
//   40MB for the Dragon", §4.2: 40 MiB / 2 / 871,414 = 24.1 bytes); the 24-bit
//   ID travels in the word's side-band bits (memory/sideband.h), three bytes
//   per record, as in the primitive buffers' 216-bit word (§4). IDs must be
//   below 2^24.
// - 28 bytes or more: the ID as a 32-bit word after the bounds, the rest padding.
#pragma once

#include "core/prim_ref.h"

#include <cstdint>
#include <cstring>

namespace bvh::mem {

inline constexpr unsigned kPrimRecordSidebandBytes = 24;  // bounds only; ID in the side band
inline constexpr unsigned kPrimRecordInlineBytes = 28;    // bounds and a 32-bit ID
inline constexpr uint64_t kSidebandIdLimit = uint64_t(1) << 24;

inline bool id_in_sideband(unsigned record_bytes) { return record_bytes < kPrimRecordInlineBytes; }
// Side-band bytes of one record (one per 8 data bytes) for the 24-byte format,
// 0 for the others (they send no side band).
inline unsigned sideband_bytes(unsigned record_bytes) { return id_in_sideband(record_bytes) ? record_bytes / 8 : 0; }

// `side`: where this record's side-band bytes go (used only by the 24-byte format).
inline void encode_prim(const core::PrimRef& p, uint8_t* out, unsigned record_bytes, uint8_t* side) {
    const auto f = core::to_floats(p.box);
    std::memcpy(out, f.data(), 24);
    if (id_in_sideband(record_bytes)) {
        for (int k = 0; k < 3; ++k) side[k] = uint8_t(p.id >> (8 * k));
    } else {
        std::memcpy(out + 24, &p.id, 4);
    }
}

inline core::PrimRef decode_prim(const uint8_t* in, unsigned record_bytes, const uint8_t* side) {
    float f[6];
    core::PrimRef p;
    std::memcpy(f, in, sizeof f);
    if (id_in_sideband(record_bytes))
        p.id = uint32_t(side[0]) | uint32_t(side[1]) << 8 | uint32_t(side[2]) << 16;
    else
        std::memcpy(&p.id, in + 24, 4);
    p.box = core::from_floats(f);
    return p;
}

}  // namespace bvh::mem
