// Tokens between the upper builder's units.
#pragma once

#include "protocol/load_run.h"
#include "protocol/tokens.h"

#include <ostream>

namespace bvh::hw {

// Upper control -> upper partitioning unit: one of the subtree builder's jobs
// (job->kind), or a hand-off (§3.2.4: stream the node's primitives into a
// subtree builder), an upper-builder job only.
struct UpperJob {
    const ThreadJob* job = nullptr;  // kind, node ranges, split, mappings
    bool handoff = false;            // a hand-off (job->kind is then not used)
    unsigned builder = 0;            // hand-off: the subtree builder to feed
};

// Upper partitioning unit -> work dispatcher: part of a node being handed to a
// subtree builder; `run.last` marks the end of this unit's part.
struct HandoffRun {
    unsigned builder = 0;
    LoadRun run;
};

inline std::ostream& operator<<(std::ostream& o, const UpperJob& j) { return o << "UpperJob{" << j.builder << "}"; }
inline std::ostream& operator<<(std::ostream& o, const HandoffRun& r) { return o << "HandoffRun{" << r.builder << "}"; }

}  // namespace bvh::hw
