#include "units/node_schedule.h"

#include <algorithm>

namespace bvh::hw {

void decide(ControlNode& n, const SplitTok& result, uint32_t small_max, bool rebinned) {
    if (n.count <= small_max) {
        n.state = NodeStep::small;
    } else if (result.split.valid) {
        n.state = NodeStep::split;
        n.split = result.split;
        if (rebinned) n.split.centre_fallback = true;
    } else if (result.needs_fallback) {
        n.state = NodeStep::rebin;
        n.centre_bounds = result.centre_bounds;
    } else {
        n.state = NodeStep::oversize;
    }
}

bool make_children(const ControlNode& n, const uint32_t* left_count, unsigned units, const SplitTok result[2],
                   uint32_t small_max, uint32_t& next_id, ControlNode child[2]) {
    bool agree = true;
    for (int c = 0; c < 2; ++c) {
        child[c] = ControlNode{};
        child[c].id = next_id++;
        child[c].side = 1 - n.side;
        child[c].box = c ? n.split.right_box : n.split.left_box;
        child[c].count = c ? n.split.right_count : n.split.left_count;
        agree = agree && result[c].count == child[c].count && result[c].box == child[c].box;
    }
    for (unsigned u = 0; u < units; ++u) {
        child[0].lo[u] = n.lo[u];
        child[0].hi[u] = child[1].lo[u] = n.lo[u] + left_count[u];
        child[1].hi[u] = n.hi[u];
    }
    decide(child[0], result[0], small_max);
    decide(child[1], result[1], small_max);
    return agree;
}

JobKind job_for(NodeStep step) {
    switch (step) {
        case NodeStep::setup: return JobKind::setup;
        case NodeStep::split: return JobKind::partition;
        case NodeStep::rebin: return JobKind::rebin;
        case NodeStep::small:
        case NodeStep::oversize: break;
    }
    return JobKind::leaf;
}

void plan_job(const ControlNode& n, JobKind kind, unsigned bins, ThreadJob& job) {
    job.kind = kind;
    job.node = n.id;
    job.side = n.side;
    std::copy(std::begin(n.lo), std::end(n.lo), job.lo);
    std::copy(std::begin(n.hi), std::end(n.hi), job.hi);
    switch (kind) {
        case JobKind::setup: job.map[0] = core::BinMapping::of_node(n.box, bins); break;
        case JobKind::rebin: job.map[0] = core::BinMapping::of_centres(n.centre_bounds, bins); break;
        case JobKind::partition:
            job.split = n.split;
            job.map[0] = core::BinMapping::of_node(n.split.left_box, bins);
            job.map[1] = core::BinMapping::of_node(n.split.right_box, bins);
            break;
        case JobKind::leaf: break;
    }
}

}  // namespace bvh::hw
