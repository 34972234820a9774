// Refitting (the alternative to rebuilding that the paper's §4.6.1 compares
// with): a tree built for one frame keeps its topology and leaf contents, and
// its boxes are recomputed for another frame's primitives. Quality drifts as
// the geometry moves away from what the tree was built for.
#pragma once

#include "core/bvh.h"
#include "core/prim_ref.h"

#include <vector>

namespace bvh::core {

// `tree` with every leaf's box the union of its primitives' boxes in `prims`
// (indexed by id, as make_prim_refs gives them) and every inner node's the
// union of its children's. Bottom-up from the root without recursion (a
// degenerate tree may be thousands deep). Throws std::invalid_argument when a
// leaf names an id not in `prims`.
Bvh refit(const Bvh& tree, const std::vector<PrimRef>& prims);

}  // namespace bvh::core
