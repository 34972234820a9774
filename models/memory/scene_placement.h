// How the host divides a scene's primitives over the R RAM pairs before a
// build (paper §3: "scene primitives are divided over the RAM pairs, with one
// RAM in each pair holding primitives"). The paper does not say how; the
// default follows its subtree builder, which loads its buffer pairs
// round-robin "facilitating load balancing" (§3.2): round-robin over the pairs
// in blocks of one DRAM burst of records, the unit the upper builder reads.
// A contiguous split (pair r holds the r-th R-th of the scene) stays
// selectable; on scenes whose triangle order follows their geometry it loads
// one pair with most of a node's primitives and so slows every level.
#pragma once

#include <cstddef>
#include <cstdint>

namespace bvh::mem {

enum class PairSplit { interleaved, contiguous };
const char* to_string(PairSplit s);

class ScenePlacement {
public:
    // `block`: primitives per block of the interleaved split (one burst of records).
    ScenePlacement(uint64_t prims, unsigned pairs, unsigned block, PairSplit split);

    unsigned pair_of(uint64_t i) const;   // the pair scene primitive i goes to
    uint64_t index_of(uint64_t i) const;  // its position in that pair's RAM
    uint64_t count(unsigned pair) const;  // primitives pair `pair` holds
    uint64_t max_count() const;           // the most any pair holds

private:
    uint64_t m_prims;
    unsigned m_pairs, m_block;
    PairSplit m_split;
    uint64_t m_share;  // contiguous: primitives per pair
};

}  // namespace bvh::mem
