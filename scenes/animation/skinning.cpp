#include "scenes/animation/skinning.h"

#include "scenes/gltf_model.h"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>

namespace bvh::scenes::anim {
namespace {

[[noreturn]] void fail(const std::string& what) { throw gltf::Problem{what}; }

const tinygltf::Accessor& accessor(const tinygltf::Model& m, int index, const std::string& what) {
    if (index < 0 || std::size_t(index) >= m.accessors.size())
        fail(what + " accessor " + std::to_string(index) + " does not exist");
    return m.accessors[std::size_t(index)];
}

}  // namespace

std::vector<glm::dmat4> inverse_bind_matrices(const tinygltf::Model& m, int skin) {
    const std::string where = "skin " + std::to_string(skin);
    if (skin < 0 || std::size_t(skin) >= m.skins.size()) fail(where + " does not exist");
    const tinygltf::Skin& s = m.skins[std::size_t(skin)];
    if (s.joints.empty()) fail(where + " has no joints");
    for (std::size_t j = 0; j < s.joints.size(); ++j)
        if (s.joints[j] < 0 || std::size_t(s.joints[j]) >= m.nodes.size())
            fail(where + " joint " + std::to_string(j) + " is node " + std::to_string(s.joints[j]) +
                 ", which does not exist");
    std::vector<glm::dmat4> out(s.joints.size(), glm::dmat4(1.0));
    if (s.inverseBindMatrices < 0) return out;
    const std::string what = where + " inverseBindMatrices";
    const tinygltf::Accessor& a = accessor(m, s.inverseBindMatrices, what);
    if (a.type != TINYGLTF_TYPE_MAT4 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
        fail(what + " accessor " + std::to_string(s.inverseBindMatrices) + " is not a float MAT4");
    if (a.count < s.joints.size())
        fail(what + " has " + std::to_string(a.count) + " matrices for " + std::to_string(s.joints.size()) + " joints");
    const std::vector<double> v = gltf::read_accessor(m, s.inverseBindMatrices, 16, what, false);
    for (std::size_t j = 0; j < out.size(); ++j) {
        for (int k = 0; k < 16; ++k)
            if (!std::isfinite(v[j * 16 + k])) fail(what + " matrix " + std::to_string(j) + " is not finite");
        out[j] = glm::make_mat4(v.data() + j * 16);
    }
    return out;
}

SkinWeights read_skin_weights(const tinygltf::Model& m, const tinygltf::Primitive& p, std::size_t vertex_count,
                              std::size_t joint_count, const std::string& where) {
    std::vector<std::vector<double>> joints, weights;
    for (int set = 0;; ++set) {
        const std::string jn = "JOINTS_" + std::to_string(set), wn = "WEIGHTS_" + std::to_string(set);
        const auto j = p.attributes.find(jn), w = p.attributes.find(wn);
        if (j == p.attributes.end() && w == p.attributes.end()) break;
        if (j == p.attributes.end() || w == p.attributes.end())
            fail(where + ": " + (j == p.attributes.end() ? wn + " without " + jn : jn + " without " + wn));
        const tinygltf::Accessor& ja = accessor(m, j->second, where + " " + jn);
        const tinygltf::Accessor& wa = accessor(m, w->second, where + " " + wn);
        if (ja.type != TINYGLTF_TYPE_VEC4 || (ja.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                                              ja.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT))
            fail(where + " " + jn + " accessor " + std::to_string(j->second) + " is not an unsigned byte/short VEC4");
        if (wa.type != TINYGLTF_TYPE_VEC4 ||
            (wa.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT &&
             !(wa.normalized && (wa.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                 wa.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT))))
            fail(where + " " + wn + " accessor " + std::to_string(w->second) +
                 " is not a float or normalized unsigned byte/short VEC4");
        if (ja.count != vertex_count || wa.count != vertex_count)
            fail(where + ": " + jn + " has " + std::to_string(ja.count) + " and " + wn + " " +
                 std::to_string(wa.count) + " elements for " + std::to_string(vertex_count) + " vertices");
        joints.push_back(gltf::read_accessor(m, j->second, 4, where + " " + jn, false));
        weights.push_back(gltf::read_accessor(m, w->second, 4, where + " " + wn, true));
    }
    if (joints.empty()) fail(where + ": skinned, but has no JOINTS_0 / WEIGHTS_0");
    SkinWeights out;
    out.first.reserve(vertex_count + 1);
    for (std::size_t v = 0; v < vertex_count; ++v) {
        out.first.push_back(uint32_t(out.influences.size()));
        double sum = 0;
        for (std::size_t set = 0; set < joints.size(); ++set)
            for (int c = 0; c < 4; ++c) {
                const double w = weights[set][v * 4 + c], j = joints[set][v * 4 + c];
                if (!(w >= 0 && w <= 1 + kWeightSumTolerance))  // float exporters write 1.0000001
                    fail(where + ": WEIGHTS_" + std::to_string(set) + " element " + std::to_string(v) + " has weight " +
                         std::to_string(w) + " (must be in [0, 1])");
                if (w == 0) continue;  // unused slot: its joint index does not matter
                if (j >= double(joint_count))
                    fail(where + ": JOINTS_" + std::to_string(set) + " element " + std::to_string(v) +
                         " has joint index " + std::to_string(uint64_t(j)) + ", out of range (the skin has " +
                         std::to_string(joint_count) + " joints)");
                sum += w;
                out.influences.push_back({uint32_t(j), w});
            }
        if (sum == 0) fail(where + ": the weights of vertex " + std::to_string(v) + " are all 0 (no joint places it)");
        if (std::fabs(sum - 1.0) > kWeightSumTolerance) {
            if (out.renormalised++ == 0) {
                out.first_renormalised = v;
                out.first_sum = sum;
            }
            for (std::size_t k = out.first.back(); k < out.influences.size(); ++k) out.influences[k].weight /= sum;
        }
    }
    out.first.push_back(uint32_t(out.influences.size()));
    return out;
}

std::vector<glm::dmat4> joint_matrices(const tinygltf::Model& m, int skin, const std::vector<glm::dmat4>& inverse_bind,
                                       const std::vector<glm::dmat4>& world) {
    const tinygltf::Skin& s = m.skins[std::size_t(skin)];
    std::vector<glm::dmat4> out(s.joints.size());
    for (std::size_t j = 0; j < out.size(); ++j) out[j] = world[std::size_t(s.joints[j])] * inverse_bind[j];
    return out;
}

}  // namespace bvh::scenes::anim
