// glTF morph targets (glTF 2.0 §3.7.2.2): each target's POSITION displacements
// of a primitive, added with the node's (possibly animated) weights.
#pragma once

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace tinygltf {
class Model;
struct Primitive;
}  // namespace tinygltf

namespace bvh::scenes::anim {

// deltas[k][v]: target k's displacement of element v (zero for a target
// without POSITION).
struct MorphTargets {
    std::vector<std::vector<glm::dvec3>> deltas;
};

// Refuses an ill-typed POSITION target or one whose count is not `vertex_count`,
// and non-finite displacements. Throws gltf::Problem.
MorphTargets read_morph_targets(const tinygltf::Model& m, const tinygltf::Primitive& p, std::size_t vertex_count,
                                const std::string& where);

// base + sum_k weights[k] * deltas[k][v].
glm::dvec3 morph(const MorphTargets& t, const std::vector<double>& weights, std::size_t v, const glm::dvec3& base);

}  // namespace bvh::scenes::anim
