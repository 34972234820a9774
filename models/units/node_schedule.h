// Node scheduling shared by both controls: the subtree builder's main control
// (§3.2.1-3.2.3) and the upper builder's control (§3.2.4) hold a node the same
// way, decide what to do with it from its SAH result the same way, make its
// children and plan its next job the same way. Only what a small node is
// differs: for the main control a leaf (at most max_leaf primitives), for the
// upper control a hand-off to a subtree builder (at most the hand-off
// threshold). Plain C++, no SystemC: the controls own the timing.
#pragma once

#include "core/aabb.h"
#include "core/bins.h"
#include "protocol/tokens.h"

#include <cstdint>

namespace bvh::hw {

// What a control does next with a node.
enum class NodeStep : uint8_t {
    setup,     // bin every primitive of the root (the initial setup phase)
    split,     // partition it by its split
    rebin,     // bin it again into its centre bounds (the fallback)
    small,     // at most the small limit: a leaf, or the upper control's hand-off
    oversize,  // all centres identical and too many to be small: an oversize leaf
};

// A node as a control holds it (a thread context's node, a stack element).
struct ControlNode {
    uint32_t id = 0;
    core::Aabb box;
    uint32_t count = 0;
    uint8_t side = 0;  // which buffer (RAM) of each pair its primitives are in
    // Its primitives in each unit's buffer (RAM pair): [lo[u], hi[u]).
    uint32_t lo[kMaxNodeRanges] = {}, hi[kMaxNodeRanges] = {};
    NodeStep state = NodeStep::small;
    core::SplitResult split;   // state split
    core::Aabb centre_bounds;  // state rebin
};

// The node's next step from its SAH result: small (at most `small_max`
// primitives), a split, the centre fallback, or oversize. After a rebin
// (`rebinned`) a split is marked as the centre fallback's.
void decide(ControlNode& n, const SplitTok& result, uint32_t small_max, bool rebinned = false);

// The two children of node `n`, split after its partition: ids `next_id` and
// `next_id + 1` (next_id is advanced), the other side, the split's boxes and
// counts; the left child holds the first `left_count[u]` primitives of each of
// the `units` ranges. Each takes its step from its SAH result. Returns false
// when a result disagrees with the split (count or box): a model error.
bool make_children(const ControlNode& n, const uint32_t* left_count, unsigned units, const SplitTok result[2],
                   uint32_t small_max, uint32_t& next_id, ControlNode child[2]);

// The subtree builder's job for a node's step (small and oversize: a leaf).
JobKind job_for(NodeStep step);

// Fills `job` for node `n`: its kind, id, side, ranges and, for the kinds that
// bin, the mappings (setup: the node's box; rebin: its centre bounds;
// partition: the children's boxes and the split). Fields the kind does not use
// keep their values. A hand-off is planned as a leaf job (the upper builder's
// UpperJob says which it is).
void plan_job(const ControlNode& n, JobKind kind, unsigned bins, ThreadJob& job);

}  // namespace bvh::hw
