// What the loading port of a subtree builder receives: a run of primitives,
// from the upper builder's hand-offs (protocol/handoff.h) or a test bench.
#pragma once

#include "core/prim_ref.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <ostream>
#include <vector>

namespace bvh::hw {

// A run of primitives arriving at the loading port; `last` ends the load of one
// subtree, whose tag (NodeRec::subtree) is `subtree`.
struct LoadRun {
    std::shared_ptr<const std::vector<core::PrimRef>> prims;
    std::size_t begin = 0, end = 0;
    bool last = false;
    uint32_t subtree = 0;
    uint64_t produced = 0;  // cycle a paced sender sent the run's last primitive (0: not paced)
    // Cycle it sent the run's first primitive (0: not paced): the primitives
    // enter the port as they come, so a run's load starts then, not when the
    // whole run is in (a transaction-level run arrives whole at its end).
    uint64_t first = 0;
};
inline std::ostream& operator<<(std::ostream& o, const LoadRun& r) { return o << "LoadRun{" << r.end - r.begin << "}"; }

}  // namespace bvh::hw
