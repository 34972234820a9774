// Structural checks of a finished tree (DESIGN.md invariant 3): every primitive
// exactly once, every child box inside its parent, every leaf box containing its
// primitives, no leaf above max_leaf unless its centres are identical.
#pragma once

#include "core/build_params.h"
#include "core/bvh.h"
#include "core/prim_ref.h"

#include <string>
#include <vector>

namespace bvh::core {

struct ValidationReport {
    std::vector<std::string> errors;  // at most kMaxErrors, then one "... more" line
    uint64_t oversize_leaves = 0;     // legal ones: identical centres
    bool ok() const { return errors.empty(); }
    static constexpr std::size_t kMaxErrors = 20;
};

// `prims` indexed by id (prims[i].id == i), as make_prim_refs gives them.
ValidationReport validate(const Bvh& bvh, const std::vector<PrimRef>& prims, const BuildParams& params);

}  // namespace bvh::core
