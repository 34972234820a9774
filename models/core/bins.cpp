#include "core/bins.h"

#include "core/sah.h"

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

BinSet bin_prims(const PrimRef* refs, std::size_t n, const BinMapping& m) {
    BinSet s;
    for (std::size_t i = 0; i < n; ++i) s.add(refs[i], m);
    return s;
}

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

bool needs_centre_fallback(const SplitResult& s, const BinSet& bins) {
    return !s.valid && !(bins.centre_bounds.lo == bins.centre_bounds.hi);
}

}  // namespace bvh::core
