// The nodes' local poses (TRS or a fixed matrix, and morph weights) and the
// world matrices they compose to down the node hierarchy, for an animation
// frame.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <vector>

namespace tinygltf {
class Model;
}

namespace bvh::scenes::anim {

struct NodePose {
    glm::dvec3 translation{0.0};
    glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
    glm::dvec3 scale{1.0};
    bool has_matrix = false;  // a node with a matrix is never animated (glTF)
    glm::dmat4 matrix{1.0};
    std::vector<double> weights;  // morph weights (node's, else its mesh's, else zeros)
};

// Every node's pose as the file gives it (the loader has checked the matrices).
std::vector<NodePose> rest_poses(const tinygltf::Model& m);

// T * R * S (rotation renormalised: animated quaternions drift off unit), or the matrix.
glm::dmat4 local_matrix(const NodePose& p);

// World matrix of every node: parent's world times its local matrix, from
// each parentless node down (iterative; the loader refused cycles among the
// scene's nodes, and a node outside every tree keeps its local matrix).
std::vector<glm::dmat4> world_matrices(const tinygltf::Model& m, const std::vector<NodePose>& poses);

}  // namespace bvh::scenes::anim
