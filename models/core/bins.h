// Bin accumulation and split selection: what the SAH calculator does (paper
// §3.2.5, Fig. 2): buffer/accumulators collect a box and a count per bin per
// axis, partial bin sets are merged, three evaluators sweep the B-1 boundaries of
// their axis, and the global minimum wins.
#pragma once

#include "core/aabb.h"
#include "core/bin_mapping.h"
#include "core/build_params.h"
#include "core/prim_ref.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace bvh::core {

struct Bin {
    Aabb box;
    uint32_t count = 0;
};

// Bin b += primitive p: the union of the boxes and one more in the count. On
// x86-64 (SSE2 is its baseline) the six min/max are three vector operations; the
// operand order _mm_min_ps(new, old) / _mm_max_ps(new, old) returns exactly
// what std::min(old, new) / std::max(old, new) return in Aabb::extend, for
// equal values (the old one, so -0/+0 keep theirs) and NaN alike.
inline void add_to_bin(Bin& b, const PrimRef& p) {
#if defined(__SSE2__)
    // The box as 16 bytes (lo x y z, hi x) and 8 (hi y z), loaded and stored
    // at the same places each time, so that a bin hit again at once reads back
    // from the last stores (overlapping ones would defeat store forwarding).
    static_assert(sizeof(glm::vec3) == 12 && sizeof(Aabb) == 24, "Aabb is six packed floats");
    float* f = &b.box.lo.x;
    const float* q = &p.box.lo.x;
    const __m128 b0 = _mm_loadu_ps(f), p0 = _mm_loadu_ps(q);
    // __m64 may alias anything: 8-byte loads and stores of two floats.
    const __m128 b1 = _mm_loadl_pi(_mm_setzero_ps(), reinterpret_cast<const __m64*>(f + 4));
    const __m128 p1 = _mm_loadl_pi(_mm_setzero_ps(), reinterpret_cast<const __m64*>(q + 4));
    const __m128 lo = _mm_min_ps(p0, b0), hi = _mm_max_ps(p0, b0);
    // lo x y z from the minimum, hi x (lane 3) from the maximum.
    const __m128 t = _mm_shuffle_ps(lo, hi, _MM_SHUFFLE(3, 3, 2, 2));
    _mm_storeu_ps(f, _mm_shuffle_ps(lo, t, _MM_SHUFFLE(2, 0, 1, 0)));
    _mm_storel_pi(reinterpret_cast<__m64*>(f + 4), _mm_max_ps(p1, b1));
    ++b.count;
#else
    b.box.extend(p.box);
    ++b.count;
#endif
}

struct BinSet {
    std::array<std::array<Bin, BuildParams::kMaxBins>, 3> bin{};
    // Bounds of the centres (half coordinates) of everything added. Assumption:
    // the accumulators also keep this min/max (6 comparators); it is what the
    // fallback split needs (see find_split) and is otherwise unused.
    Aabb centre_bounds;
    Aabb box;  // union of everything added: the node's AABB
    uint32_t count = 0;

    // One axis' buffer/accumulator (Fig. 2 (1)): primitive p falls in bin b of axis a.
    void add_axis(int a, const PrimRef& p, unsigned b) { add_to_bin(bin[a][b], p); }
    // A run of n primitives into axis a, primitive k into bin bins[k]: what
    // add_axis does n times.
    void add_axis_run(int a, const PrimRef* prims, const uint8_t* bins, uint32_t n) {
        Bin* axis = bin[a].data();
        for (uint32_t k = 0; k < n; ++k) add_to_bin(axis[bins[k]], prims[k]);
    }
    // What add_summary does for each of n primitives.
    void add_summary_run(const PrimRef* prims, uint32_t n);
    // The per-node registers beside the bins: count, node box, centre bounds.
    void add_summary(const PrimRef& p) {
        const glm::vec3 c = p.centre_half();
        centre_bounds.extend(Aabb{c, c});
        box.extend(p.box);
        ++count;
    }
    // Adds one primitive whose bins on x, y and z are bx, by, bz.
    void add(const PrimRef& p, unsigned bx, unsigned by, unsigned bz) {
        add_axis(0, p, bx);
        add_axis(1, p, by);
        add_axis(2, p, bz);
        add_summary(p);
    }
    void add(const PrimRef& p, const BinMapping& m) { add(p, m.bin(p, 0), m.bin(p, 1), m.bin(p, 2)); }
    void merge(const BinSet& o, unsigned bins);
    // Empties the first `bins` bins of every axis and the summary (cheaper than
    // a fresh set when few of the kMaxBins are in use).
    void clear(unsigned bins) {
        // Copied from empty bins made once: a block copy instead of a store per field.
        static_assert(std::is_trivially_copyable<Bin>::value, "bins are cleared by memcpy");
        static const std::array<Bin, BuildParams::kMaxBins> kEmpty{};
        for (auto& axis : bin)
            std::memcpy(axis.data(), kEmpty.data(), std::min<std::size_t>(bins, kEmpty.size()) * sizeof(Bin));
        centre_bounds = box = Aabb{};
        count = 0;
    }
};

// Bins refs[0, n) with mapping m into a fresh set.
BinSet bin_prims(const PrimRef* refs, std::size_t n, const BinMapping& m);

struct SplitResult {
    bool valid = false;
    int axis = -1;
    unsigned bin = 0;  // boundary: a primitive goes left iff its bin on `axis` is < bin
    float cost = 0.0f;
    Aabb left_box, right_box;
    uint32_t left_count = 0, right_count = 0;
    AxisMapping mapping;  // the chosen axis' mapping; the partition re-bins with it
    bool centre_fallback = false;

    // centre_half()'s component on `axis` alone, the same arithmetic.
    bool goes_left(const PrimRef& p, unsigned bins) const {
        return mapping.bin(p.box.lo[axis] * 0.25f + p.box.hi[axis] * 0.25f, bins) < bin;
    }
};

// The lowest-cost split over the B-1 boundaries of all three axes whose sides are
// both non-empty. Tie rule (the paper states none): the first minimum in the
// order x, y, z and, within an axis, lowest boundary first, i.e. a later
// candidate wins only with a strictly lower cost. Invalid if no boundary has
// primitives on both sides.
SplitResult best_split(const BinSet& bins, const BinMapping& m, const BuildParams& p);

// Assumption for the case the paper does not cover: when no boundary of the
// node's mapping separates the centres (they share one bin on every axis), the
// node is binned again into the bounds of its centres, which always separates
// distinct centres. Invalid only if all centres are identical: such a node
// becomes a leaf whatever its size (counted as an oversize leaf).
bool needs_centre_fallback(const SplitResult& s, const BinSet& bins);

}  // namespace bvh::core
