// The traversal stub's walk in plain C++ over a tree in host memory: the same
// rays, the same child order and the same tests, so its counts for a tree are
// the stub's for that tree in DRAM. Used for trees the platform never builds
// (a refitted tree beside the rebuilt one).
#pragma once

#include "core/bvh.h"
#include "traversal/traversal_stub.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace bvh::vp {

struct SoftwareTraversal {
    uint64_t rays = 0, hits = 0, nodes_visited = 0, triangles_tested = 0;
    double nodes_per_ray() const { return rays ? double(nodes_visited) / double(rays) : 0.0; }
};

// Traces the stub's rays for the scene (vertices, indices) through `tree`.
SoftwareTraversal trace_in_software(const core::Bvh& tree, const std::vector<glm::vec3>& vertices,
                                    const std::vector<uint32_t>& indices, const TraversalConfig& cfg);

}  // namespace bvh::vp
