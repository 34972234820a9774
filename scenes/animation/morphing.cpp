#include "scenes/animation/morphing.h"

#include "scenes/gltf_model.h"

#include <cmath>

namespace bvh::scenes::anim {

MorphTargets read_morph_targets(const tinygltf::Model& m, const tinygltf::Primitive& p, std::size_t vertex_count,
                                const std::string& where) {
    MorphTargets out;
    for (std::size_t k = 0; k < p.targets.size(); ++k) {
        const std::string what = where + " morph target " + std::to_string(k) + " POSITION";
        std::vector<glm::dvec3> d;
        const auto it = p.targets[k].find("POSITION");
        if (it != p.targets[k].end()) {
            const int index = it->second;
            if (index < 0 || std::size_t(index) >= m.accessors.size())
                throw gltf::Problem{what + " accessor " + std::to_string(index) + " does not exist"};
            const tinygltf::Accessor& a = m.accessors[std::size_t(index)];
            const int ct = a.componentType;
            if (a.type != TINYGLTF_TYPE_VEC3 ||
                (ct != TINYGLTF_COMPONENT_TYPE_FLOAT && ct != TINYGLTF_COMPONENT_TYPE_BYTE &&
                 ct != TINYGLTF_COMPONENT_TYPE_SHORT))
                throw gltf::Problem{what + " accessor " + std::to_string(index) +
                                    " is not a float (or KHR_mesh_quantization byte/short) VEC3"};
            if (a.count != vertex_count)
                throw gltf::Problem{what + " has " + std::to_string(a.count) + " elements for " +
                                    std::to_string(vertex_count) + " vertices"};
            const std::vector<double> v =
                gltf::read_accessor(m, index, 3, what + " accessor " + std::to_string(index), true);
            d.resize(vertex_count);
            for (std::size_t i = 0; i < vertex_count; ++i) {
                d[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
                if (!std::isfinite(d[i].x) || !std::isfinite(d[i].y) || !std::isfinite(d[i].z))
                    throw gltf::Problem{what + " element " + std::to_string(i) + " is not finite"};
            }
        }
        out.deltas.push_back(std::move(d));
    }
    return out;
}

glm::dvec3 morph(const MorphTargets& t, const std::vector<double>& weights, std::size_t v, const glm::dvec3& base) {
    glm::dvec3 p = base;
    for (std::size_t k = 0; k < t.deltas.size() && k < weights.size(); ++k)
        if (weights[k] != 0.0 && !t.deltas[k].empty()) p += weights[k] * t.deltas[k][v];
    return p;
}

}  // namespace bvh::scenes::anim
