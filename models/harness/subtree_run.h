// Runs one subtree-builder simulation on a set of primitives and gathers what
// it reports (results/subtree_results.h). Each call elaborates a fresh SystemC
// context, so several runs (fidelity levels, configurations) can share one process.
#pragma once

#include "core/prim_ref.h"
#include "params/subtree_config.h"
#include "results/subtree_results.h"

#include <vector>

namespace bvh::hw {

// Throws std::invalid_argument for a bad configuration or too many primitives
// (naming the parameter), std::runtime_error for a simulation that stopped
// unfinished (naming the unit and what it waited for).
SubtreeResult run_subtree(const std::vector<core::PrimRef>& prims, const SubtreeConfig& cfg);

}  // namespace bvh::hw
