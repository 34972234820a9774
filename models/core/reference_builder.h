// Reference binned-SAH builder: the algorithm of paper §3 in plain C++, the tree
// every hardware configuration must reproduce (DESIGN.md invariant 1).
// Depth-first, left child first; centres binned into the node's AABB on all three
// axes (bin_mapping.h); lowest SAH cost wins (bins.h); a node of at most
// max_leaf primitives is a leaf (paper §4 terminates on count only).
#pragma once

#include "core/bins.h"
#include "core/build_params.h"
#include "core/bvh.h"
#include "core/prim_ref.h"

#include <vector>

namespace bvh::core {

// Throws std::invalid_argument for bad parameters or no primitives.
Bvh build_reference(std::vector<PrimRef> prims, const BuildParams& params, BuildStats* stats = nullptr);

// How one node of n > max_leaf primitives splits. Bins with the node's mapping,
// falls back to the centre bounds when needed (bins.h). `prim_visits` counts the
// primitives binned. The result is invalid only when all centres are identical.
SplitResult decide_split(const PrimRef* refs, std::size_t n, const Aabb& node_box, const BuildParams& params,
                         uint64_t* prim_visits = nullptr);

}  // namespace bvh::core
