// Full sweep SAH builder: the quality reference the paper compares against
// (§4.4, Table 2: "a full SAH sweep build" = 100%). Every axis, every position
// between consecutive centres (sorted by centre, then id) is evaluated; the same
// termination as the binned builder (a node of at most max_leaf primitives is a
// leaf), so the ratio measures the binning alone. Costs in double.
// O(N log N): the three sorted orders are built once and stably partitioned.
#pragma once

#include "core/build_params.h"
#include "core/bvh.h"
#include "core/prim_ref.h"

#include <vector>

namespace bvh::core {

Bvh build_sweep(const std::vector<PrimRef>& prims, const BuildParams& params, BuildStats* stats = nullptr);

}  // namespace bvh::core
