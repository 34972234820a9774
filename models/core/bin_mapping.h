// The one function that puts a primitive centre into a bin (paper §3.1: "binning
// this centre point into the AABB of the current hierarchy node"). The reference
// builder, the binning units and the partitioning units all call it, so binning
// and partitioning can never disagree and the model matches the reference bit
// for bit.
//
// Arithmetic (an assumption: the paper gives the units' FP operator counts,
// Table 3, not their formulas):
//   t = ((c/2 - lo/2) * 2^-e) * (B / ((hi/2 - lo/2) * 2^-e)),  bin = clamp(floor(t), 0, B-1)
// where e is the exponent of hi/2 - lo/2. Working in half coordinates keeps every
// intermediate finite for any finite input; the power-of-two normalisation (an
// exponent subtract in hardware) keeps the reciprocal finite for tiny extents and
// makes the bin of every primitive exactly invariant under scaling the scene by 2^k.
#pragma once

#include "core/aabb.h"
#include "core/prim_ref.h"

#include <cstdint>

namespace bvh::core {

struct AxisMapping {
    float origin = 0.0f;  // lower bound, half coordinates
    float scale = 0.0f;   // 2^-e
    float inv = 0.0f;     // B / (extent * 2^-e)
    bool valid = false;   // false for a zero extent: every centre is in bin 0

    static AxisMapping make(float origin_half, float extent_half, unsigned bins);

    unsigned bin(float centre_half, unsigned bins) const {
        if (!valid) return 0;
        const float t = ((centre_half - origin) * scale) * inv;
        if (!(t > 0.0f)) return 0;
        if (t >= static_cast<float>(bins)) return bins - 1;  // the node's max face
        return static_cast<unsigned>(t);
    }
    // out[k] = bin of prims[k]'s centre on axis `a`, for k < n: what bin() gives
    // for each, bit for bit (on x86-64 four centres at a time in SSE2 registers).
    void bin_run(int a, const PrimRef* prims, uint32_t n, unsigned bins, uint8_t* out) const;
};

struct BinMapping {
    unsigned bins = 0;
    AxisMapping axis[3];

    // The paper's mapping: centres binned into the node's AABB.
    static BinMapping of_node(const Aabb& node_box, unsigned bins);
    // The fallback mapping (see bins.h, find_split): centres binned into the
    // bounds of the centres themselves, given in half coordinates.
    static BinMapping of_centres(const Aabb& centre_half_bounds, unsigned bins);

    unsigned bin(const PrimRef& p, int a) const { return axis[a].bin(p.centre_half()[a], bins); }
};

}  // namespace bvh::core
