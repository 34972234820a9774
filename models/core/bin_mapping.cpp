#include "core/bin_mapping.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace bvh::core {

namespace {

// One run on axis A (a template argument, so the loop holds no switch on it).
// The vector loop does bin()'s arithmetic in the same order with the same
// single-precision operations, so every lane equals the scalar result: c =
// lo/4 + hi/4, t = ((c - origin) * scale) * inv; then min(t, B-1) truncated
// is floor(t) clamped to the top bin, and the mask of t > 0 sends t <= 0 and
// NaN to bin 0 (min_ps returns its second operand, B-1, for a NaN t, which the
// mask then clears).
template <int A>
void bin_axis_run(const AxisMapping& m, const PrimRef* p, uint32_t n, unsigned bins, uint8_t* out) {
    uint32_t k = 0;
#if defined(__SSE2__)
    const __m128 quarter = _mm_set1_ps(0.25f), origin = _mm_set1_ps(m.origin), scale = _mm_set1_ps(m.scale),
                 inv = _mm_set1_ps(m.inv), top = _mm_set1_ps(static_cast<float>(bins - 1)), zero = _mm_setzero_ps();
    for (; k + 4 <= n; k += 4) {
        const __m128 lo = _mm_setr_ps(p[k].box.lo[A], p[k + 1].box.lo[A], p[k + 2].box.lo[A], p[k + 3].box.lo[A]);
        const __m128 hi = _mm_setr_ps(p[k].box.hi[A], p[k + 1].box.hi[A], p[k + 2].box.hi[A], p[k + 3].box.hi[A]);
        const __m128 c = _mm_add_ps(_mm_mul_ps(lo, quarter), _mm_mul_ps(hi, quarter));
        const __m128 t = _mm_mul_ps(_mm_mul_ps(_mm_sub_ps(c, origin), scale), inv);
        const __m128i b = _mm_cvttps_epi32(_mm_and_ps(_mm_min_ps(t, top), _mm_cmpgt_ps(t, zero)));
        const __m128i b16 = _mm_packs_epi32(b, b);  // bins <= 255: exact in 16, then 8 bits
        const int32_t four = _mm_cvtsi128_si32(_mm_packus_epi16(b16, b16));
        std::memcpy(out + k, &four, sizeof four);
    }
#endif
    for (; k < n; ++k) out[k] = static_cast<uint8_t>(m.bin(p[k].box.lo[A] * 0.25f + p[k].box.hi[A] * 0.25f, bins));
}

}  // namespace

void AxisMapping::bin_run(int a, const PrimRef* prims, uint32_t n, unsigned bins, uint8_t* out) const {
    if (!valid) {  // every centre in bin 0
        if (n) std::memset(out, 0, n);
        return;
    }
    switch (a) {
        case 0: bin_axis_run<0>(*this, prims, n, bins, out); break;
        case 1: bin_axis_run<1>(*this, prims, n, bins, out); break;
        default: bin_axis_run<2>(*this, prims, n, bins, out); break;
    }
}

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
