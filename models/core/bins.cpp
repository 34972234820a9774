#include "core/bins.h"

#include "core/sah.h"

#include <limits>

namespace bvh::core {

void BinSet::merge(const BinSet& o, unsigned bins) {
    for (int a = 0; a < 3; ++a)
        for (unsigned b = 0; b < bins; ++b) {
            bin[a][b].box.extend(o.bin[a][b].box);
            bin[a][b].count += o.bin[a][b].count;
        }
    centre_bounds.extend(o.centre_bounds);
    box.extend(o.box);
    count += o.count;
}

void BinSet::add_summary_run(const PrimRef* prims, uint32_t n) {
#if defined(__SSE2__)
    // The four boxes stay in vector registers for the whole run: lanes 0-2 hold
    // x y z, lane 3 is never stored. Per lane the arithmetic is add_summary's
    // (mulps/addps round as mulss/addss do; the min/max operand order is
    // add_to_bin's).
    const auto unpack = [](__m128 v) {
        alignas(16) float f[4];
        _mm_store_ps(f, v);
        return glm::vec3(f[0], f[1], f[2]);
    };
    // Zeroes lane 3 of a primitive's hi (its ID), so that the ID's bits never
    // enter the multiplier as a denormal.
    const __m128 xyz = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
    const __m128 quarter = _mm_set1_ps(0.25f);
    __m128 c_lo = _mm_loadu_ps(&centre_bounds.lo.x), c_hi = _mm_loadu_ps(&centre_bounds.hi.x);
    __m128 b_lo = _mm_loadu_ps(&box.lo.x), b_hi = _mm_loadu_ps(&box.hi.x);  // hi is followed by count
    for (uint32_t k = 0; k < n; ++k) {
        const __m128 lo = _mm_loadu_ps(&prims[k].box.lo.x);
        const __m128 hi = _mm_and_ps(_mm_loadu_ps(&prims[k].box.hi.x), xyz);
        const __m128 c = _mm_add_ps(_mm_mul_ps(lo, quarter), _mm_mul_ps(hi, quarter));
        c_lo = _mm_min_ps(c, c_lo);
        c_hi = _mm_max_ps(c, c_hi);
        b_lo = _mm_min_ps(lo, b_lo);
        b_hi = _mm_max_ps(hi, b_hi);
    }
    centre_bounds = Aabb{unpack(c_lo), unpack(c_hi)};
    box = Aabb{unpack(b_lo), unpack(b_hi)};
    count += n;
#else
    for (uint32_t k = 0; k < n; ++k) add_summary(prims[k]);
#endif
}

BinSet bin_prims(const PrimRef* refs, std::size_t n, const BinMapping& m) {
    BinSet s;
    // add() per primitive, with the node registers in a run of their own (the
    // same unions in the same order).
    for (std::size_t i = 0; i < n; ++i) {
        s.add_axis(0, refs[i], m.bin(refs[i], 0));
        s.add_axis(1, refs[i], m.bin(refs[i], 1));
        s.add_axis(2, refs[i], m.bin(refs[i], 2));
    }
    s.add_summary_run(refs, static_cast<uint32_t>(n));
    return s;
}

#if defined(__SSE2__)
namespace {

// A box in two vector registers, lanes 0-2 x y z (lane 3 is never used).
struct VecBox {
    __m128 lo, hi;
};

glm::vec3 unpack(__m128 v) {
    alignas(16) float f[4];
    _mm_store_ps(f, v);
    return glm::vec3(f[0], f[1], f[2]);
}

// SahScale::measure lane by lane: the same products and the same order of the
// sums, (x*y + y*z) + z*x or (x + y) + z.
float measure(const SahScale& s, const VecBox& b) {
    const __m128 half = _mm_set1_ps(0.5f);
    const __m128 n = _mm_mul_ps(_mm_sub_ps(_mm_mul_ps(b.hi, half), _mm_mul_ps(b.lo, half)), _mm_set1_ps(s.scale));
    if (s.perimeter) {
        const __m128 y = _mm_shuffle_ps(n, n, _MM_SHUFFLE(1, 1, 1, 1)),
                     z = _mm_shuffle_ps(n, n, _MM_SHUFFLE(2, 2, 2, 2));
        return _mm_cvtss_f32(_mm_add_ss(_mm_add_ss(n, y), z));
    }
    const __m128 p = _mm_mul_ps(n, _mm_shuffle_ps(n, n, _MM_SHUFFLE(3, 0, 2, 1)));  // x*y, y*z, z*x
    const __m128 yz = _mm_shuffle_ps(p, p, _MM_SHUFFLE(1, 1, 1, 1)), zx = _mm_shuffle_ps(p, p, _MM_SHUFFLE(2, 2, 2, 2));
    return _mm_cvtss_f32(_mm_add_ss(_mm_add_ss(p, yz), zx));
}

}  // namespace

// The sweep of the scalar version below (kept for hosts without SSE2) with the
// boxes in vector registers: the unions use add_to_bin's operand order and
// the cost sah_cost's arithmetic, so every result is bit for bit the same.
SplitResult best_split(const BinSet& set, const BinMapping& m, const BuildParams& p) {
    SplitResult best;
    const unsigned B = m.bins;
    const SahScale scale = SahScale::of(set.box);
    // Zeroes lane 3 of a bin's hi (its count), so that the count's bits never
    // enter the multiplier as a denormal.
    const __m128 xyz = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
    const __m128 inf = _mm_set1_ps(std::numeric_limits<float>::infinity());
    std::array<VecBox, BuildParams::kMaxBins> right_box;
    std::array<float, BuildParams::kMaxBins> right_measure;
    std::array<uint32_t, BuildParams::kMaxBins> right_count;
    for (int a = 0; a < 3; ++a) {
        if (!m.axis[a].valid) continue;  // zero extent: every centre in bin 0
        const Bin* bins = set.bin[a].data();
        // Suffix sweep: right side of boundary j is bins [j, B). A Bin's hi is
        // followed by its count, so the 16-byte loads stay inside the Bin.
        VecBox rb{inf, _mm_sub_ps(_mm_setzero_ps(), inf)};
        uint32_t rc = 0;
        for (unsigned j = B - 1; j >= 1; --j) {
            rb.lo = _mm_min_ps(_mm_loadu_ps(&bins[j].box.lo.x), rb.lo);
            rb.hi = _mm_max_ps(_mm_and_ps(_mm_loadu_ps(&bins[j].box.hi.x), xyz), rb.hi);
            rc += bins[j].count;
            right_box[j] = rb;
            right_count[j] = rc;
            right_measure[j] = rc ? measure(scale, rb) : 0.0f;  // unused when rc == 0
        }
        VecBox lb{inf, _mm_sub_ps(_mm_setzero_ps(), inf)};
        uint32_t lc = 0;
        for (unsigned j = 1; j < B; ++j) {
            lb.lo = _mm_min_ps(_mm_loadu_ps(&bins[j - 1].box.lo.x), lb.lo);
            lb.hi = _mm_max_ps(_mm_and_ps(_mm_loadu_ps(&bins[j - 1].box.hi.x), xyz), lb.hi);
            lc += bins[j - 1].count;
            if (lc == 0 || right_count[j] == 0) continue;
            // sah_cost, with the measures of the vector boxes.
            const float weighted =
                measure(scale, lb) * static_cast<float>(lc) + right_measure[j] * static_cast<float>(right_count[j]);
            const float c = p.k_t + p.k_i * (weighted * scale.inv_measure);
            if (!best.valid || c < best.cost) {
                best.valid = true;
                best.axis = a;
                best.bin = j;
                best.cost = c;
                best.left_box = Aabb{unpack(lb.lo), unpack(lb.hi)};
                best.left_count = lc;
                best.right_box = Aabb{unpack(right_box[j].lo), unpack(right_box[j].hi)};
                best.right_count = right_count[j];
                best.mapping = m.axis[a];
            }
        }
    }
    return best;
}
#else
SplitResult best_split(const BinSet& set, const BinMapping& m, const BuildParams& p) {
    SplitResult best;
    const unsigned B = m.bins;
    const SahScale scale = SahScale::of(set.box);
    std::array<Aabb, BuildParams::kMaxBins> right_box;
    std::array<uint32_t, BuildParams::kMaxBins> right_count;
    for (int a = 0; a < 3; ++a) {
        if (!m.axis[a].valid) continue;  // zero extent: every centre in bin 0
        const auto& bins = set.bin[a];
        // Suffix sweep: right side of boundary j is bins [j, B).
        Aabb rb;
        uint32_t rc = 0;
        for (unsigned j = B - 1; j >= 1; --j) {
            rb.extend(bins[j].box);
            rc += bins[j].count;
            right_box[j] = rb;
            right_count[j] = rc;
        }
        Aabb lb;
        uint32_t lc = 0;
        for (unsigned j = 1; j < B; ++j) {
            lb.extend(bins[j - 1].box);
            lc += bins[j - 1].count;
            if (lc == 0 || right_count[j] == 0) continue;
            const float c = sah_cost(p, scale, lb, lc, right_box[j], right_count[j]);
            if (!best.valid || c < best.cost) {
                best.valid = true;
                best.axis = a;
                best.bin = j;
                best.cost = c;
                best.left_box = lb;
                best.left_count = lc;
                best.right_box = right_box[j];
                best.right_count = right_count[j];
                best.mapping = m.axis[a];
            }
        }
    }
    return best;
}

#endif

bool needs_centre_fallback(const SplitResult& s, const BinSet& bins) {
    return !s.valid && !(bins.centre_bounds.lo == bins.centre_bounds.hi);
}

}  // namespace bvh::core
