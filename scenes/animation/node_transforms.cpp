#include "scenes/animation/node_transforms.h"

#include "scenes/gltf_model.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace bvh::scenes::anim {

std::vector<NodePose> rest_poses(const tinygltf::Model& m) {
    std::vector<NodePose> out(m.nodes.size());
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
        const tinygltf::Node& n = m.nodes[i];
        NodePose& p = out[i];
        if (n.matrix.size() == 16) {
            p.has_matrix = true;
            p.matrix = glm::make_mat4(n.matrix.data());
        }
        if (n.translation.size() == 3) p.translation = {n.translation[0], n.translation[1], n.translation[2]};
        if (n.rotation.size() == 4) p.rotation = glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
        if (n.scale.size() == 3) p.scale = {n.scale[0], n.scale[1], n.scale[2]};
        std::size_t targets = 0;
        if (n.mesh >= 0 && std::size_t(n.mesh) < m.meshes.size() && !m.meshes[std::size_t(n.mesh)].primitives.empty())
            targets = m.meshes[std::size_t(n.mesh)].primitives.front().targets.size();
        p.weights.assign(targets, 0.0);
        const std::vector<double>& given = !n.weights.empty() ? n.weights
                                           : n.mesh >= 0 && std::size_t(n.mesh) < m.meshes.size()
                                               ? m.meshes[std::size_t(n.mesh)].weights
                                               : p.weights;
        for (std::size_t k = 0; k < targets && k < given.size(); ++k) p.weights[k] = given[k];
    }
    return out;
}

glm::dmat4 local_matrix(const NodePose& p) {
    if (p.has_matrix) return p.matrix;
    const double len = glm::length(p.rotation);
    const glm::dquat q = len > 0.0 ? p.rotation / len : glm::dquat(1.0, 0.0, 0.0, 0.0);
    return glm::translate(glm::dmat4(1.0), p.translation) * glm::mat4_cast(q) * glm::scale(glm::dmat4(1.0), p.scale);
}

std::vector<glm::dmat4> world_matrices(const tinygltf::Model& m, const std::vector<NodePose>& poses) {
    const std::size_t nn = m.nodes.size();
    std::vector<glm::dmat4> world(nn);
    std::vector<int> parent(nn, -1);
    for (std::size_t i = 0; i < nn; ++i)
        for (int c : m.nodes[i].children)
            if (c >= 0 && std::size_t(c) < nn) parent[std::size_t(c)] = int(i);
    std::vector<char> done(nn, 0);
    std::vector<int> stack;
    for (std::size_t r = 0; r < nn; ++r) {
        if (parent[r] != -1) continue;
        world[r] = local_matrix(poses[r]);
        done[r] = 1;
        stack.push_back(int(r));
        while (!stack.empty()) {
            const int n = stack.back();
            stack.pop_back();
            for (int c : m.nodes[std::size_t(n)].children) {
                if (c < 0 || std::size_t(c) >= nn || done[std::size_t(c)]) continue;
                world[std::size_t(c)] = world[std::size_t(n)] * local_matrix(poses[std::size_t(c)]);
                done[std::size_t(c)] = 1;
                stack.push_back(c);
            }
        }
    }
    for (std::size_t i = 0; i < nn; ++i)
        if (!done[i]) world[i] = local_matrix(poses[i]);
    return world;
}

}  // namespace bvh::scenes::anim
