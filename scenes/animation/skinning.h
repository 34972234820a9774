// glTF skins (glTF 2.0 §3.7.3): the joints' matrices for a frame (a joint's
// world matrix times its inverse bind matrix) and each vertex's joint
// influences from the JOINTS_n / WEIGHTS_n sets (4 per set, several sets).
#pragma once

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
struct Primitive;
}  // namespace tinygltf

namespace bvh::scenes::anim {

// Assumption (glTF says the weights of a vertex sum to 1, without a
// tolerance): a sum within 0.01 of 1 is used as given. Normalized u8 weights
// round each of 4 weights by up to 0.5/255, 0.008 in all; exporters that write
// floats are closer. A sum further off is divided out (renormalised), with a
// warning, as three.js and Babylon.js do: the shared RobotExpressive's hands
// sum to up to 1.755 in 734 of 1108 vertices. A weight outside [0, 1] (by
// more than the tolerance), a NaN
// and a sum of 0 (nothing places the vertex) are refused.
constexpr double kWeightSumTolerance = 0.01;

struct Influence {
    uint32_t joint;  // index into the skin's joints
    double weight;
};

// Each element of a primitive's accessors: its nonzero influences.
struct SkinWeights {
    std::vector<uint32_t> first;  // element i's influences are [first[i], first[i + 1])
    std::vector<Influence> influences;
    std::size_t renormalised = 0;  // vertices whose sum was off by more than the tolerance
    std::size_t first_renormalised = 0;
    double first_sum = 0;  // that vertex's sum
};

// Checks skin `skin` (joints exist, inverse bind matrices a float MAT4
// accessor with one per joint) and returns its inverse bind matrices
// (identity when absent). Throws gltf::Problem.
std::vector<glm::dmat4> inverse_bind_matrices(const tinygltf::Model& m, int skin);

// Reads the primitive's JOINTS_n / WEIGHTS_n (n = 0, 1, ... while present):
// refuses a missing partner set, ill-typed accessors, counts other than
// `vertex_count`, a joint index >= `joint_count` with a nonzero weight,
// weights outside [0, 1] or NaN, and a sum of 0; renormalises sums off 1 by
// more than the tolerance.
SkinWeights read_skin_weights(const tinygltf::Model& m, const tinygltf::Primitive& p, std::size_t vertex_count,
                              std::size_t joint_count, const std::string& where);

// The skin's joint matrices for a frame: world[joint] * inverse bind matrix.
std::vector<glm::dmat4> joint_matrices(const tinygltf::Model& m, int skin, const std::vector<glm::dmat4>& inverse_bind,
                                       const std::vector<glm::dmat4>& world);

}  // namespace bvh::scenes::anim
