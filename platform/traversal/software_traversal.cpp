#include "traversal/software_traversal.h"

#include "traversal/ray_query.h"

namespace bvh::vp {

SoftwareTraversal trace_in_software(const core::Bvh& tree, const std::vector<glm::vec3>& vertices,
                                    const std::vector<uint32_t>& indices, const TraversalConfig& cfg) {
    SoftwareTraversal out;
    core::Aabb truth;
    for (const auto& v : vertices) truth.extend(v);
    std::vector<uint32_t> stack;
    for_each_traversal_ray(cfg, truth, [&](const Ray& r) {
        ++out.rays;
        Hit best;
        stack.assign(1, tree.root);
        while (!stack.empty()) {
            const core::BvhNode& n = tree.nodes[stack.back()];
            stack.pop_back();
            ++out.nodes_visited;
            double t_near;
            if (!intersect_box(r, n.box, best.t, t_near)) continue;
            if (n.is_leaf()) {
                for (uint32_t k = n.first; k < n.first + n.count; ++k) {
                    const uint32_t id = tree.prim_ids[k];
                    ++out.triangles_tested;
                    closest_hit(r, vertices, indices, id, best);
                }
            } else {
                stack.push_back(n.right);  // left first, as the stub
                stack.push_back(n.left);
            }
        }
        out.hits += best.hit();
    });
    return out;
}

}  // namespace bvh::vp
